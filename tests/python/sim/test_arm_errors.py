"""A geared arm's errors (the `real` realism level): the links sag under gravity by the joint's
compliance and rest on one side of its play, the side gravity pulls to or, where gravity barely loads
the joint, where the link was until the motor takes up the play and pushes it; the encoders still read
the motors."""
import dataclasses

import numpy as np
import pytest

from amb_harness.sim.arm_errors import ArmErrorsError, load_arm_error_parameters


def settle(world):
    """Until the motors reach their targets, and then the links stop ringing."""
    while not world.is_settled():
        world.advance(0.05)
    world.advance(5.0)


def test_ideal_links_are_the_motors_and_real_ones_sag_by_play_and_compliance(make_world, description):
    ideal = make_world(seed=2)
    real = make_world(seed=2, realism="real")
    np.testing.assert_array_equal(ideal.measured_positions(), real.measured_positions())
    motors = real.measured_positions() + real.robot_truth()["homing_offsets"]
    np.testing.assert_array_equal(ideal.true_positions(), motors)
    parameters = load_arm_error_parameters(description)
    shoulder = description.joint_names.index("shoulder_flexion")
    links = real.true_positions()
    tau = real._arm.gravity_torques(links)
    assert abs(tau[shoulder]) > 1.0   # the arm's weight hangs on the shoulder
    expected = motors[shoulder] - np.sign(tau[shoulder]) * parameters.backlash_rad[shoulder] / 2 \
        - tau[shoulder] / parameters.stiffness_nm_per_rad[shoulder]
    assert links[shoulder] == pytest.approx(expected, abs=1e-9)
    assert 0.5 < np.degrees(abs(links[shoulder] - motors[shoulder])) < 5.0


def test_a_joint_gravity_barely_loads_rests_on_the_side_it_was_last_pushed_from(make_world, description):
    world = make_world(seed=4, realism="real")
    parameters = load_arm_error_parameters(description)
    light = lightest_joint(world, parameters)
    home = world.measured_positions()
    links = []
    for approach in (+0.1, -0.1):   # come back to the same reading from above, then from below
        away = home.copy()
        away[light] += approach
        world.command(away)
        settle(world)
        world.command(home)
        settle(world)
        links.append(world.true_positions()[light])
    # Driven down to it, the link lags above the motor by half the play; driven up, below it.
    assert links[0] - links[1] == pytest.approx(parameters.backlash_rad[light], rel=0.05)


def lightest_joint(world, parameters):
    tau = world._arm.gravity_torques(world.true_positions())
    light = int(np.argmin(np.abs(tau) + 1e3 * (parameters.backlash_rad == 0)))
    assert abs(tau[light]) < parameters.preload_torque_nm
    return light


def test_a_reversing_motor_crosses_the_play_before_its_link_moves(make_world, description):
    world = make_world(seed=4, realism="real")
    parameters = load_arm_error_parameters(description)
    tau = world._arm.gravity_torques(world.true_positions())
    joint = int(np.argmax(parameters.backlash_rad * (np.abs(tau) < parameters.preload_torque_nm / 3)))
    target = world.measured_positions()
    target[joint] += 0.2
    world.command(target)
    world.advance(0.3)                       # mid-move up: the link lags half the play behind its motor
    target[joint] -= 0.4
    world.command(target)                    # reverse
    offset = world.robot_truth()["homing_offsets"][joint]

    def motor_and_gear():                    # the gear's output: the motor and the link's place in the play
        motor = world.measured_positions()[joint] + offset
        return motor, motor + world._arm._play[joint]

    motor_before, gear_before = motor_and_gear()
    standing = 0
    for _ in range(1000):                    # in steps of 1 ms, so each is monotone to within micro-radians
        world.advance(1e-3)
        motor, gear = motor_and_gear()
        assert abs(gear - gear_before) <= abs(motor - motor_before) + 1e-9   # never a jump past its motor
        standing += abs(motor - motor_before) > 1e-5 and abs(gear - gear_before) < 1e-9
        motor_before, gear_before = motor, gear
    assert standing > 10                     # the motor moved on while the link stood in the play
    assert gear - motor == pytest.approx(parameters.backlash_rad[joint] / 2, abs=1e-12)   # pushed down now


