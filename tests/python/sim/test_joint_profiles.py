"""EPOS-like profile position control: trapezoids that respect speed and acceleration, a lag that never
outruns them, and commands outside the limits refused whole."""
import math

import numpy as np
import pytest

from amb_harness.sim import JointLimitError
from amb_harness.sim.joint_profiles import LAG_S, JointProfiles, ProfileAxis, trapezoid


def sample_demand(axis, start, end, dt=1e-3):
    times = np.arange(start, end, dt)
    demand = np.array([axis.sample(t)[0] for t in times])
    return times, demand


@pytest.mark.parametrize("distance, speed, acceleration, duration", [
    (1.0, 0.5, 2.0, 1.0 / 0.5 + 0.5 / 2.0),        # trapezoid: d / v + v / a
    (0.04, 0.5, 2.0, 2 * math.sqrt(0.04 / 2.0)),     # triangle: 2 sqrt(d / a), never reaching v
    (-0.7, 1.0, 6.0, 0.7 / 1.0 + 1.0 / 6.0),
])
def test_move_from_rest_takes_the_time_optimal_duration(distance, speed, acceleration, duration):
    stretches = trapezoid(0.3, 0.0, 0.3 + distance, speed, acceleration)
    assert sum(d for d, _ in stretches) == pytest.approx(duration, rel=1e-12)
    assert all(abs(a) == acceleration or a == 0 for _, a in stretches)


def test_demand_keeps_to_speed_and_acceleration_and_ends_at_the_target():
    axis = ProfileAxis(0.2)
    axis.adopt(axis.plan(0.0, 1.1, 0.6, 2.5))
    times, demand = sample_demand(axis, 0.0, 3.0)
    velocity = np.diff(demand) / np.diff(times)
    acceleration = np.diff(velocity) / np.diff(times[1:])
    assert np.abs(velocity).max() <= 0.6 * (1 + 1e-9)
    assert np.abs(velocity).max() > 0.59                           # it does reach the profile speed
    assert np.abs(acceleration).max() <= 2.5 * (1 + 1e-6)
    assert axis.sample(3.0)[0] == 1.1 and axis.target == 1.1


def test_a_new_command_mid_move_reverses_smoothly_through_the_stopping_point():
    axis = ProfileAxis(0.0)
    axis.adopt(axis.plan(0.0, 1.0, 1.0, 4.0))
    times_before, demand_before = sample_demand(axis, 0.4, 0.5)
    axis.adopt(axis.plan(0.5, 0.0, 1.0, 4.0))     # moving at full speed towards +1: brake, come back
    times, demand = sample_demand(axis, 0.5, 2.0)
    times, demand = np.concatenate([times_before, times]), np.concatenate([demand_before, demand])
    velocity = np.diff(demand) / np.diff(times)
    assert np.abs(np.diff(velocity)).max() < 4.0 * 1e-3 * 1.01   # no jump in velocity
    # at 0.5 s: position 1/8 + 1 * 0.25 = 0.375, speed 1; it stops 1 / (2 * 4) further on
    assert demand.max() == pytest.approx(0.375 + 0.125, abs=1e-6)
    assert axis.sample(2.0)[0] == 0.0


def test_the_joint_lags_the_demand_but_never_outruns_it():
    axis = ProfileAxis(0.0)
    axis.adopt(axis.plan(0.0, 0.8, 1.0, 6.0))
    times = np.arange(0.0, 2.0, 1e-3)
    demand, actual = np.array([axis.sample(t) for t in times]).T
    assert np.abs(np.diff(actual) / 1e-3).max() <= 1.0 * (1 + 1e-9)
    cruising = (times > 0.5) & (times < 0.75)     # cruising from 1/6 s to 0.8 s
    np.testing.assert_allclose(demand[cruising] - actual[cruising], 1.0 * LAG_S, rtol=1e-6)  # v tau behind
    assert actual.min() >= 0.0 and actual.max() <= 0.8


def test_the_lag_solution_is_exact_whatever_the_sampling():
    axis = ProfileAxis(0.1)
    axis.adopt(axis.plan(0.0, -0.5, 0.7, 3.0))
    # tau y' = p - y, checked by central differences at arbitrary times
    for t in (0.05, 0.31, 0.77, 1.2):
        h = 1e-6
        derivative = (axis.sample(t + h)[1] - axis.sample(t - h)[1]) / (2 * h)
        demand, actual = axis.sample(t)
        assert LAG_S * derivative == pytest.approx(demand - actual, abs=1e-8)


@pytest.fixture
def profiles(description):
    offsets = np.linspace(-0.05, 0.05, len(description.joints))
    return JointProfiles(description.joints, np.array(description.start_positions_rad), offsets)


def test_a_target_outside_the_limits_is_refused_and_nothing_moves(profiles, description):
    targets = profiles.targets().copy()
    targets[:5] += 0.1                           # a valid move of the first joints...
    targets[5] = description.joints[5].upper_rad + 0.01   # ...and one beyond the elbow's limit
    before = profiles.measured(0.0)
    with pytest.raises(JointLimitError, match=r"^elbow_flexion: target 2\.31 rad is outside the joint limits"):
        profiles.command(0.0, targets)
    np.testing.assert_array_equal(profiles.measured(2.0), before)


def test_a_target_inside_the_limits_that_the_hidden_offset_pushes_past_the_end_stop_is_refused(profiles,
                                                                                                 description):
    joint = description.joints[-1]                  # wrist_deviation, offset +0.05: true = encoder + 0.05
    before = profiles.measured(0.0).copy()
    targets = profiles.targets().copy()
    targets[-1] = joint.upper_rad                   # inside the limits as the robot sees them
    with pytest.raises(JointLimitError, match=r"wrist_deviation: .* past its end stop"):
        profiles.command(0.0, targets)
    np.testing.assert_array_equal(profiles.measured(2.0), before)
    targets[-1] = joint.upper_rad - 0.05            # exactly at the end stop in the true frame
    profiles.command(0.0, targets)
    assert profiles.true(5.0)[-1] == pytest.approx(joint.upper_rad, abs=1e-12)


def test_speeds_above_the_joints_maximum_are_refused(profiles):
    speeds = [joint.max_speed_rad_s for joint in profiles.joints]
    speeds[2] *= 1.5
    with pytest.raises(ValueError, match=r"shoulder_flexion: profile speed 0\.75 rad/s must be in \(0, 0\.5\]"):
        profiles.command(0.0, profiles.targets(), speeds)


def test_wrong_number_of_targets_is_refused(profiles):
    with pytest.raises(ValueError, match="targets_rad: expected 9 values"):
        profiles.command(0.0, [0.0] * 8)
