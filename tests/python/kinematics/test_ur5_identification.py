"""The second arm, a UR5 on the table before a fixed Kinect (robots/ur5), identified by the whole chain
against the simulator's truth: the hand found by its wave and centred, its model built, IdentifyKinematics
sweeping the six joints at the robot file's settings, and every axis comes out where it is. Two parts of the
pipeline carry this arm: the hand model keeps out the wrist 2 housing behind the hand, which the wrist turn
does not turn (its first view holds only the wave's blocks, and no merge adds what a reference view shows
standing still: with the housing in, the tracked turn lagged the wrist by degrees), and the axis fit takes
the joints' angles from their readings (with the tracked rotations' angles the long levers turn a slightly
short tracked turn of the shoulder lift into millimetres off its axis)."""
from pathlib import Path

import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.metrics.kinematics import angle_deg  # noqa: E402
from amb_harness.metrics.true_axes import line_distance, true_axes_in_camera  # noqa: E402
from amb_harness.runs.chain import run_chain  # noqa: E402
from amb_harness.support.model_file import load_model  # noqa: E402
from amb_harness.support.robot_description import load_robot_description  # noqa: E402

UR5 = Path(__file__).resolve().parents[3] / "robots" / "ur5" / "ur5.toml"
MAX_AXIS_POSITION_MM = 2.0    # amb eval chain's targets
MAX_AXIS_DIRECTION_DEG = 0.5


@pytest.fixture(scope="module")
def identified(tmp_path_factory):
    """(joint name, fitted direction, fitted point, true direction, true point) per joint, in sweep order."""
    found = []

    def against_truth(run, world, camera):
        if not run.result["ok"]:
            return
        model = load_model(run.folder / "model.json")
        reference = np.asarray(run.records["hand_model"]["readings"]) + world.robot_truth()["homing_offsets"]
        truth = true_axes_in_camera(world, reference)
        for joint in sorted(model.joints, key=lambda j: j["robot_joint"]):
            found.append((joint["name"], np.asarray(joint["direction"]), np.asarray(joint["point"]),
                          *truth[joint["robot_joint"]]))

    run = run_chain(UR5, 0, False, tmp_path_factory.mktemp("ur5") / "models", score=against_truth)
    assert run.result["ok"], run.result["reason"]
    return found


def test_every_joint_of_the_ur5_is_identified(identified):
    assert [name for name, *_ in identified] == load_robot_description(UR5).joint_names


@pytest.mark.parametrize("joint", range(6))
def test_each_axis_is_where_the_simulator_has_it(identified, joint):
    name, direction, point, true_direction, true_point = identified[joint]
    assert angle_deg(direction, true_direction) <= MAX_AXIS_DIRECTION_DEG, name
    assert line_distance(point, true_point, true_direction) * 1e3 <= MAX_AXIS_POSITION_MM, name
