"""The project's tracker on BERT's wrist, against the simulator's truth: with the hand model the chain
built (find_hand, centre, hand_model, the wrist cover removed by the distal turns), the turns of the
wrist's flexion and deviation are tracked at their true size and about their true axis (the cover, left in
the model, holds them short of the truth)."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from scipy.spatial.transform import Rotation  # noqa: E402

from amb_harness.runs.arm_motion import move_and_record  # noqa: E402
from amb_harness.runs.chain import run_chain  # noqa: E402
from amb_harness.support.paths import ROBOTS  # noqa: E402

BERT = ROBOTS / "bert" / "bert.toml"
TURN_RAD = 0.3
SPEED_RAD_S = 0.2
MIN_TRUE_TURN_RAD = np.radians(5.0)
MAX_SIZE_ERROR = 0.01
MAX_AXIS_ERROR_DEG = 0.6


@pytest.fixture(scope="module")
def tracked_turns(tmp_path_factory):
    """Per distal joint: the tracked and true rotation vectors (camera frame) of the hand from its pose at
    the start of the joint's turn, for each frame of a turn up, down and back."""
    turns = {}

    def turn_the_wrist(run, world, camera):
        tracker = amb_core.HandTracker.from_models(run.robot_file, str(run.folder))
        names = world.description.joint_names
        speeds = np.full(len(names), SPEED_RAD_S)
        for name in ("wrist_flexion", "wrist_deviation"):
            start = world.measured_positions()
            tracked_start, true_start = tracker.T_cam_model, world.frame_truth().T_cam_hand
            tracked, true = [], []
            for turn in (TURN_RAD, -TURN_RAD, 0.0):
                target = start.copy()
                target[names.index(name)] += turn
                for frame in move_and_record(world, target, speeds):
                    assert tracker.track(frame.depth_mm, frame.rgb, frame.time_s), f"{name}: the tracker lost the hand"
                    tracked.append(Rotation.from_matrix(tracker.T_cam_model[:3, :3] @ tracked_start[:3, :3].T).as_rotvec())
                    true.append(Rotation.from_matrix(frame.T_cam_hand[:3, :3] @ true_start[:3, :3].T).as_rotvec())
            turns[name] = (np.array(tracked), np.array(true))

    run = run_chain(BERT, 0, False, tmp_path_factory.mktemp("wrist") / "models", ("find_hand", "centre", "hand_model"),
                    score=turn_the_wrist)
    assert run.result["ok"], run.result["reason"]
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
