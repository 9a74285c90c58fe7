"""The simulated robot's joints as its controllers see them: encoders off by the hidden offset, limits
(in the robot's own frame) and speeds kept over any sequence of commands, the rendered pose the true one."""
import mujoco
import numpy as np
import pytest

from amb_harness.sim import JointLimitError
from amb_harness.support.robot_description import exploratory_limits


def test_encoders_read_the_true_angle_less_the_hidden_offset(make_world, description):
    offsets = np.array([0.07, -0.03, 0.01, -0.08, 0.05, 0.02, -0.06, 0.04, -0.01])
    world = make_world(seed=3, homing_offsets=offsets)
    start = np.array(description.start_positions_rad)
    np.testing.assert_allclose(world.measured_positions(), start - offsets, rtol=0, atol=1e-15)
    world.command(world.measured_positions() + 0.05)
    for _ in range(20):
        world.advance(1 / 30)
        np.testing.assert_allclose(world.true_positions() - world.measured_positions(), offsets, rtol=0, atol=1e-14)
    truth = world.frame_truth()
    np.testing.assert_allclose(truth.joints_true - truth.joints_measured, offsets, rtol=0, atol=1e-14)
    np.testing.assert_array_equal(truth.joints_measured, world.measured_positions())
    np.testing.assert_array_equal(world.robot_truth()["homing_offsets"], offsets)


def test_drawn_offsets_come_from_the_seed_and_stay_within_alpha(make_world, description):
    alphas = np.array([joint.homing_uncertainty_rad for joint in description.joints])
    first, again, other = (make_world(seed=s).robot_truth()["homing_offsets"] for s in (5, 5, 6))
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)
    for offsets in (first, other):
        assert np.all(np.abs(offsets) <= alphas) and np.abs(offsets).max() > 0.2 * alphas.max()


def test_the_rendered_model_holds_the_true_angles(make_world, description):
    world = make_world(seed=1)
    world.command(world.measured_positions() - 0.1)
    world.advance(0.4)
    world.frame_truth()
    for joint, angle in zip(description.joints, world.true_positions()):
        address = world.model.jnt_qposadr[mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)]
        assert world.data.qpos[address] == angle


def test_no_joint_exceeds_its_speed_or_range_over_random_commands(make_world, description):
    world = make_world(seed=11)
    rng = np.random.default_rng(0)
    lows, highs = np.array([exploratory_limits(j) for j in description.joints]).T
    max_speeds = np.array([joint.max_speed_rad_s for joint in description.joints])
    lower = np.array([joint.lower_rad for joint in description.joints])
    upper = np.array([joint.upper_rad for joint in description.joints])
    dt = 2e-3
    previous = world.true_positions()
    fastest = np.zeros(len(description.joints))
    refused = 0
    for _ in range(25):
        # Inside the exploratory joint space; one command in four has a joint beyond its limits (refused).
        targets = rng.uniform(lows, highs)
        if rng.random() < 0.25:
            beyond = rng.integers(len(targets))
            targets[beyond] = rng.choice([lower[beyond] - 0.01, upper[beyond] + 0.01])
        speeds = rng.uniform(0.5, 1.0) * max_speeds
        try:
            world.command(targets, speeds)
        except JointLimitError:
            refused += 1
        for _ in range(int(rng.uniform(0.05, 1.5) / dt)):     # often a new command mid-move
            world.advance(dt)
            true, measured = world.true_positions(), world.measured_positions()
            fastest = np.maximum(fastest, np.abs(true - previous) / dt)
            # The limits hold in the robot's own frame; the true angle is off by the hidden offset.
            assert np.all(measured >= lower) and np.all(measured <= upper)
            previous = true
    assert 0 < refused < 25
    assert np.all(fastest <= max_speeds * (1 + 1e-9))
    assert np.all(fastest > 0.5 * max_speeds)        # the sequence did drive every joint hard


def test_a_refused_command_moves_nothing(make_world):
    refusing, twin = make_world(seed=2), make_world(seed=2)
    for world in (refusing, twin):
        world.command(world.measured_positions() + 0.2)
        world.advance(0.3)
    targets = refusing.measured_positions()
    targets[1] = -5.0
    with pytest.raises(JointLimitError, match="^neck_tilt: target -5 rad is outside the joint limits"):
        refusing.command(targets)
    for _ in range(30):             # the earlier move goes on exactly as in the world that was never refused
        for world in (refusing, twin):
            world.advance(0.1)
        np.testing.assert_array_equal(refusing.measured_positions(), twin.measured_positions())


def test_a_move_settles_on_its_target(make_world):
    world = make_world(seed=4)
    targets = world.measured_positions() + np.linspace(-0.2, 0.2, 9)
    world.command(targets)
    assert not world.is_settled()
    for _ in range(300):
        if world.is_settled():
            break
        world.advance(1 / 30)
    assert world.is_settled()
    np.testing.assert_allclose(world.measured_positions(), targets, atol=3.2e-5)   # one encoder count
