"""The ISO 9283 procedure (runs/iso9283.py): Eq. 3.1-3.5 against positions whose spread is known in closed
form, the nominal kinematics against the world's truth, and the procedure of Sec. 3.3.1 over the EPOS path."""
import math

import numpy as np
import pytest

from amb_harness.runs import iso9283


def test_positions_on_a_sphere_about_their_mean_have_r_equal_to_its_radius():
    centre, radius = np.array([0.4, -0.1, 0.9]), 0.003
    directions = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    r, mean_distance, sigma = iso9283.repeatability(centre + radius * directions)
    assert mean_distance == pytest.approx(radius, rel=1e-9)
    assert sigma == pytest.approx(0.0, abs=1e-12)
    assert r == pytest.approx(radius, rel=1e-9)


def test_two_spreads_give_their_mean_plus_three_sample_deviations():
    # Along x at -a, +a, -b, +b: the mean is 0, l = (a, a, b, b), l_bar = (a + b) / 2 and, with N - 1 = 3
    # in Eq. 3.5, sigma = |a - b| / sqrt(3).
    a, b = 0.001, 0.004
    points = [[-a, 0, 0], [a, 0, 0], [-b, 0, 0], [b, 0, 0]]
    r, mean_distance, sigma = iso9283.repeatability(points)
    assert mean_distance == pytest.approx((a + b) / 2)
    assert sigma == pytest.approx(abs(a - b) / math.sqrt(3))
    assert r == pytest.approx((a + b) / 2 + 3 * abs(a - b) / math.sqrt(3))


def test_bad_positions_are_refused_naming_the_shape():
    with pytest.raises(ValueError, match=r"N >= 2 positions \(N x 3\), got shape \(1, 3\)"):
        iso9283.repeatability([[0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"got shape \(3, 2\)"):
        iso9283.repeatability(np.zeros((3, 2)))


@pytest.fixture(scope="module")
def description():
    pytest.importorskip("mujoco")
    from amb_harness.support.robot_description import load_robot_description
    return load_robot_description()


def test_nominal_kinematics_at_the_true_angles_is_the_true_hand(description):
    from amb_harness.sim import SimWorld
    with SimWorld(description, seed=4) as world:
        offsets = world.robot_truth()["homing_offsets"]
        true_hand = iso9283.true_hand_position(world)
        at_true_angles = iso9283.nominal_hand_position(world, world.measured_positions() + offsets)
        at_encoder_angles = iso9283.nominal_hand_position(world, world.measured_positions())
    assert at_true_angles == pytest.approx(true_hand, abs=1e-9)
    assert np.linalg.norm(at_encoder_angles - true_hand) > 1e-3  # the hidden offsets move the hand


def test_fewer_than_two_repetitions_are_refused(description):
    with pytest.raises(ValueError, match="at least 2 repetitions"):
        iso9283.measure_arm(description, seed=0, repetitions=1)


def test_the_arm_returns_to_its_mark_over_the_epos_path(description):
    pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")
    metrics = iso9283.measure_arm(description, seed=0, repetitions=3)
    assert not metrics["halted"]
    assert metrics["mean_move_away_mm"] > 50.0  # it did go away each time
    # The rigid simulated arm returns to the same encoder counts: r within a micron (not comparable with
    # the thesis's 2.91 mm, which came from play in BERT's joints, and reported so).
    assert metrics["repeatability_mm"] <= 1e-3
    assert metrics["repeatability_comparable"] is False
    # At target reached every joint is within one encoder count: the hand within that much of each
    # joint's turn at a reach of at most 1 m, and r = l_bar + 3 sigma within 8 times the sum.
    counts_m = sum(j.encoder_count_rad * 1.0 for j in description.joints if j.group == "arm")
    assert metrics["repeatability_at_target_reached_mm"] <= 8 * 1e3 * counts_m
    assert metrics["repeatability_mm"] <= metrics["repeatability_at_target_reached_mm"]
    assert metrics["accuracy_mm"] > 1.0  # unhomed: the power-on offsets show


def test_with_play_in_its_joints_the_arm_repeats_as_the_thesis_measured_bert(description):
    pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")
    metrics = iso9283.measure_arm(description, seed=0, repetitions=10, realism="real")
    assert not metrics["halted"]
    assert metrics["repeatability_comparable"] is True
    # Sec. 3.3.1: 2.91 mm over 10 returns; the simulator is to give it within a factor of 1.5.
    assert 2.91 / 1.5 <= metrics["repeatability_mm"] <= 2.91 * 1.5
