"""A prismatic joint identified by the chain: BERT on a linear rail (robots/bert_rail), whose shoulder slides
along the rail. The rail's sweep moves the hand without turning it and comes out prismatic along its true
direction; a hinge of the same arm stays revolute and where it is."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.metrics.kinematics import angle_deg  # noqa: E402
from amb_harness.metrics.true_axes import true_axes_in_camera  # noqa: E402
from amb_harness.runs.chain import run_chain  # noqa: E402
from amb_harness.support.model_file import load_model  # noqa: E402
from amb_harness.support.paths import ROBOTS  # noqa: E402
from amb_harness.support.robot_description import PRISMATIC, REVOLUTE, load_robot_description  # noqa: E402

RAIL = ROBOTS / "bert_rail" / "bert_rail.toml"
MAX_DIRECTION_ERROR_DEG = 1.0
# Faster sweeps than the robot file's, for the test: the tracker keeps up with the arm's joints and the
# rail at this speed.
QUICK_SWEEPS = "[kinematics]\nspeed_fraction = 0.5\nmax_sweep_speed = 0.3\n"


@pytest.fixture(scope="module")
def identified(tmp_path_factory):
    joints = {}

    def against_truth(run, world, camera):
        if not run.result["ok"]:
            return
        reference = np.asarray(run.records["hand_model"]["readings"]) + world.robot_truth()["homing_offsets"]
        truth = true_axes_in_camera(world, reference)
        for joint in load_model(run.folder / "model.json").joints:
            joints[joint["name"]] = (joint, truth[joint["robot_joint"]])

    run = run_chain(RAIL, 3, False, tmp_path_factory.mktemp("rail") / "models", overrides=QUICK_SWEEPS,
                    score=against_truth)
    assert run.result["ok"], run.result["reason"]
    return load_robot_description(RAIL), joints


def test_the_rail_is_a_slide_in_the_simulator(identified):
    description, _ = identified
    assert [j.type for j in description.joints if j.name in ("shoulder_rail", "elbow_flexion")] == [PRISMATIC, REVOLUTE]


def test_the_rail_is_identified_as_prismatic_along_its_true_direction(identified):
    _, joints = identified
    joint, (true_direction, _) = joints["shoulder_rail"]
    assert joint["type"] == PRISMATIC
    assert angle_deg(joint["direction"], true_direction) <= MAX_DIRECTION_ERROR_DEG


def test_a_hinge_of_the_same_arm_stays_revolute(identified):
    _, joints = identified
    joint, (true_direction, true_point) = joints["elbow_flexion"]
    assert joint["type"] == REVOLUTE
    assert angle_deg(joint["direction"], true_direction) <= MAX_DIRECTION_ERROR_DEG
    offset = np.asarray(joint["point"]) - true_point
    assert np.linalg.norm(offset - (offset @ true_direction) * true_direction) < 0.005
