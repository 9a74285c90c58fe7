"""libcore's kinematics through the pybind11 module: screws, axis fits, the chain, DH, IK."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")


def random_unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def test_screws_round_trip():
    rng = np.random.default_rng(1)
    for _ in range(100):
        direction, point = random_unit(rng), rng.uniform(-1, 1, 3)
        angle, shift = rng.uniform(0.01, np.pi - 0.01), rng.uniform(-0.5, 0.5)
        T = amb_core.screw_to_transform(direction, point, angle, shift)
        screw = amb_core.screw_from_transform(T, reference_point=point + 0.3 * direction)
        assert screw.kind == "rotation"
        back = amb_core.screw_to_transform(screw.direction, screw.point, screw.angle_rad, screw.displacement_m)
        np.testing.assert_allclose(back, T, atol=1e-12)
        # the point is on the axis, the one nearest the reference
        np.testing.assert_allclose(screw.point, point + 0.3 * direction, atol=1e-9)


def test_bad_input_raises_with_the_reason():
    with pytest.raises(amb_core.CoreError, match="not orthonormal"):
        amb_core.screw_from_transform(np.diag([1.1, 1, 1, 1]))
    with pytest.raises(ValueError, match="4x4"):
        amb_core.screw_from_transform(np.eye(3))
    chain = amb_core.Chain(2)
    with pytest.raises(amb_core.CoreError, match="both driven by robot_joint 0"):
        chain.set([amb_core.Joint("revolute", 0, np.array([0, 0, 1.0]), np.zeros(3)),
                   amb_core.Joint("revolute", 0, np.array([1.0, 0, 0]), np.zeros(3))], np.eye(4))
    with pytest.raises(ValueError, match="'revolute' or 'prismatic'"):
        amb_core.Joint("helical", 0, np.array([0, 0, 1.0]), np.zeros(3))


def test_axis_fit_of_a_noisy_sweep():
    rng = np.random.default_rng(2)
    direction, point = np.array([0.0, 0.6, 0.8]), np.array([0.1, 0.2, 0.9])
    hand = np.eye(4)
    hand[:3, 3] = [0.3, 0.1, 0.7]
    fit = amb_core.AxisFit(max_poses=200, min_rotation_rad=np.radians(2))
    for q in np.linspace(-0.4, 0.4, 161):
        T = amb_core.screw_to_transform(direction, point, q, 0.0) @ hand
        T[:3, 3] += rng.normal(scale=1e-3, size=3)
        fit.add(T, q)
    estimate = fit.solve(reference_point=hand[:3, 3])
    assert estimate.joint.type == "revolute" and estimate.poses == 161
    assert np.degrees(np.arccos(estimate.joint.direction @ direction)) < 0.5
    offset = estimate.joint.point - point
    assert np.linalg.norm(offset - (offset @ direction) * direction) < 2e-3
    assert estimate.motion_per_reading == pytest.approx(1.0, abs=0.01)
    assert 0 < estimate.direction_sigma_rad < np.radians(0.5)


def test_forward_inverse_and_dh(planar_chain):
    chain = planar_chain
    q1, q2 = 0.4, -0.7
    T = chain.forward(np.array([q1, q2]))
    expected = [0.3 * np.cos(q1) + 0.25 * np.cos(q1 + q2), 0.3 * np.sin(q1) + 0.25 * np.sin(q1 + q2), 0]
    np.testing.assert_allclose(T[:3, 3], expected, atol=1e-12)

    readings, converged, result = chain.inverse(T, np.array([-2.0, -2.0]), np.array([2.0, 0.0]), np.zeros(2),
                                                amb_core.IkOptions(rotation_weight_m=0.0, position_tolerance_m=1e-8))
    assert converged and result.position_error_m < 1e-8
    np.testing.assert_allclose(chain.forward(readings)[:3, 3], expected, atol=1e-8)
    assert readings[1] <= 0.0  # the elbow stayed within its limit

    rows, base, tool = chain.to_dh()
    # The link between the axes is a row; the last frame sits on the last axis and the hand's 0.25 m is the tool.
    assert [r.a_m for r in rows] == pytest.approx([0.3, 0.0])
    np.testing.assert_allclose(tool[:3, 3], [0.25, 0, 0], atol=1e-12)
    back = amb_core.Chain(2)
    back.set_dh(rows, base, tool)
    np.testing.assert_allclose(back.forward(np.array([q1, q2])), T, atol=1e-12)
