"""The Kinect's depth and colour noise, applied to a noise-free render. Every draw comes from the
generator handed in, so the same seed gives the same frames bit for bit.

Depth works in disparity, as the Kinect does: a depth z is q = f_ir b / (z s) quanta of disparity, with
f_ir = IR_FOCAL_PX the IR camera's focal length, b the projector baseline and s = DISPARITY_STEP_PX, so
one quantum is a depth step of s z^2 / (f_ir b) (2.9 mm at 1 m). In this order:
1. lateral jitter: pixels next to a depth discontinuity take the disparity of a neighbour offset by a
   rounded N(0, LATERAL_JITTER_PX) in x and y, so edges wander by about half a pixel;
2. drop-outs: a pixel next to a discontinuity is lost with EDGE_DROPOUT_PROBABILITY, and a pixel in the
   shadow of the IR projector (b to the right of the camera) is always lost. A pixel at column u and
   depth z sees the projector's column u_p = u - fx b / z; a pixel whose u_p is beyond the smallest u_p
   of the pixels to its right in its row is hidden from the projector by them;
3. axial noise: Gaussian noise in disparity, rounding to whole quanta, then the Kinect's table from
   quanta to whole millimetres (0 outside [depth_min_m, depth_max_m]). The Gaussian's size is calibrated
   per quantum so that the total error of the millimetre reading, averaged over where the true
   disparity lies within its quantum, has the standard deviation of Nguyen et al. (2012),
   sigma_z(z) = 0.0012 + 0.0019 (z - 0.4)^2 m. That is roughly
   sigma_gauss^2 = sigma_z^2 - step^2 / 12 - (1 mm)^2 / 12, but exact also where the quantum and the
   millimetre are of a size and the two roundings interact.

A real device (the `real` realism level, kinect_device.py) adds two things to step 3: its fixed disparity
offset, before the Gaussian, and the Gaussian's draws correlated between neighbouring pixels; and in step
1 it displaces a band about each edge by its lateral noise, which grows with the surface's angle, and
drops pixels at the edges of the displaced image.

Colour: every channel gets integer noise of standard deviation COLOUR_SIGMA: the count of set bits of 16
random bits less 8, a binomial that is the Gaussian to within its rounding. A real device's exposure and
white balance wander before it (kinect_device.py).
"""
import functools

import numpy as np
from scipy.special import ndtr, ndtri

from amb_harness.sim.kinect_device import LATERAL_FIELD_SHIFT_PX, ColourDrift

IR_FOCAL_PX = 580.0
DISPARITY_STEP_PX = 1.0 / 8.0
EDGE_JUMP_FRACTION = 0.03          # neighbours whose depths differ by more than 3% of the nearer one
EDGE_DROPOUT_PROBABILITY = 0.4
LATERAL_JITTER_PX = 0.5
COLOUR_SIGMA = 2.0                 # = sqrt(16 / 4), the binomial below
CALIBRATION_PHASES = 8             # positions of the true disparity within its quantum
CALIBRATION_REACH = 6              # quanta either side of the true disparity that a reading can take
CALIBRATION_BISECTIONS = 24


# The 65536 equiprobable quantiles of N(0, 1), scaled to unit variance (the table's tails end at 4.3 sigma).
_NORMAL_QUANTILES = ndtri((np.arange(65536) + 0.5) / 65536)
_NORMAL_QUANTILES = (_NORMAL_QUANTILES / _NORMAL_QUANTILES.std()).astype(np.float32)


def axial_sigma_m(z):
    """Nguyen et al. (2012): the Kinect's axial noise at depth z metres."""
    return 0.0012 + 0.0019 * (z - 0.4) ** 2


