"""Everything random is drawn from the seed: the same seed gives the same frames bit for bit."""
import numpy as np

from amb_harness.sim import SceneOptions

BUSY = SceneOptions(distractors=("periodic", "pendulum", "random_box"), flicker=True)


def run(world, frames=4):
    """Captures with a move under way; returns the frames and the hand masks."""
    world.command(world.measured_positions() + 0.1)
    captured = []
    for _ in range(frames):
        world.advance(1 / 30)
        captured.append((world.capture(), world.frame_truth().hand_mask))
    return captured


def test_the_same_seed_gives_identical_frames(make_world):
    first = run(make_world(seed=7, scene=BUSY))
    second = run(make_world(seed=7, scene=BUSY))
    for (frame, mask), (again, mask_again) in zip(first, second):
        assert frame.time_s == again.time_s and frame.index == again.index
        np.testing.assert_array_equal(frame.depth_mm, again.depth_mm)
        np.testing.assert_array_equal(frame.rgb, again.rgb)
        np.testing.assert_array_equal(mask, mask_again)
    # and the distractors and the flicker did change the picture from frame to frame
    assert not np.array_equal(first[0][0].rgb, first[-1][0].rgb)


def test_another_seed_gives_other_noise_on_the_same_picture(make_world, description):
    still = np.zeros(len(description.joints))
    worlds = [make_world(seed=seed, homing_offsets=still) for seed in (7, 8)]
    frames = [world.capture() for world in worlds]
    clean = [world.render_noise_free()[0].copy() for world in worlds]
    np.testing.assert_array_equal(clean[0], clean[1])           # the same scene, the same pose...
    depth_differs = frames[0].depth_mm != frames[1].depth_mm    # ...but other noise
    assert depth_differs.mean() > 0.3
    assert (frames[0].rgb != frames[1].rgb).mean() > 0.5
