"""A behaviour through the camera paths: LocateHandWithWave recorded on the simulated robot, then
replayed on the same frames through the harness's fixture reader and through OpenNI2 (the project's fixture
driver and OpenNI2Camera): the same hand box, the same NCC maps, the same decisions."""
import json

import pytest

pytest.importorskip("mujoco")
amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.evals.openni import WAVE_SCENE_SEED  # noqa: E402
from amb_harness.runs.wave_replay import (  # noqa: E402
    CALLS_FILE, compare_locations, location_json, record_wave_search, replay_wave_search, run_openni2_replay
)
from amb_harness.sim.hand_scenes import make_scene  # noqa: E402
from amb_harness.support.robot_description import load_robot_description  # noqa: E402


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    folder = tmp_path_factory.mktemp("wave") / "wave_search"
    description = load_robot_description()
    location = record_wave_search(make_scene(description, WAVE_SCENE_SEED, distractors=True), folder, description)
    return folder, location_json(location, 0)


def assert_same_location(got, expected):
    comparison = compare_locations(got, expected)
    assert comparison["same_box"], (got["outcome"], got["box"], expected["outcome"], expected["box"])
    assert comparison["same_episodes"]
    # OpenNI2's clock starts at the first frame and counts whole microseconds: the delayed sines the flow is
    # correlated with may move by that much.
    assert comparison["ncc_max_diff"] <= 1e-4


def test_the_recorded_search_found_the_hand(recorded):
    _, original = recorded
    assert original["outcome"] == "found"


def test_the_fixture_read_directly_gives_the_same_location(recorded):
    folder, original = recorded
    location, unasked = replay_wave_search(folder)
    assert_same_location(location_json(location, unasked), original)


def test_the_fixture_through_openni2_gives_the_same_location(recorded, tools):
    if not hasattr(amb_core, "OpenNI2Camera"):
        pytest.skip("amb_core was built without OpenNI2")
    folder, original = recorded
    assert_same_location(run_openni2_replay(tools, folder), original)


def test_a_replay_that_decides_otherwise_fails_loudly(recorded, tmp_path):
    folder, _ = recorded
    tampered = tmp_path / "tampered"
    tampered.mkdir()
    for item in folder.iterdir():
        if item.name != CALLS_FILE:
            (tampered / item.name).symlink_to(item)
    calls = json.loads((folder / CALLS_FILE).read_text())
    last_command = max(i for i, call in enumerate(calls) if call["call"] == "command")
    calls[last_command]["targets"][0] += 0.01
    (tampered / CALLS_FILE).write_text(json.dumps(calls))
    with pytest.raises(Exception, match=f"command {last_command} differs from the recording"):
        replay_wave_search(tampered)