@functools.lru_cache(maxsize=4)
def calibrated_disparity_sigma(scale, first_level, last_level):
    """For each disparity level from first_level to last_level (whole quanta, depth scale / level), the
    standard deviation (quanta) of the Gaussian disparity noise whose millimetre readings scatter about
    the true depth by axial_sigma_m, on average over where the true disparity lies within the level."""
    levels = np.arange(first_level, last_level + 1, dtype=np.float64)
    phases = (np.arange(CALIBRATION_PHASES) + 0.5) / CALIBRATION_PHASES - 0.5
    true_quanta = levels[:, None, None] + phases[None, :, None]
    readings = levels[:, None, None] + np.arange(-CALIBRATION_REACH, CALIBRATION_REACH + 1)[None, None, :]
    squared_error = (np.rint(1000 * scale / readings) / 1000 - scale / true_quanta) ** 2
    # A reading r comes from noisy disparities in [r - 1/2, r + 1/2).
    bounds = np.concatenate([readings - 0.5, readings[..., -1:] + 0.5], axis=2) - true_quanta
    target = axial_sigma_m(scale / levels)

    def rms_error(sigma):
        probability = np.diff(ndtr(bounds / sigma[:, None, None]), axis=2)
        return np.sqrt((probability * squared_error).sum(axis=2).mean(axis=1))

    low = np.full(levels.shape, 1e-3)
    high = np.full(levels.shape, CALIBRATION_REACH / 4.0)
    for _ in range(CALIBRATION_BISECTIONS):     # the rms error grows with sigma
        middle = 0.5 * (low + high)
        too_much = rms_error(middle) > target
        high = np.where(too_much, middle, high)
        low = np.where(too_much, low, middle)
    return levels, 0.5 * (low + high)


