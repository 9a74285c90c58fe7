"""A real Kinect's own depth errors (the `real` realism level): the per-pixel noise keeps sigma_z, is
correlated over about four pixels, and a fixed pattern of a few millimetres stays from frame to frame,
drawn per device from the world's seed."""
import numpy as np
import pytest

from amb_harness.metrics.depth_noise import correlation_length_px, fixed_pattern_rms, temporal_sigma
from amb_harness.sim.flat_wall import flat_wall_world, wall_depths_m
from amb_harness.sim.kinect import axial_sigma_m

FRAMES = 6


def wall(description, distance, realism, seed=0):
    with flat_wall_world(description, distance, seed=seed, realism=realism) as world:
        return wall_depths_m(world, FRAMES), world.kinect_device


@pytest.mark.parametrize("distance", [1.0, 2.0])
def test_a_real_device_keeps_sigma_z_and_correlates_it_over_its_window(description, distance):
    (measured, true), device = wall(description, distance, "real")
    assert np.all(measured > 0)
    sigma, _ = temporal_sigma(measured, true)
    assert sigma == pytest.approx(axial_sigma_m(distance), rel=0.10)
    # The blur's own 1/e length is 4 px; the quantisation to whole disparity steps shortens it a little.
    assert device.correlation_length_px == pytest.approx(4.0)
    assert 2.5 < correlation_length_px(measured) < 4.5


def test_an_ideal_device_has_independent_pixels_and_no_fixed_pattern(description):
    (measured, true), device = wall(description, 1.0, "ideal")
    assert device is None
    assert correlation_length_px(measured) < 1.0
    assert fixed_pattern_rms(*temporal_sigma(measured, true), FRAMES) < 0.2e-3


def test_the_fixed_pattern_is_millimetres_at_1_to_2_m_and_the_devices_own(description):
    (near, near_true), device = wall(description, 1.0, "real")
    (far, far_true), same_device = wall(description, 2.0, "real")
    np.testing.assert_array_equal(device.disparity_offset_quanta, same_device.disparity_offset_quanta)
    near_rms = fixed_pattern_rms(*temporal_sigma(near, near_true), FRAMES)
    far_rms = fixed_pattern_rms(*temporal_sigma(far, far_true), FRAMES)
    assert 0.3e-3 < near_rms < 3e-3
    assert far_rms == pytest.approx(4 * near_rms, rel=0.35)   # a disparity offset: a depth error in z^2
    (_, _), other = wall(description, 1.0, "real", seed=1)
    assert not np.allclose(other.disparity_offset_quanta, device.disparity_offset_quanta)
