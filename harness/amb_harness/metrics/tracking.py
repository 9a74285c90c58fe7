"""Tracked hand poses against the truth."""
import numpy as np


def rotation_angle_deg(rotation):
    return float(np.degrees(np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0))))


def tracking_errors(poses, truths, T_hand_model, model_point):
    """Errors of tracked poses (T_cam_model per frame, None where lost) against the true hand poses
    (T_cam_hand per frame; the model frame sits at T_hand_model in the hand's): per tracked frame,
    model_point's error along the camera's x, y, z (metres) and the rotation error as a rotation vector
    (radians)."""
    from scipy.spatial.transform import Rotation
    point = np.append(model_point, 1.0)
    translation, rotation = [], []
    for T, T_cam_hand in zip(poses, truths):
        if T is None:
            continue
        truth = T_cam_hand @ T_hand_model
        translation.append((T @ point)[:3] - (truth @ point)[:3])
        rotation.append(Rotation.from_matrix(truth[:3, :3].T @ T[:3, :3]).as_rotvec())
    return np.reshape(translation, (-1, 3)), np.reshape(rotation, (-1, 3))
