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
"""
import functools
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import gaussian_filter, zoom

CORRELATION_BLUR_PX = 2.0
BLUR_TRUNCATE = 3.0
DISTORTION_GRID = (4, 5)             # rows x columns of the coarse offset grid
DISTORTION_SIGMA_QUANTA = 0.35
RADIAL_SIGMA_QUANTA = 0.25           # the radial term's size at the image corners


@dataclass(frozen=True)
class KinectDevice:
    """A drawn device: the blur that correlates its noise, and its fixed disparity offset (quanta, per pixel)."""
    correlation_blur_px: float
    disparity_offset_quanta: np.ndarray
    distortion_grid_quanta: np.ndarray
    radial_quanta: float

    @property
    def correlation_length_px(self):
        """Where the correlation of the noise between two pixels falls to 1/e."""
        return 2.0 * self.correlation_blur_px

    def correlated(self, white):
        """Unit-variance noise correlated over correlation_length_px, from unit-variance white noise."""
        field = gaussian_filter(white, self.correlation_blur_px, mode="reflect", truncate=BLUR_TRUNCATE)
        field *= np.float32(1.0 / _blurred_white_sigma(self.correlation_blur_px))
        return field

    def truth(self):
        """What was drawn, for a fixture's truth."""
        return {"correlation_length_px": self.correlation_length_px,
                "distortion_grid_quanta": self.distortion_grid_quanta.tolist(),
                "radial_quanta": self.radial_quanta}


def draw_kinect_device(camera, rng):
    """A KinectDevice for a camera of the robot description's size, drawn from rng."""
    grid = rng.normal(0.0, DISTORTION_SIGMA_QUANTA, DISTORTION_GRID)
    radial = float(rng.normal(0.0, RADIAL_SIGMA_QUANTA))
    offset = zoom(grid, (camera.height / grid.shape[0], camera.width / grid.shape[1]), order=3, mode="nearest",
                  grid_mode=True)[:camera.height, :camera.width]
    v, u = np.mgrid[0:camera.height, 0:camera.width]
    r2 = ((u - camera.cx) / camera.cx) ** 2 + ((v - camera.cy) / camera.cy) ** 2   # 2 at the corners
    offset = offset + radial * r2 / 2.0
    return KinectDevice(CORRELATION_BLUR_PX, offset.astype(np.float32), grid, radial)


@functools.lru_cache(maxsize=4)
def _blurred_white_sigma(blur_px):
    """The standard deviation of unit white noise after the Gaussian blur: the root sum of squares of the
    kernel, found by blurring an impulse the same way."""
    reach = int(BLUR_TRUNCATE * blur_px + 0.5)
    impulse = np.zeros((2 * reach + 1, 2 * reach + 1))
    impulse[reach, reach] = 1.0
    return float(np.sqrt((gaussian_filter(impulse, blur_px, mode="constant", truncate=BLUR_TRUNCATE) ** 2).sum()))
