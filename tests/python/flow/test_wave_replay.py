"""One wave episode of the simulated robot replayed through libcore from the grey images it saw: the
replay's maps are the behaviour's own, bit for bit, so the figures drawn from a replay (flow field, NCC
against delay) show what the behaviour computed."""
from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("mujoco")
amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.runs.wave_recording import GreyKeepingCamera, episode_capacity, replay_first_episode  # noqa: E402
from amb_harness.sim import SimWorld  # noqa: E402
from amb_harness.sim.hand_scenes import box_iou, hand_box, make_scene  # noqa: E402
from amb_harness.sim.robot import SimRobot  # noqa: E402
from amb_harness.support.behaviour_settings import behaviour_settings  # noqa: E402
from amb_harness.support.robot_description import load_robot_description  # noqa: E402

SCENE_SEED = 2      # a scene with distractors (a sliding box, a pendulum) and flickering light


@pytest.fixture(scope="module")
def located():
    description = load_robot_description()
    scene = make_scene(description, SCENE_SEED, distractors=True)
    config = behaviour_settings(description)["find_hand"]
    with SimWorld(description, seed=scene.seed, scene=scene.scene, start_positions=scene.start_positions) as world:
        camera = GreyKeepingCamera(world, episode_capacity(config, description.camera.rate_hz))
        location = amb_core.locate_hand_with_wave(SimRobot(world), camera, str(description.path))
        truth = hand_box(world.frame_truth().hand_mask)
    return scene, config, camera, location, truth


def test_the_hand_is_found_on_a_busy_scene(located):
    scene, _, _, location, truth = located
    assert scene.scene.distractors and scene.scene.flicker
    assert location["outcome"] == "found", location["reason"]
    x, y, w, h = location["box"]
    assert box_iou((x, y, x + w, y + h), truth) >= 0.5


def test_the_replay_gives_the_behaviours_maps_exactly(located):
    _, config, camera, location, _ = located
    replay = replay_first_episode(config, camera, location)
    episode = location["episodes"][0]
    assert replay.motions.shape[0] == episode["frames"]
    np.testing.assert_array_equal(replay.wave.ncc_x, episode["ncc_x"])
    np.testing.assert_array_equal(replay.wave.ncc_y, episode["ncc_y"])
    np.testing.assert_array_equal(replay.wave.labels, episode["labels"])
    # Fig. 4.2's curve of a hand block peaks at the map's value.
    by, bx = np.unravel_index(np.argmax(np.minimum(episode["ncc_x"], episode["ncc_y"])), episode["ncc_x"].shape)
    curve_x, curve_y = replay.ncc_curve(by, bx)
    assert curve_x.max() == episode["ncc_x"][by, bx] and curve_y.max() == episode["ncc_y"][by, bx]
    assert min(curve_x.max(), curve_y.max()) >= config["lambda_hand"]


def test_a_camera_that_kept_too_little_is_refused(located):
    _, config, camera, location, _ = located
    short = SimpleNamespace(grey=camera.grey[:10], times=camera.times[:10])
    with pytest.raises(ValueError, match="kept 10 frames"):
        replay_first_episode(config, short, location)
