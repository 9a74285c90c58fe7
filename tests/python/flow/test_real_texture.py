"""Block flow on a real photograph moved by known amounts (Sec. 4.2.1): integer shifts are recovered
exactly on every textured block, sub-pixel shifts within 0.1 px, by every kernel alike."""
import numpy as np
import pytest
from scipy import ndimage

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

RADIUS = 8
KERNELS = [k for k in ("scalar", "sse2", "avx2", "neon") if amb_core.flow_kernel_available(k)]


def texture(grey):
    """Per 8x8 block, the smaller eigenvalue of the mean structure tensor (grey levels^2 per pixel^2)."""
    g = grey.astype(float)
    gx, gy = np.zeros_like(g), np.zeros_like(g)
    gx[:, 1:-1] = (g[:, 2:] - g[:, :-2]) / 2
    gy[1:-1] = (g[2:] - g[:-2]) / 2
    rows, cols = g.shape[0] // 8, g.shape[1] // 8

    def per_block(a):
        return a[:rows * 8, :cols * 8].reshape(rows, 8, cols, 8).mean(axis=(1, 3))

    xx, yy, xy = per_block(gx * gx), per_block(gy * gy), per_block(gx * gy)
    half_trace = (xx + yy) / 2
    return half_trace - np.sqrt(np.maximum(half_trace ** 2 - (xx * yy - xy * xy), 0))


def textured_interior(grey):
    """Blocks with texture in every direction and a full search window (R pixels from every border)."""
    strength = texture(grey)
    keep = strength > 20.0
    margin = -(-RADIUS // 8)
    keep[:margin], keep[-margin:], keep[:, :margin], keep[:, -margin:] = False, False, False, False
    return keep


def integer_shift(grey, dx, dy):
    """out(x, y) = grey(x - dx, y - dy); uncovered pixels are zero."""
    out = np.zeros_like(grey)
    h, w = grey.shape
    out[max(dy, 0):h + min(dy, 0), max(dx, 0):w + min(dx, 0)] = grey[max(-dy, 0):h + min(-dy, 0),
                                                                     max(-dx, 0):w + min(-dx, 0)]
    return out


def motions(first, second, kernel, subpixel="none"):
    flow = amb_core.BlockFlow(first.shape[1], first.shape[0], RADIUS, kernel=kernel, subpixel=subpixel)
    flow.push(first)
    flow.push(second)
    return flow.motions.copy()


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("dx, dy", [(3, -2), (-8, 8), (0, 5), (7, 0), (-1, -6)])
def test_integer_shifts_are_exact_on_textured_blocks(rubberwhale, kernel, dx, dy):
    keep = textured_interior(rubberwhale)
    assert keep.sum() > 500, "the photograph should have hundreds of textured blocks"
    m = motions(rubberwhale, integer_shift(rubberwhale, dx, dy), kernel)[keep]
    assert np.all(m["search_dx"] == dx) and np.all(m["search_dy"] == dy)
    assert np.all(m["sad"] == 0)


def test_every_kernel_gives_the_same_motion_of_a_real_pair(rubberwhale):
    # A real second view: the photograph rotated by 2 degrees and scaled by 1.02 about its centre.
    h, w = rubberwhale.shape
    centre = np.array([h / 2, w / 2])
    angle = np.radians(2.0)
    matrix = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]) / 1.02
    moved = ndimage.affine_transform(rubberwhale.astype(float), matrix, offset=centre - matrix @ centre, order=1)
    moved = np.clip(np.round(moved), 0, 255).astype(np.uint8)
    for subpixel in ("none", "equiangular"):
        reference = motions(rubberwhale, moved, "scalar", subpixel)
        for kernel in KERNELS[1:]:
            np.testing.assert_array_equal(motions(rubberwhale, moved, kernel, subpixel), reference)


@pytest.mark.parametrize("sx, sy", [(0.25, 0.5), (0.5, -0.3), (0.3, 0.1), (1.7, -2.4), (-0.8, 0.6)])
def test_subpixel_shifts_are_recovered_within_a_tenth_of_a_pixel(rubberwhale, sx, sy):
    # The photograph resampled by a cubic spline at (x - sx, y - sy).
    moved = ndimage.shift(rubberwhale.astype(float), (sy, sx), order=3, mode="nearest")
    moved = np.clip(np.round(moved), 0, 255).astype(np.uint8)
    keep = textured_interior(rubberwhale)
    integer = motions(rubberwhale, moved, "auto", "none")[keep]
    refined = motions(rubberwhale, moved, "auto", "equiangular")[keep]
    for axis, truth in (("dx", sx), ("dy", sy)):
        # Individual 8x8 blocks scatter (the aperture of a small block, the spline's own error); the
        # estimate is centred on the truth within 0.1 px, where the integer search is off by its rounding.
        error = np.median(refined[axis]) - truth
        assert abs(error) < 0.1, f"median {axis} {np.median(refined[axis]):.3f} for a shift of {truth}"
        assert np.mean(np.abs(refined[axis] - truth)) < np.mean(np.abs(integer[axis] - truth))
