"""What the simulated Kinect delivers per frame, and the ground truth beside it."""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Frame:
    """One registered Kinect frame: depth in uint16 millimetres (0: no reading; None when captured as
    colour alone), height x width, and colour uint8 height x width x 3 (RGB); time in seconds of
    simulated time; index counts captures."""
    depth_mm: np.ndarray
    rgb: np.ndarray
    time_s: float
    index: int


@dataclass(frozen=True)
class FrameTruth:
    """The truth of the world at `time`. T_a_b maps points of frame b into frame a (4x4); cam is the
    camera frame (x right, y down, z forward), base the robot's (x forward, y left, z up), hand the hand
    body's frame. hand_mask: pixels where the hand is the nearest surface. joints_true, joints_measured,
    motors_true: joint angles (rad) in the description's order, of the links, of the encoders and of the
    motors; measured = motors - power-on offset, and the links are the motors, or at the `real` level the
    motors past the arm's play and sag (arm_errors.py). depth_noise_free_m: the rendered depth before the
    Kinect's noise (float32 metres, 0 where nothing is)."""
    time_s: float
    T_cam_hand: np.ndarray
    T_base_cam: np.ndarray
    hand_mask: np.ndarray
    joints_true: np.ndarray
    joints_measured: np.ndarray
    motors_true: np.ndarray
    depth_noise_free_m: np.ndarray
