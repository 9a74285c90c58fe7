"""Small image helpers for contact sheets and plots: depth to colour, mask overlays, tiling."""
import numpy as np

# A perceptually ordered ramp (dark blue, cyan, yellow, red) for depth; no reading is black.
_RAMP = np.array([[48, 18, 59], [40, 130, 230], [60, 220, 160], [230, 220, 50], [220, 60, 20], [120, 10, 10]], float)


def colourise_depth(depth_mm, near_m=0.4, far_m=3.0):
    z = depth_mm.astype(float) / 1000.0
    t = np.clip((z - near_m) / (far_m - near_m), 0.0, 1.0) * (len(_RAMP) - 1)
    low = np.floor(t).astype(int)
    high = np.minimum(low + 1, len(_RAMP) - 1)
    frac = (t - low)[..., None]
    rgb = _RAMP[low] * (1 - frac) + _RAMP[high] * frac
    rgb[depth_mm == 0] = 0
    return rgb.astype(np.uint8)


def overlay_mask(rgb, mask, colour=(255, 40, 200), alpha=0.55):
    out = rgb.astype(float)
    out[mask] = out[mask] * (1 - alpha) + np.array(colour, float) * alpha
    return out.astype(np.uint8)


def tile(rows, gap=4):
    """rows: a list of lists of equally sized RGB images; returns one image with a gap between tiles."""
    h, w = rows[0][0].shape[:2]
    columns = max(len(r) for r in rows)
    sheet = np.full((len(rows) * (h + gap) - gap, columns * (w + gap) - gap, 3), 255, np.uint8)
    for i, row in enumerate(rows):
        for j, image in enumerate(row):
            sheet[i * (h + gap):i * (h + gap) + h, j * (w + gap):j * (w + gap) + w] = image
    return sheet


def downsample(image, factor):
    return image[::factor, ::factor]
