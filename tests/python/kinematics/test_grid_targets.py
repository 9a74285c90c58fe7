"""The IK grid test's solver (runs/ik_grid.py): a target within reach is solved; one out of reach
comes back unsolved with the nearest attempt, and the joint that attempt left on its limit is named."""
from types import SimpleNamespace

import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.runs.ik_grid import joints_at_limits, solve  # noqa: E402

LOWER, UPPER = np.array([-2.0, -2.0]), np.array([2.0, 0.0])  # the elbow bends one way only
ARM = SimpleNamespace(joints=[SimpleNamespace(name="shoulder"), SimpleNamespace(name="elbow")])


def target_at(x, y, angle):
    T = np.eye(4)
    T[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
    T[:3, 3] = [x, y, 0.0]
    return T


def test_a_target_within_reach_is_solved(planar_chain):
    chain = planar_chain
    target = chain.forward(np.array([0.4, -0.7]))
    readings, converged = solve(chain, target, LOWER, UPPER, np.zeros(2), np.random.default_rng(0))
    assert converged
    np.testing.assert_allclose(chain.forward(readings)[:3, 3], target[:3, 3], atol=1e-3)
    assert joints_at_limits(ARM, readings, LOWER, UPPER) == []


def test_a_target_out_of_reach_names_the_joint_on_its_limit(planar_chain):
    chain = planar_chain
    readings, converged = solve(chain, target_at(0.7, 0.0, 0.0), LOWER, UPPER, np.array([0.1, -0.5]),
                                np.random.default_rng(0))
    assert not converged
    # The nearest the arm comes is stretched out: the elbow on its limit of 0.
    np.testing.assert_allclose(chain.forward(readings)[:3, 3], [0.55, 0.0, 0.0], atol=5e-3)
    assert joints_at_limits(ARM, readings, LOWER, UPPER) == ["elbow"]
