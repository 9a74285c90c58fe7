"""amb eval tracking: precision and accuracy of hand tracking, the experiments of Sec. 4.3.2, simulated.

The hand model is built first (the wrist turn of Sec. 4.2.3). The arm then visits a grid of test poses,
2 x 2 x 2 steps of the shoulder and elbow joints around the centred pose (the hand moving on a small 3D
grid in camera space, as in Fig. 4.12), and the hand is tracked at the camera rate all along. At each test
pose, with the arm at rest, 10 frames are measured. The measured point is the model's centroid carried by
the tracked pose (a point of the hand, not the model frame's far-away origin).

- precision (Kijewski 1999: the standard deviation of repeated measurements of a fixed value): for each
  axis x, y, z of the camera, the mean over the test poses of the standard deviation of the 10 positions;
  precision_mm is the worst axis (the thesis: 1.14, 1.68, 0.31 mm). The same for the rotation, as the
  rotation vectors of each measurement relative to their mean (the thesis: 0.10-0.18 degrees).
- accuracy (the mean absolute error when measuring known values): the distances between all pairs of the
  8 test points, measured against true (the thesis: 2 mm, with a spare hand on a table).

The frames are recorded once and replayed through the project's tracker and through the thesis's own
method (every addition beyond the thesis off), so both see the same frames.
"""
import numpy as np

from amb_harness.hand_model_pipeline import THESIS_METHOD, RecordedFrame, build_from_recording, record_wrist_turn
from amb_harness.robot_description import load_robot_description

DESCRIPTION = "hand tracking precision (10 repeats on a 3D grid of poses) and accuracy (8-point distances), Sec. 4.3.2"

GRID_JOINTS = ("shoulder_flexion", "shoulder_abduction", "elbow_flexion")
GRID_STEP_RAD = 0.05
REPEATS = 10
MOVE_SPEED_RAD_S = 0.15


def rotation_vector(rotation):
    angle = np.arccos(np.clip((np.trace(rotation) - 1) / 2, -1, 1))
    if angle < 1e-12:
        return np.zeros(3)
    axis = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]])
    return angle * axis / (2 * np.sin(angle))


def record_test_poses(world, description):
    """Frames while the arm visits the grid; returns the frames and, per test pose, the indices of its
    REPEATS frames at rest."""
    dt = 1.0 / description.camera.rate_hz
    centre = world.measured_positions()
    joints = [description.joint_names.index(name) for name in GRID_JOINTS]
    speeds = np.full(len(centre), MOVE_SPEED_RAD_S)
    frames, at_rest = [], []

    def grab():
        frame, truth = world.capture(), world.frame_truth()
        frames.append(RecordedFrame(frame.depth_mm, frame.rgb, frame.time, truth.T_cam_hand, None))

    for corner in range(8):
        target = centre.copy()
        for bit, joint in enumerate(joints):
            target[joint] += GRID_STEP_RAD * (1 if corner >> bit & 1 else -1)
        world.command(target, speeds)
        while not world.is_settled():
            world.advance(dt)
            grab()
        at_rest.append([])
        for _ in range(REPEATS):
            world.advance(dt)
            at_rest[-1].append(len(frames))
            grab()
    return frames, at_rest


def replay(description, rect, build_frames, test_frames, at_rest, options):
    """Builds the model from the turn, tracks through the test poses; per test pose the REPEATS measured
    (point, rotation) and the true point."""
    tracker, _ = build_from_recording(description.camera, rect, build_frames, **options)
    centroid = np.append(tracker.positions.mean(axis=0), 1.0)
    T_hand0_model = np.linalg.inv(build_frames[0].T_cam_hand)
    measured, lost = {}, 0
    for index, frame in enumerate(test_frames):
        tracked = tracker.track(frame.depth_mm, frame.rgb, frame.time_s)
        lost += not tracked
        measured[index] = tracker.T_cam_model if tracked else None
    poses = []
    for indices in at_rest:
        seen = [measured[i] for i in indices if measured[i] is not None]
        truth = test_frames[indices[0]].T_cam_hand @ T_hand0_model @ centroid
        poses.append({"points": np.array([(T @ centroid)[:3] for T in seen]),
                      "rotations": [T[:3, :3] for T in seen], "true_point": truth[:3]})
    return poses, lost, tracker.surfels


def precision_and_accuracy(poses):
    position_std, rotation_std = [], []
    for pose in poses:
        if len(pose["points"]) < 2:
            continue
        position_std.append(pose["points"].std(axis=0, ddof=1))
        mean = pose["rotations"][0]
        vectors = np.array([rotation_vector(R @ mean.T) for R in pose["rotations"]])
        rotation_std.append(vectors.std(axis=0, ddof=1))
    position_axes = 1000 * np.mean(position_std, axis=0)
    rotation_axes = np.degrees(np.mean(rotation_std, axis=0))
    measured = [pose["points"].mean(axis=0) for pose in poses]
    true = [pose["true_point"] for pose in poses]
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
        "test_point_distances_mm": [float(1000 * min(distances)), float(1000 * max(distances))],
    }


def measure(options):
    from amb_harness.sim import SimWorld
    description = load_robot_description(options.robot)
    with SimWorld(description, seed=options.seed) as world:
        rect, build_frames = record_wrist_turn(world, description)
        test_frames, at_rest = record_test_poses(world, description)
    metrics = {}
    for label, chosen in (("", {}), ("thesis_method", THESIS_METHOD)):
        poses, lost, surfels = replay(description, rect, build_frames, test_frames, at_rest, chosen)
        figures = precision_and_accuracy(poses)
        figures.update({"lost_frames": int(lost), "surfels": int(surfels)})
        if label:
            metrics[label] = figures
        else:
            metrics.update(figures)
    metrics.update({"test_poses": len(at_rest), "repeats": REPEATS, "frames": len(build_frames) + len(test_frames)})
    return {"metrics": metrics, "peers": {}}
