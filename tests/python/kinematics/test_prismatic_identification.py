"""The prismatic scenario (robots/bert_rail): IdentifyKinematics sweeps BERT's arm along its vertical rail on
the simulated robot, the hand tracked as in amb eval kinematics, and finds a prismatic joint along the
simulator's true slide direction; a hinge swept the same way stays revolute."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.kinematics import hand_poses  # noqa: E402
from amb_harness.kinematics.errors import angle_deg  # noqa: E402
from amb_harness.kinematics.sim_identification import identify  # noqa: E402
from amb_harness.kinematics.sim_run import QUICK_SETTINGS  # noqa: E402
from amb_harness.kinematics.true_axes import true_axes_in_camera  # noqa: E402
from amb_harness.paths import ROBOTS  # noqa: E402
from amb_harness.robot_description import PRISMATIC, REVOLUTE, load_robot_description  # noqa: E402
from amb_harness.sim import SimWorld  # noqa: E402

SWEPT = ("shoulder_rail", "elbow_flexion")
MAX_DIRECTION_ERROR_DEG = 1.0


@pytest.fixture(scope="module")
def identified():
    description = load_robot_description(ROBOTS / "bert_rail" / "bert_rail.toml")
    with SimWorld(description, seed=3) as world:
        hand = hand_poses.TrackedHand(world, seed=3)
        truth = true_axes_in_camera(world, world.true_positions())
        behaviour, _ = identify(world, hand, QUICK_SETTINGS, 120.0, SWEPT)
        assert behaviour.progress == "done", behaviour.error
        index = {j.name: i for i, j in enumerate(description.joints)}
        return description, {j["name"]: (j["fit"].joint, truth[index[j["name"]]]) for j in behaviour.joints}


def test_the_rail_is_a_slide_in_the_simulator(identified):
    description, _ = identified
    assert [j.type for j in description.joints if j.name in SWEPT] == [PRISMATIC, REVOLUTE]


def test_the_rail_is_identified_as_prismatic_along_its_true_direction(identified):
    _, joints = identified
    joint, (true_direction, _) = joints["shoulder_rail"]
    assert joint.type == PRISMATIC
    assert angle_deg(joint.direction, true_direction) <= MAX_DIRECTION_ERROR_DEG


def test_a_hinge_of_the_same_arm_stays_revolute(identified):
    _, joints = identified
    joint, (true_direction, true_point) = joints["elbow_flexion"]
    assert joint.type == REVOLUTE
    assert angle_deg(joint.direction, true_direction) <= MAX_DIRECTION_ERROR_DEG
    offset = np.asarray(joint.point) - true_point
    assert np.linalg.norm(offset - (offset @ true_direction) * true_direction) < 0.005
