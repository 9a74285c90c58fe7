"""The simulated robot through the EPOS path: EposRobot drives simulated EPOS nodes over the socketpair, the
nodes' motors are the SimWorld's joints, one simulated clock; and the wave behaviour (Sec. 4.2.1) runs over
it unchanged and finds what it finds over the direct SimRobot."""
import numpy as np
import pytest

pytest.importorskip("mujoco")
amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.sim import SimWorld  # noqa: E402
from amb_harness.sim.epos_robot import EposSimCamera, WorldJoints, start_epos_robot  # noqa: E402
from amb_harness.sim.hand_scenes import box_iou, hand_box, make_scene  # noqa: E402
from amb_harness.sim.robot import SimCamera, SimRobot  # noqa: E402
from amb_harness.support.robot_description import load_robot_description  # noqa: E402

WAVE_SCENE_SEED = 5


@pytest.fixture(scope="module")
def description():
    return load_robot_description()


def max_speeds(description):
    return [joint.max_speed_rad_s for joint in description.joints]


def test_a_move_over_the_bus_moves_the_world_joint_in_the_buses_time(description):
    with SimWorld(description, seed=3) as world:
        robot = start_epos_robot(world)
        assert world.time_s == pytest.approx(robot.now_s(), abs=1e-12) and world.time_s > 0
        start, _ = robot.read_positions()
        assert start == pytest.approx(world.measured_positions(), abs=1e-4)
        wrist = description.joint_names.index("wrist_flexion")
        target = np.array(start)
        target[wrist] += 0.1
        before = robot.statistics()
        t0 = robot.now_s()
        robot.command_positions(target.tolist(), max_speeds(description))
        robot.wait_until_settled(5.0)
        count = description.joints[wrist].encoder_count_rad
        measured = world.measured_positions()
        assert measured[wrist] == pytest.approx(target[wrist], abs=count)
        others = [j for j in range(len(target)) if j != wrist]
        assert measured[others] == pytest.approx(np.array(start)[others], abs=count)
        read, read_time = robot.read_positions()
        assert read == pytest.approx(measured.tolist(), abs=2 * count)
        assert robot.now_s() - read_time <= 0.011  # positions from the last SYNC's TPDOs
        # 100 Hz read-back while it moved (Sec. 3.2.1).
        elapsed = robot.now_s() - t0
        assert robot.statistics()["syncs"] - before["syncs"] == pytest.approx(100 * elapsed, abs=2)
        assert not robot.halted


def test_a_target_outside_the_exploratory_space_is_refused_before_the_bus(description):
    with SimWorld(description, seed=3) as world:
        robot = start_epos_robot(world)
        start, _ = robot.read_positions()
        target = list(start)
        target[0] = description.joints[0].upper_rad  # inside the joint limits, past the exploratory space
        with pytest.raises(ValueError, match="neck_pan.*exploratory joint space"):
            robot.command_positions(target, max_speeds(description))
        robot.run_until(robot.now_s() + 0.5)
        assert world.measured_positions() == pytest.approx(start, abs=1e-4)


def test_a_failing_joint_model_fails_the_robots_calls_with_its_error(description):
    class BrokenJoints(WorldJoints):
        def move(self, joint, target_rad, speed_rad_s):
            raise RuntimeError(f"joint {joint} jammed")

    with SimWorld(description, seed=3) as world:
        robot = amb_core.SimulatedEposRobot(str(description.path), BrokenJoints(world))
        robot.start()
        target, _ = robot.read_positions()
        target[2] += 0.05
        robot.command_positions(target, max_speeds(description))
        with pytest.raises(RuntimeError, match="joint model failed: move: .*jammed"):
            robot.wait_until_settled(2.0)


def locate(description, scene, over_epos):
    with SimWorld(description, seed=scene.seed, scene=scene.scene, start_positions=scene.start_positions) as world:
        if over_epos:
            robot = start_epos_robot(world)
            camera = EposSimCamera(world, robot, depth=False)
        else:
            robot, camera = SimRobot(world), SimCamera(world, depth=False)
        result = amb_core.locate_hand_with_wave(robot, camera, str(description.path))
        truth = hand_box(world.frame_truth().hand_mask)
        statistics = robot.statistics() if over_epos else None
        return result, truth, statistics


def test_the_wave_runs_unchanged_over_the_epos_robot_and_finds_the_same_hand(description):
    scene = make_scene(description, WAVE_SCENE_SEED, distractors=False)
    direct, direct_truth, _ = locate(description, scene, over_epos=False)
    epos, epos_truth, statistics = locate(description, scene, over_epos=True)
    assert direct["outcome"] == "found", direct["reason"]
    assert epos["outcome"] == "found", epos["reason"]

    def corners(box):
        x, y, w, h = box
        return x, y, x + w, y + h

    # The same hand: both boxes on the true hand and on each other. The bus hands each set-point over one
    # SYNC and a handshake later (10-40 ms), so the flow differs in detail and the boxes may by a block.
    assert box_iou(corners(epos["box"]), epos_truth) >= 0.5
    assert box_iou(corners(direct["box"]), direct_truth) >= 0.5
    assert box_iou(corners(epos["box"]), corners(direct["box"])) >= 0.7
    assert len(epos["episodes"]) == len(direct["episodes"])
    assert epos["blocks"] == pytest.approx(direct["blocks"], rel=0.2)
    # Every command went over the bus at 100 Hz, none refused at the frame encoder.
    assert statistics["syncs"] > 100 * 3
    assert statistics["refused_targets"] == 0 and statistics["emergencies"] == 0