class KinectNoise:
    """The noise of a Kinect of intrinsics `camera` (a CameraSpec); depth_rng and colour_rng are the
    numpy Generators every draw comes from; device, a KinectDevice, adds a real device's own errors
    (None: the per-pixel model alone)."""

    def __init__(self, camera, depth_rng, colour_rng, device=None):
        self._camera = camera
        self._device = device
        self._depth_rng = depth_rng
        self._colour_bits = colour_rng.bit_generator
        self._drift = ColourDrift(colour_rng) if device is not None else None
        baseline = camera.projector_baseline_m
        # Disparity in quanta (1/8 px of the IR camera) of depth z: scale / z.
        self._scale = np.float32(IR_FOCAL_PX * baseline / DISPARITY_STEP_PX)
        # The projector column of a pixel is u - fx b / z = u - shift * quanta.
        self._projector_shift = np.float32(camera.fx * baseline / self._scale)
        quanta = np.arange(int(self._scale / 0.01) + 2, dtype=np.float64)   # down to 1 cm
        millimetres = np.rint(np.where(quanta > 0, 1000 * self._scale / np.maximum(quanta, 1), 0.0))
        # The Kinect's own table from disparity to millimetres, 0 outside its range.
        self._millimetres_of_quanta = np.where((millimetres >= 1000 * camera.depth_min_m)
                                               & (millimetres <= 1000 * camera.depth_max_m),
                                               millimetres, 0).astype(np.uint16)
        # Calibrated over the levels a valid reading can come from; the nearest calibrated level beyond.
        first = int(self._scale / camera.depth_max_m) - CALIBRATION_REACH
        last = int(self._scale / camera.depth_min_m) + CALIBRATION_REACH
        levels, sigma = calibrated_disparity_sigma(float(self._scale), max(first, CALIBRATION_REACH + 1), last)
        self._sigma_of_quanta = np.interp(quanta, levels, sigma).astype(np.float32)
        self._columns = np.arange(camera.width, dtype=np.float32)
        self._colour_sum = np.empty((camera.height, camera.width, 3), np.int16)

    def depth_mm(self, depth_m):
        """uint16 millimetres (0: no reading) from a noise-free depth image in metres (0: nothing there)."""
        quanta = np.zeros(depth_m.shape, np.float32)
        np.divide(self._scale, depth_m, out=quanta, where=depth_m > 0)
        lost = self._projector_shadow(quanta)
        edges, near_edges = self._edges(quanta)
        if self._device is None:
            rows, cols = np.nonzero(edges)
            offsets = np.rint(self._depth_rng.normal(0.0, LATERAL_JITTER_PX, size=(2, rows.size))).astype(np.intp)
        else:
            shift = LATERAL_FIELD_SHIFT_PX
            white = self._standard_normal((quanta.shape[0] + shift, quanta.shape[1] + shift))
            rows, cols, offsets = self._device.lateral_displacements(depth_m, near_edges, white)
        jittered = quanta.copy()
        jittered[rows, cols] = quanta[np.clip(rows + offsets[0], 0, quanta.shape[0] - 1),
                                      np.clip(cols + offsets[1], 0, quanta.shape[1] - 1)]
        if self._device is not None:       # the edges where the displaced image has them
            rows, cols = np.nonzero(self._edges(jittered)[0])
        dropped = self._depth_rng.random(rows.size) < EDGE_DROPOUT_PROBABILITY
        lost[rows[dropped], cols[dropped]] = True
        last = len(self._millimetres_of_quanta) - 1
        index = np.minimum(jittered, np.float32(last)).astype(np.intp)
        noisy = self._standard_normal(quanta.shape)
        if self._device is not None:
            noisy = self._device.correlated(noisy)
            jittered += np.where(quanta > 0, self._device.disparity_offset_quanta, np.float32(0))
        noisy *= np.take(self._sigma_of_quanta, index)
        noisy += jittered
        np.rint(noisy, out=noisy)
        np.clip(noisy, 0, last, out=noisy)
        noisy[lost] = 0
        return np.take(self._millimetres_of_quanta, noisy.astype(np.intp))

    def _standard_normal(self, shape):
        """Standard normal draws by inverse transform sampling: 16 random bits pick one of the 65536
        equiprobable quantiles of N(0, 1), several times faster than numpy's own normal draws."""
        count = int(np.prod(shape))
        bits = self._depth_rng.bit_generator.random_raw(count // 4 + 1).view(np.uint16)[:count]
        return np.take(_NORMAL_QUANTILES, bits).reshape(shape)

    def colour(self, rgb, time_s):
        """rgb (uint8) with integer noise of standard deviation COLOUR_SIGMA on every channel; a real device
        first scales it by its exposure and white balance at time_s (ColourDrift)."""
        if self._drift is not None:
            rgb = np.clip(np.rint(rgb * self._drift.gains(time_s).astype(np.float32)), 0, 255).astype(np.uint8)
        random_bits = self._colour_bits.random_raw(rgb.size // 4 + 1).view(np.uint16)[:rgb.size]
        noise = np.bitwise_count(random_bits).reshape(rgb.shape)     # binomial(16, 1/2): mean 8, sd 2
        np.add(rgb, noise, out=self._colour_sum, dtype=np.int16)
        self._colour_sum -= 8
        np.clip(self._colour_sum, 0, 255, out=self._colour_sum)
        return self._colour_sum.astype(np.uint8)

    @staticmethod
    def _edges(quanta):
        """Pixels with a 4-neighbour whose depth differs by more than EDGE_JUMP_FRACTION of the nearer
        one; in disparity that is |q_a - q_b| > EDGE_JUMP_FRACTION min(q_a, q_b) (and nothing vs something).
        Also those of them that are the nearer of the two (the larger disparity)."""
        edges = np.zeros(quanta.shape, bool)
        near = np.zeros(quanta.shape, bool)
        for a, b, mark_a, mark_b, near_a, near_b in (
                (quanta[:-1], quanta[1:], edges[:-1], edges[1:], near[:-1], near[1:]),
                (quanta[:, :-1], quanta[:, 1:], edges[:, :-1], edges[:, 1:], near[:, :-1], near[:, 1:])):
            jump = np.abs(a - b) > np.float32(EDGE_JUMP_FRACTION) * np.minimum(a, b)
            mark_a |= jump
            mark_b |= jump
            near_a |= jump & (a > b)
            near_b |= jump & (b > a)
        return edges, near

    def _projector_shadow(self, quanta):
        """Pixels that pixels to their right in the row hide from the projector (see the module's notes)."""
        projector_column = self._columns - self._projector_shift * quanta
        # Smallest projector column strictly to the right of each pixel (running minimum from the right).
        right_min = np.minimum.accumulate(projector_column[:, ::-1], axis=1)[:, ::-1]
        shadow = np.zeros(quanta.shape, bool)
        np.greater(projector_column[:, :-1], right_min[:, 1:], out=shadow[:, :-1])
        return shadow
