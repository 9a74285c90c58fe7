"""The simulated robot and camera the hand-finding behaviours run over: time moves only by grabbing and
settling, and a command outside the exploratory limits is refused, counted, and moves nothing."""
import numpy as np
import pytest

pytest.importorskip("mujoco")

from amb_harness.sim import JointLimitError, SimWorld  # noqa: E402
from amb_harness.sim.robot import SimCamera, SimRobot  # noqa: E402
from amb_harness.support.robot_description import exploratory_limits  # noqa: E402
from amb_harness.support.robot_description import load_robot_description  # noqa: E402


@pytest.fixture(scope="module")
def description():
    return load_robot_description()


def test_grab_advances_one_camera_period_and_settling_reaches_the_target(description):
    with SimWorld(description, seed=3) as world:
        robot, camera = SimRobot(world), SimCamera(world)
        rgb, depth, time_s, _ = camera.grab()
        assert rgb.shape == (description.camera.height, description.camera.width, 3)
        assert depth.shape == rgb.shape[:2] and depth.dtype == np.uint16
        assert time_s == pytest.approx(1.0 / description.camera.rate_hz)
        positions, _ = robot.read_positions()
        target = np.array(positions)
        wrist = description.joint_names.index("wrist_flexion")
        target[wrist] += 0.1
        robot.command_positions(target.tolist(), [j.max_speed_rad_s for j in description.joints])
        assert robot.wait_until_settled(5.0)
        assert robot.read_positions()[0][wrist] == pytest.approx(target[wrist], abs=1e-4)
        assert world.time_s > time_s


def test_a_command_outside_the_exploratory_limits_is_refused_and_counted(description):
    with SimWorld(description, seed=3) as world:
        robot = SimRobot(world)
        before, _ = robot.read_positions()
        target = np.array(before)
        target[0] = exploratory_limits(description.joints[0])[1] + 0.01  # inside the joint's full range
        with pytest.raises(JointLimitError, match="neck_pan.*exploratory"):
            robot.command_positions(target.tolist(), [j.max_speed_rad_s for j in description.joints])
        assert robot.refused == 1 and robot.commands == []
        robot.wait_until_settled(1.0)
        assert robot.read_positions()[0] == pytest.approx(before)
