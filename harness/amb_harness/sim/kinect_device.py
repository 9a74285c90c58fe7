"""One real Kinect's own depth errors, beyond the per-pixel model of kinect.py, drawn for a world from its
seed (the `real` realism level).

- Spatially correlated noise. The Kinect finds a pixel's disparity by correlating a window of about 9 x 9
  pixels of the speckle pattern, so neighbouring pixels share most of their error. The per-pixel draws
  are blurred by a Gaussian of CORRELATION_BLUR_PX and rescaled to unit variance: each pixel's error keeps
  the calibrated sigma_z(z) of Nguyen et al. (2012), and the error's correlation between pixels d apart
  is exp(-d^2 / (4 s^2)), 1/e at d = 2 s (correlation_length_px).
- A fixed pattern of a few millimetres at 1-2 m (Smisek et al. 2011; Herrera et al. 2012): a smooth
  disparity offset over the image, the same in every frame of the device, drawn as normal values on a
  coarse grid (DISTORTION_GRID cells) of DISTORTION_SIGMA_QUANTA, bicubically interpolated, plus a radial
  term that grows towards the corners. An offset of q quanta is a depth error of about q s z^2 / (f b):
  0.35 quanta is 1 mm at 1 m and 4 mm at 2 m.
- Lateral noise that grows with the surface's angle (Nguyen et al. 2012): where an edge's pixels sit
  strays from the true edge by sigma_L(theta) = 0.8 + 0.035 theta / (pi/2 - theta) pixels, theta the
  angle between the nearer surface's normal and the ray. Every pixel within LATERAL_BAND_PX of a
  nearer surface's edge takes the disparity of the pixel a displacement away, the displacement
  LATERAL_SCALE sigma_L(theta) times a correlated unit field (the same window matching displaces its
  neighbours alike), rounded and kept within the band. LATERAL_SCALE is calibrated so that the edge of a
  board at 1 m, as eval sim measures it (drop-outs and whole pixels included), strays by sigma_L.
- Colour registered to depth only to within a few pixels: colour pixel (u, v) shows what depth pixel
  (u + du, v + dv) sees, (du, dv) drawn among the whole-pixel offsets 1 to COLOUR_OFFSET_MAX_PX long
  (render.py renders it).
- Auto-exposure and white balance that wander: the colour is scaled by exp(e + w_c), e the exposure's and
  w_c each channel's balance, each an Ornstein-Uhlenbeck process (EXPOSURE_SIGMA over EXPOSURE_TIME_S,
  BALANCE_SIGMA over BALANCE_TIME_S: ColourDrift), stepped exactly over the time between frames.
"""
import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter, maximum_filter, zoom

CORRELATION_BLUR_PX = 2.0
BLUR_TRUNCATE = 3.0
DISTORTION_GRID = (4, 5)             # rows x columns of the coarse offset grid
DISTORTION_SIGMA_QUANTA = 0.35
RADIAL_SIGMA_QUANTA = 0.25           # the radial term's size at the image corners
LATERAL_BAND_PX = 3
LATERAL_SCALE = 0.8
LATERAL_MAX_ANGLE_RAD = math.radians(85.0)   # sigma_L grows without bound towards grazing
COLOUR_OFFSET_MAX_PX = 3
EXPOSURE_SIGMA, EXPOSURE_TIME_S = 0.03, 2.0     # log gain: 3 % brightness, correlated over 2 s
BALANCE_SIGMA, BALANCE_TIME_S = 0.015, 5.0      # per channel
LATERAL_FIELD_SHIFT_PX = 16          # the y displacement is the x field shifted this far: independent of it


def lateral_sigma_px(theta):
    """Nguyen et al. (2012): the Kinect's lateral noise (pixels) at a surface angle theta (rad)."""
    theta = np.minimum(theta, LATERAL_MAX_ANGLE_RAD)
    return 0.8 + 0.035 * theta / (np.pi / 2 - theta)


