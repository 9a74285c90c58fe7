"""Tracked hand poses against the truth."""
import numpy as np

from amb_harness.support.rotations import rotation_vector


def tracking_errors(poses, truths, T_hand_model, model_point):
    """Errors of tracked poses (T_cam_model per frame, None where lost) against the true hand poses
    (T_cam_hand per frame; the model frame sits at T_hand_model in the hand's): per tracked frame,
    model_point's error along the camera's x, y, z (metres) and the rotation error as a rotation vector
    (radians)."""
    point = np.append(model_point, 1.0)
    translation, rotation = [], []
    for T, T_cam_hand in zip(poses, truths):
        if T is None:
            continue
        truth = T_cam_hand @ T_hand_model
        translation.append((T @ point)[:3] - (truth @ point)[:3])
        rotation.append(rotation_vector(truth[:3, :3].T @ T[:3, :3]))
    return np.reshape(translation, (-1, 3)), np.reshape(rotation, (-1, 3))


def precision_and_accuracy(poses):
    """Sec. 4.3.2's figures from track_test_poses' poses: the precision, the spread of the measurements at
    each test pose (the thesis's, which a hand that still moves at rest adds to), per camera axis and
    averaged over the poses; the same spread of the measurements' errors against their truths (the
    tracker's own: error_spread); and the accuracy, the error of the distances between the poses' mean
    measured points against those between their mean true points (over the same frames)."""
    position_std, rotation_std, error_std, rotation_error_std = [], [], [], []
    for pose in poses:
        if len(pose["points"]) < 2:
            continue
        position_std.append(pose["points"].std(axis=0, ddof=1))
        error_std.append((pose["points"] - pose["true_points"]).std(axis=0, ddof=1))
        mean = pose["rotations"][0]
        vectors = np.array([rotation_vector(R @ mean.T) for R in pose["rotations"]])
        rotation_std.append(vectors.std(axis=0, ddof=1))
        errors = np.array([rotation_vector(R @ T.T) for R, T in zip(pose["rotations"], pose["true_rotations"])])
        rotation_error_std.append(errors.std(axis=0, ddof=1))
    position_axes = 1000 * np.mean(position_std, axis=0)
    rotation_axes = np.degrees(np.mean(rotation_std, axis=0))
    error_axes = 1000 * np.mean(error_std, axis=0)
    rotation_error_axes = np.degrees(np.mean(rotation_error_std, axis=0))
    measured = [pose["points"].mean(axis=0) for pose in poses]
    true = [pose["true_points"].mean(axis=0) for pose in poses]
    errors = [abs(np.linalg.norm(measured[i] - measured[j]) - np.linalg.norm(true[i] - true[j]))
              for i in range(len(poses)) for j in range(i + 1, len(poses))]
    distances = [np.linalg.norm(true[i] - true[j]) for i in range(len(poses)) for j in range(i + 1, len(poses))]
    return {
        "precision_mm": float(position_axes.max()),
        "precision_deg": float(rotation_axes.max()),
        "accuracy_mm": float(1000 * np.mean(errors)),
        "accuracy_std_mm": float(1000 * np.std(errors)),
        "precision_mm_xyz": [float(v) for v in position_axes],
        "precision_deg_xyz": [float(v) for v in rotation_axes],
        "error_spread_mm": float(error_axes.max()),
        "error_spread_deg": float(rotation_error_axes.max()),
        "error_spread_mm_xyz": [float(v) for v in error_axes],
        "error_spread_deg_xyz": [float(v) for v in rotation_error_axes],
        "test_point_distances_mm": [float(1000 * min(distances)), float(1000 * max(distances))],
    }
