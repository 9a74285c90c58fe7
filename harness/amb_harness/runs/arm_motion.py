"""Test motions of the arm after a chain run, for measuring the hand's tracking: the harness moves the
joints (as an experimenter would) and keeps every frame with the truth of it. The behaviours' own motions
are the chain's (runs/chain.py); these only exercise what they built."""
from dataclasses import dataclass

import numpy as np

from amb_harness.support.behaviour_settings import behaviour_settings

ARM_MOVE_RAD = 0.06
ARM_SPEED_RAD_S = 0.15
TRACKING_GRID_STEP_RAD = 0.05
TRACKING_REPEATS = 10
TRACKING_SPEED_RAD_S = 0.15


@dataclass
class RecordedFrame:
    depth_mm: np.ndarray
    rgb: np.ndarray
    time_s: float
    T_cam_hand: np.ndarray   # the truth


def grab_frame(world):
    """The world's next frame with the true hand pose of it."""
    frame = world.capture()
    return RecordedFrame(frame.depth_mm, frame.rgb, frame.time_s, world.frame_truth().T_cam_hand)


def move_and_record(world, target, speeds):
    """Frames at the camera rate while the joints move to target (readings) at speeds, until they settle."""
    dt = 1.0 / world.description.camera.rate_hz
    world.command(target, speeds)
    frames = []
    while not world.is_settled():
        world.advance(dt)
        frames.append(grab_frame(world))
    return frames


def record_arm_motion(world, joint_names):
    """Frames while the named joints each turn by ARM_MOVE_RAD, moving the hand a few centimetres."""
    target = world.measured_positions()
    for name in joint_names:
        target[world.description.joint_names.index(name)] += ARM_MOVE_RAD
    return move_and_record(world, target, np.full(len(target), ARM_SPEED_RAD_S))


def settle(world, timeout_s=20.0):
    """Advances the world by camera periods until every joint has stopped at its target."""
    dt = 1.0 / world.description.camera.rate_hz
    end = world.time_s + timeout_s
    world.advance(dt)
    while not world.is_settled():
        if world.time_s > end:
            raise RuntimeError(f"the joints did not settle within {timeout_s} s")
        world.advance(dt)


def track_test_poses(world, tracker):
    """Moves the arm through the test poses of Sec. 4.3.2 (Fig. 4.12), 2 x 2 x 2 steps of
    TRACKING_GRID_STEP_RAD of the first three centring joints about where it is, tracking every frame;
    at each pose, at rest, TRACKING_REPEATS frames are measured. Returns per test pose the measured
    (point, rotation) of the model's centroid and their truths (an arm at rest may still ring), and the
    frames lost. The model frame's
    place in the hand's is taken from the truth at the start (the tracker's pose there and the true hand
    pose)."""
    description = world.description
    dt = 1.0 / description.camera.rate_hz
    centre = world.measured_positions()
    joints = [description.joint_names.index(name) for name in behaviour_settings(description)["centre"]["joints"][:3]]
    speeds = np.full(len(centre), TRACKING_SPEED_RAD_S)
    T_hand_model = np.linalg.inv(world.frame_truth().T_cam_hand) @ tracker.T_cam_model
    centroid = np.append(tracker.positions.mean(axis=0), 1.0)
    poses, lost = [], 0

    def tracked():
        nonlocal lost
        world.advance(dt)
        frame = grab_frame(world)
        if tracker.track(frame.depth_mm, frame.rgb, frame.time_s):
            return frame, tracker.T_cam_model
        lost += 1
        return frame, None

    for corner in range(8):
        target = centre.copy()
        for bit, joint in enumerate(joints):
            target[joint] += TRACKING_GRID_STEP_RAD * (1 if corner >> bit & 1 else -1)
        world.command(target, speeds)
        while not world.is_settled():
            tracked()
        seen = [tracked() for _ in range(TRACKING_REPEATS)]
        measured = [(frame.T_cam_hand @ T_hand_model, T) for frame, T in seen if T is not None]
        poses.append({"points": np.array([(T @ centroid)[:3] for _, T in measured]),
                      "rotations": [T[:3, :3] for _, T in measured],
                      "true_points": np.array([(truth @ centroid)[:3] for truth, _ in measured]).reshape(-1, 3),
                      "true_rotations": [truth[:3, :3] for truth, _ in measured]})
    return poses, lost
