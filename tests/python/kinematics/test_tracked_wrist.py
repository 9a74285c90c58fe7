"""The project's tracker on BERT's wrist, against the simulator's truth: with the hand model built by the
wrist turn and cleared of the wrist cover (kinematics/hand_poses.TrackedHand), the turns of the wrist's
flexion and deviation are tracked at their true size and about their true axis (the cover, left in the
model, holds them short of the truth)."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from scipy.spatial.transform import Rotation  # noqa: E402

from amb_harness.hand_model_pipeline import joint_motion  # noqa: E402
from amb_harness.kinematics.hand_poses import TrackedHand  # noqa: E402
from amb_harness.robot_description import load_robot_description  # noqa: E402
from amb_harness.sim import SimWorld  # noqa: E402

TURN_RAD = 0.3
SPEED_RAD_S = 0.2
MIN_TRUE_TURN_RAD = np.radians(5.0)
MAX_SIZE_ERROR = 0.01
MAX_AXIS_ERROR_DEG = 0.6


@pytest.fixture(scope="module")
def tracked_turns():
    """Per distal joint: the tracked and true rotation vectors (camera frame) of the hand from its pose at
    the start of the joint's turn, for each frame of a turn up, down and back."""
    description = load_robot_description()
    turns = {}
    with SimWorld(description, seed=0) as world:
        hand = TrackedHand(world, seed=0)
        for name in ("wrist_flexion", "wrist_deviation"):
            joint = description.joint_names.index(name)
            start = world.measured_positions()
            tracked_start = hand.observe()
            true_start = world.frame_truth().T_cam_hand @ hand.T_hand_tracked
            tracked, true = [], []
            for turn in (TURN_RAD, -TURN_RAD, 0.0):
                for _ in joint_motion(world, description, joint, start, turn, SPEED_RAD_S):
                    pose = hand.observe()
                    assert pose is not None, f"{name}: the tracker lost the hand"
                    truth = world.frame_truth().T_cam_hand @ hand.T_hand_tracked
                    tracked.append(Rotation.from_matrix(pose[:3, :3] @ tracked_start[:3, :3].T).as_rotvec())
                    true.append(Rotation.from_matrix(truth[:3, :3] @ true_start[:3, :3].T).as_rotvec())
            turns[name] = (np.array(tracked), np.array(true))
    return turns


@pytest.mark.parametrize("name", ["wrist_flexion", "wrist_deviation"])
def test_the_tracked_turn_has_its_true_size_and_axis(tracked_turns, name):
    tracked, true = tracked_turns[name]
    large = np.linalg.norm(true, axis=1) > MIN_TRUE_TURN_RAD
    assert large.sum() > 20
    size = np.linalg.norm(tracked[large], axis=1) / np.linalg.norm(true[large], axis=1)
    assert abs(np.mean(size) - 1.0) < MAX_SIZE_ERROR, f"tracked / true turn {np.mean(size):.4f}"
    cosine = np.sum(tracked[large] * true[large], axis=1) / np.linalg.norm(tracked[large], axis=1) / np.linalg.norm(
        true[large], axis=1)
    axis_error_deg = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    assert np.median(axis_error_deg) < MAX_AXIS_ERROR_DEG, f"median axis error {np.median(axis_error_deg):.3f} deg"