def test_a_link_rings_after_a_move_and_dies_away_to_its_sag(make_world, description):
    world = make_world(seed=3, realism="real")
    parameters = load_arm_error_parameters(description)
    shoulder = description.joint_names.index("shoulder_flexion")
    target = world.measured_positions()
    target[shoulder] += 0.1
    world.command(target)
    while not world.is_settled():
        world.advance(0.01)
    deflections = []
    for _ in range(300):                     # 3 s after the EPOS would say the target is reached
        world.advance(0.01)
        deflections.append(world._arm._deflection[shoulder])
    deflections = np.array(deflections)
    links = world.true_positions()
    sag = -world._arm.gravity_torques(links)[shoulder] / parameters.stiffness_nm_per_rad[shoulder]
    first, last = np.ptp(deflections[:50]), np.ptp(deflections[-50:])
    assert first > 1e-3                       # it rings by a milliradian or more after stopping
    assert last < first / 5                   # and dies away
    assert deflections[-1] == pytest.approx(sag, abs=max(last, 1e-6))
    # at about the joint's natural frequency sqrt(k / I)
    crossings = np.flatnonzero(np.diff(np.sign(deflections[:100] - deflections[-1])) != 0)
    period = 2 * np.mean(np.diff(crossings)) * 0.01
    assert 0.1 < period < 0.5


def test_the_links_do_not_depend_on_the_steps_time_was_advanced_by(make_world):
    fine, coarse = make_world(seed=5, realism="real"), make_world(seed=5, realism="real")
    for world in (fine, coarse):
        world.command(world.measured_positions() + 0.15)
    for _ in range(15):
        fine.advance(1 / 30)
    coarse.advance(0.5)
    for world in (fine, coarse):
        world.command(world.measured_positions() - 0.3)
    for _ in range(30):
        fine.advance(1 / 30)
    coarse.advance(1.0)
    np.testing.assert_allclose(fine.true_positions(), coarse.true_positions(), atol=1e-5)


@pytest.mark.parametrize("realism", ["ideal", "real"])
def test_true_links_of_a_captured_frames_readings_are_that_frames_truth(make_world, realism):
    world = make_world(seed=6, realism=realism)
    world.command(world.measured_positions() + 0.05)
    noted = []
    for _ in range(10):
        world.advance(1 / 30)
        frame = world.capture()
        noted.append((frame.time_s, world.measured_positions(), world.frame_truth().joints_true))
    world.advance(1.0)
    for time_s, readings, truth in noted:
        np.testing.assert_allclose(world.true_links(readings, time_s), truth, atol=1e-12)
    if realism == "real":                    # the arm's errors of a frame are kept only for frames captured
        with pytest.raises(ValueError, match="no frame was captured at"):
            world.true_links(noted[0][1], noted[0][0] + 0.5)


@pytest.mark.parametrize("text, message", [
    ('[arm]\npreload_torque_nm = -1\n', "arm.preload_torque_nm: expected a number >= 0"),
    ('[arm]\npreload_torque_nm = 0.3\n', "arm.damping_ratio: expected a number > 0"),
    ('[arm]\npreload_torque_nm = 0.3\ndamping_ratio = 1.5\n', "arm.damping_ratio: expected a number below 1"),
    ('[arm]\npreload_torque_nm = 0.3\ndamping_ratio = 0.03\n', "joint neck_pan: missing"),
    ('[arm]\npreload_torque_nm = 0.3\ndamping_ratio = 0.03\n[[joint]]\nname = "neck_pan"\nbacklash_rad = 0.01\n'
     'stiffness_nm_per_rad = 0\n', "joint neck_pan: stiffness_nm_per_rad: expected a number > 0"),
    ('[arm\n', "not valid TOML"),
])
def test_a_bad_simulation_file_is_named_with_its_key(tmp_path, description, text, message):
    (tmp_path / "simulation.toml").write_text(text)
    moved = dataclasses.replace(description, path=tmp_path / description.path.name)
    with pytest.raises(ArmErrorsError, match=message):
        load_arm_error_parameters(moved)
