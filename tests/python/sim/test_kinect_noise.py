"""The simulated Kinect against its model: axial noise on a flat wall, the valid range, the projector's
shadow, jitter and drop-outs at edges, colour noise."""
import numpy as np
import pytest

from amb_harness.sim import SimWorld
from amb_harness.sim.kinect import COLOUR_SIGMA, EDGE_DROPOUT_PROBABILITY, axial_sigma_m
from amb_harness.sim.noise_targets import flat_wall_world, wall_depths_m


@pytest.fixture
def wall_at(description):
    """wall_at(distance) -> a world looking square on at a bare wall that far from the camera, closed after."""
    worlds = []

    def make(distance):
        worlds.append(flat_wall_world(description, distance))
        return worlds[-1]
    yield make
    for world in worlds:
        world.close()


@pytest.mark.parametrize("distance", [0.6, 1.0, 2.0])
def test_depth_noise_on_a_flat_wall_matches_sigma_z(wall_at, distance):
    measured, true = wall_depths_m(wall_at(distance), frames=3)
    np.testing.assert_allclose(true, distance, atol=1e-5)      # the wall is where it was put
    assert np.all(measured > 0)
    errors = measured - true                                    # every frame against the one truth
    sigma = axial_sigma_m(distance)
    assert abs(errors.mean()) < 0.1 * sigma
    assert errors.std() == pytest.approx(sigma, rel=0.10)


@pytest.mark.parametrize("distance, valid", [(0.35, False), (0.45, True), (3.8, True), (4.3, False)])
def test_readings_exist_only_between_0_4_and_4_m(wall_at, distance, valid):
    measured, _ = wall_depths_m(wall_at(distance), frames=1)
    if valid:
        assert np.mean(measured > 0) > 0.99
    else:
        assert np.all(measured == 0)


@pytest.fixture(scope="module")
def hand_frames(description):
    """Three frames of the start pose and their truth: the hand in front of the table and the wall."""
    with SimWorld(description, seed=5) as world:
        frames = []
        for _ in range(3):
            frames.append((world.capture(), world.frame_truth()))
            world.advance(1 / 30)
        return frames


def hand_edges(truth, side):
    """(row, column of the hand's outermost pixel on `side`, the column beyond it) for rows where the
    hand is in front of a smooth background for 40 pixels beyond that edge."""
    step = -1 if side == "left" else 1
    edges = []
    for row in np.flatnonzero(truth.hand_mask.any(axis=1)):
        columns = np.flatnonzero(truth.hand_mask[row])
        edge = columns[0] if side == "left" else columns[-1]
        beyond = truth.depth_noise_free_m[row, edge + step * np.arange(1, 41)] if 41 <= edge < 599 else None
        if beyond is None:
            continue
        near = truth.depth_noise_free_m[row, edge]
        if beyond.min() > 1.2 * near and beyond.max() < 1.05 * beyond.min():
            edges.append((row, edge, beyond[0]))
    return edges


def test_background_left_of_the_hand_is_in_the_projectors_shadow(hand_frames, description):
    camera = description.camera
    shadowed, lit = [], []
    for frame, truth in hand_frames:
        for row, edge, background in hand_edges(truth, "left"):
            near = truth.depth_noise_free_m[row, edge]
            # Background column u is hidden when u - fx b / z_bg > edge - fx b / z_near.
            width = camera.fx * camera.projector_baseline_m * (1 / near - 1 / background)
            inside = np.arange(edge - int(width) + 1, edge - 1)
            outside = np.arange(edge - int(width) - 6, edge - int(width) - 2)
            shadowed.append(frame.depth_mm[row, inside] == 0)
            lit.append(frame.depth_mm[row, outside] > 0)
    assert len(shadowed) > 30
    assert np.concatenate(shadowed).mean() > 0.98
    assert np.concatenate(lit).mean() > 0.95


def test_edges_drop_out_and_jitter_by_about_half_a_pixel(hand_frames):
    lost, from_background, near_side = [], [], []
    for frame, truth in hand_frames:
        for row, edge, background in hand_edges(truth, "right"):   # no shadow on the right of the hand
            near = truth.depth_noise_free_m[row, edge]
            reading = frame.depth_mm[row, edge] / 1000.0
            lost.append(reading == 0)
            from_background.append(reading > 0.5 * (near + background))
            near_side.append(frame.depth_mm[row, edge - 3] > 0)
    lost, from_background = np.array(lost), np.array(from_background)
    assert len(lost) > 60
    assert lost.mean() == pytest.approx(EDGE_DROPOUT_PROBABILITY, abs=0.12)
    # The edge pixel takes the background's depth when its jitter offset rounds to +1 column (p = 0.16),
    # and is not dropped (0.6): about 10% of edge pixels.
    assert 0.03 < from_background.mean() < 0.2
    assert np.mean(near_side) > 0.97                # away from the edge, the hand reads


def test_colour_noise_is_centred_with_its_spread(make_world):
    world = make_world(seed=9)
    frame = world.capture()
    clean, _ = world.render_noise_free()
    unclipped = (clean > 10) & (clean < 245)
    difference = frame.rgb.astype(int) - clean.astype(int)
    assert abs(difference[unclipped].mean()) < 0.02
    assert difference[unclipped].std() == pytest.approx(COLOUR_SIGMA, rel=0.03)
    assert not np.array_equal(frame.rgb, clean)
