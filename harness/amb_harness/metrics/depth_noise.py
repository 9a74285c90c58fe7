"""The simulated Kinect's depth errors on a flat wall, split as a real device's are: what changes from frame
to frame (the axial noise, compared with sigma_z of Nguyen et al. 2012) and what stays (a fixed pattern),
and how far apart two pixels' noise stops being alike; and at a board's straight edge, how far the edge's
pixels stray from a line (the lateral noise, as Nguyen et al. measured it)."""
import numpy as np

CORRELATION_LAGS_PX = 12


def temporal_sigma(measured, true):
    """measured: frames x pixels depths (metres, 0: none), true: the pixels' true depths. The standard
    deviation of each pixel's readings about its own mean over the frames (pixels read in every frame),
    pooled; and the RMS of those means' errors (the fixed pattern, plus the mean's own noise)."""
    valid = np.all(measured > 0, axis=0)
    errors = measured[:, valid] - true[valid]
    means = errors.mean(axis=0)
    frames = len(measured)
    sigma = float(np.sqrt(((errors - means) ** 2).sum() / (means.size * (frames - 1))))
    return sigma, float(np.sqrt((means ** 2).mean()))


def fixed_pattern_rms(sigma, mean_rms, frames):
    """The RMS of the error that stays from frame to frame, from temporal_sigma's two figures over `frames`
    frames: the mean error's RMS less the part that the mean of the frames' noise contributes (sigma^2 / frames)."""
    return float(np.sqrt(max(mean_rms ** 2 - sigma ** 2 / frames, 0.0)))


def correlation_length_px(measured):
    """Where the correlation of the frame-to-frame noise between pixels d apart along a row falls to 1/e
    (pixels, linearly interpolated between whole lags); measured: frames x rows x columns, every pixel read."""
    residual = measured - measured.mean(axis=0)
    previous = 1.0
    for lag in range(1, CORRELATION_LAGS_PX + 1):
        a, b = residual[:, :, :-lag], residual[:, :, lag:]
        correlation = float((a * b).sum() / np.sqrt((a * a).sum() * (b * b).sum()))
        if correlation < np.exp(-1.0):
            return lag - 1 + (previous - np.exp(-1.0)) / (previous - correlation)
        previous = correlation
    return float(CORRELATION_LAGS_PX)


def edge_straying_px(columns):
    """columns: frames x rows, the column of an edge's last pixel in each row of each frame. The RMS, over
    the frames, of the columns' distances from the straight line fitted to the frame's (least squares)."""
    rows = np.arange(columns.shape[1], dtype=np.float64)
    design = np.column_stack([np.ones_like(rows), rows])
    fitted, *_ = np.linalg.lstsq(design, columns.T, rcond=None)
    return float(np.sqrt(((columns.T - design @ fitted) ** 2).mean()))