@dataclass(frozen=True)
class KinectDevice:
    """A drawn device of a camera (a CameraSpec): the blur that correlates its noise, and its fixed
    disparity offset (quanta, per pixel)."""
    camera: object
    correlation_blur_px: float
    disparity_offset_quanta: np.ndarray
    distortion_grid_quanta: np.ndarray
    radial_quanta: float
    colour_offset_px: tuple

    @property
    def correlation_length_px(self):
        """Where the correlation of the noise between two pixels falls to 1/e."""
        return 2.0 * self.correlation_blur_px

    def correlated(self, white):
        """Unit-variance noise correlated over correlation_length_px, from unit-variance white noise."""
        field = gaussian_filter(white, self.correlation_blur_px, mode="reflect", truncate=BLUR_TRUNCATE)
        field *= np.float32(1.0 / _blurred_white_sigma(self.correlation_blur_px))
        return field

    def lateral_displacements(self, depth_m, near_edges, white):
        """The pixels within LATERAL_BAND_PX of a nearer surface's edge (near_edges, a boolean image) and
        their whole-pixel displacements (rows, columns, and a 2 x n array of row and column offsets), from
        white, unit white noise LATERAL_FIELD_SHIFT_PX larger than the image each way."""
        # 1 + the angle at the edges, 0 elsewhere: one maximum filter finds the band and its largest angle.
        marked = np.zeros(depth_m.shape, np.float32)
        marked[near_edges] = 1.0 + self._surface_angles(depth_m, *np.nonzero(near_edges))
        marked = maximum_filter(marked, size=2 * LATERAL_BAND_PX + 1)
        rows, cols = np.nonzero(marked)
        sigma = LATERAL_SCALE * lateral_sigma_px(marked[rows, cols] - 1.0)
        field = self.correlated(white)
        shift = LATERAL_FIELD_SHIFT_PX
        offsets = np.stack([field[rows + shift, cols], field[rows, cols + shift]]) * sigma
        offsets = np.clip(np.rint(offsets), -LATERAL_BAND_PX, LATERAL_BAND_PX).astype(np.intp)
        return rows, cols, offsets

    def _surface_angles(self, depth_m, rows, cols):
        """The angle (rad) between the surface's normal and the ray at pixels (rows, cols), the normal from
        the back-projected neighbours on the side that is not across a depth jump (the gentler slope)."""
        camera = self.camera
        height, width = depth_m.shape
        z = depth_m[rows, cols]

        def slope(before, after):
            steps = np.stack([z - before, after - z])
            steps = np.where(np.stack([before, after]) > 0, steps, np.inf)
            gentler = np.argmin(np.abs(steps), axis=0)
            chosen = np.take_along_axis(steps, gentler[None], axis=0)[0]
            return np.where(np.isfinite(chosen), chosen, 0.0)

        dz_u = slope(depth_m[rows, np.maximum(cols - 1, 0)], depth_m[rows, np.minimum(cols + 1, width - 1)])
        dz_v = slope(depth_m[np.maximum(rows - 1, 0), cols], depth_m[np.minimum(rows + 1, height - 1), cols])
        x, y = (cols - camera.cx) / camera.fx, (rows - camera.cy) / camera.fy
        along_u = np.stack([(z + (cols - camera.cx) * dz_u) / camera.fx, y * dz_u, dz_u])
        along_v = np.stack([x * dz_v, (z + (rows - camera.cy) * dz_v) / camera.fy, dz_v])
        normal = np.cross(along_u, along_v, axis=0)
        ray = np.stack([x, y, np.ones_like(x)])
        cosine = np.abs((normal * ray).sum(axis=0)) / (np.linalg.norm(normal, axis=0) * np.linalg.norm(ray, axis=0))
        return np.arccos(np.clip(cosine, 0.0, 1.0))

    def truth(self):
        """What was drawn, for a fixture's truth."""
        return {"correlation_length_px": self.correlation_length_px,
                "distortion_grid_quanta": self.distortion_grid_quanta.tolist(),
                "radial_quanta": self.radial_quanta, "colour_offset_px": list(self.colour_offset_px)}


def draw_kinect_device(camera, rng):
    """A KinectDevice for a camera of the robot description's size, drawn from rng."""
    grid = rng.normal(0.0, DISTORTION_SIGMA_QUANTA, DISTORTION_GRID)
    radial = float(rng.normal(0.0, RADIAL_SIGMA_QUANTA))
    offset = zoom(grid, (camera.height / grid.shape[0], camera.width / grid.shape[1]), order=3, mode="nearest",
                  grid_mode=True)[:camera.height, :camera.width]
    v, u = np.mgrid[0:camera.height, 0:camera.width]
    r2 = ((u - camera.cx) / camera.cx) ** 2 + ((v - camera.cy) / camera.cy) ** 2   # 2 at the corners
    offset = offset + radial * r2 / 2.0
    reach = np.arange(-COLOUR_OFFSET_MAX_PX, COLOUR_OFFSET_MAX_PX + 1)
    offsets = [(du, dv) for du in reach for dv in reach if 1 <= math.hypot(du, dv) <= COLOUR_OFFSET_MAX_PX]
    colour_offset = tuple(int(d) for d in offsets[rng.integers(len(offsets))])
    return KinectDevice(camera, CORRELATION_BLUR_PX, offset.astype(np.float32), grid, radial, colour_offset)


class ColourDrift:
    """The colour's gains of a real device over time: exposure and white balance, from rng."""

    def __init__(self, rng):
        self._rng = rng
        self._time_s = None
        sigma = np.array([EXPOSURE_SIGMA] + 3 * [BALANCE_SIGMA])
        self._sigma, self._time = sigma, np.array([EXPOSURE_TIME_S] + 3 * [BALANCE_TIME_S])
        self._log_gains = sigma * rng.standard_normal(4)       # drawn from the stationary spread

    def gains(self, time_s):
        """The red, green and blue gains at time_s (not before the last call's)."""
        if self._time_s is not None:
            keep = np.exp(-max(time_s - self._time_s, 0.0) / self._time)
            self._log_gains = keep * self._log_gains + self._sigma * np.sqrt(1 - keep * keep) * self._rng.standard_normal(4)
        self._time_s = time_s
        return np.exp(self._log_gains[0] + self._log_gains[1:])


@functools.lru_cache(maxsize=4)
def _blurred_white_sigma(blur_px):
    """The standard deviation of unit white noise after the Gaussian blur: the root sum of squares of the
    kernel, found by blurring an impulse the same way."""
    reach = int(BLUR_TRUNCATE * blur_px + 0.5)
    impulse = np.zeros((2 * reach + 1, 2 * reach + 1))
    impulse[reach, reach] = 1.0
    return float(np.sqrt((gaussian_filter(impulse, blur_px, mode="constant", truncate=BLUR_TRUNCATE) ** 2).sum()))
