"""A real Kinect's own depth errors (the `real` realism level): the per-pixel noise keeps sigma_z, is
correlated over about four pixels, and a fixed pattern of a few millimetres stays from frame to frame,
drawn per device from the world's seed; an edge's pixels stray from it by the lateral noise of Nguyen
et al., which grows with the surface's angle."""
import numpy as np
import pytest

from amb_harness.metrics.depth_noise import correlation_length_px, edge_straying_px, fixed_pattern_rms, temporal_sigma
from amb_harness.sim.kinect import axial_sigma_m
from amb_harness.sim.kinect_device import lateral_sigma_px
from amb_harness.sim.noise_targets import (
    CENTRE_PATCH, board_edge_columns, board_edge_of, edge_board_world, flat_wall_world, wall_depths_m
)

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


@pytest.mark.parametrize("degrees", [0, 70])
def test_an_edge_strays_by_the_lateral_noise_of_its_surfaces_angle(description, degrees):
    with edge_board_world(description, 1.0, np.radians(degrees), realism="real") as world:
        columns = board_edge_columns(world, FRAMES, 1.0)
        true_columns = board_edge_of(world.frame_truth().depth_noise_free_m, 1.0)
    assert np.abs(columns.mean(axis=0) - true_columns).mean() < 1.0   # about the true edge
    assert edge_straying_px(columns) == pytest.approx(float(lateral_sigma_px(np.radians(degrees))), rel=0.2)


def test_the_surface_angle_is_that_of_the_nearer_surface_at_an_edge(description):
    with edge_board_world(description, 1.0, np.radians(60), realism="real") as world:
        depth = world.frame_truth().depth_noise_free_m
        centre = world.description.camera.width // 2
        row = np.arange(200, 280)
        last = np.array([centre - 40 + np.flatnonzero(depth[r, centre - 40:centre + 40] < 1.5).max() for r in row])
        angles = world.kinect_device._surface_angles(depth, row, last)
    np.testing.assert_allclose(np.degrees(angles), 60.0, atol=1.0)


def test_the_colour_is_registered_to_the_depth_only_to_within_its_drawn_offset(description):
    # The board (the table's brown) against the wall: its right edge gives the offset across, its top edge
    # the offset down, in depth and in colour alike.
    with edge_board_world(description, 1.0, 0.0, realism="real") as world:
        rgb, depth = world.render_noise_free()
        du, dv = world.kinect_device.colour_offset_px
    assert 1 <= np.hypot(du, dv) <= 3
    board_depth = (depth > 0) & (depth < 1.5)
    board_colour = rgb[..., 0].astype(int) - rgb[..., 2].astype(int) > 65
    rows, columns = slice(150, 330), slice(100, 300)

    def last_across(mask):            # per row, the board's last column
        return np.median([np.flatnonzero(row).max() for row in mask[rows]])

    def first_down(mask):             # per column, the board's first row
        return np.median([np.flatnonzero(column).min() for column in mask[:, columns].T])

    assert last_across(board_depth) - last_across(board_colour) == du
    assert first_down(board_depth) - first_down(board_colour) == dv


@pytest.mark.parametrize("realism", ["ideal", "real"])
def test_a_real_devices_exposure_and_white_balance_wander(description, realism):
    with flat_wall_world(description, 1.0, realism=realism) as world:
        means = []
        for _ in range(40):                      # frames 2 s apart, about the exposure's own time
            means.append(world.capture(depth=False).rgb[CENTRE_PATCH].reshape(-1, 3).mean(axis=0))
            world.advance(2.0)
    log_means = np.log(np.array(means))
    brightness = log_means.mean(axis=1).std()
    balance = (log_means[:, 0] - log_means[:, 1]).std()
    if realism == "ideal":
        assert brightness < 0.002 and balance < 0.002
    else:   # 3 % exposure and 1.5 % per channel (ColourDrift), estimated from 40 correlated frames
        assert 0.012 < brightness < 0.07
        assert 0.008 < balance < 0.045
