"""amb eval openni: the Kinect path through OpenNI2, checked against the fixture it serves.

The wave fixture (sim_fixtures/wave.toml) is served by the project's OpenNI2 driver and read through
OpenNI2Camera; `amb-host record` writes it into an .oni with openni::Recorder, which OpenNI2's own file
driver plays back through OpenNI2Camera again. Every frame is compared with the fixture's PNGs (CRC-32 of
the pixels, decoded here with Pillow):

- roundtrip_exact: the replayed .oni gives every fixture frame, depth and colour bit for bit, in order, at
  the fixture's times (shifted to start at 0, as the recorder stores them) with no frame dropped;
- fixture_exact: the same for the fixture read straight from the driver;
- frames: frames replayed; dropped: frames lost reading the fixture at the camera's own pace (30 Hz);
- per_frame_overhead_ms: OpenNI2Camera's copy and checks per frame, after OpenNI2 hands the frames over;
- allocations_per_frame: heap allocations per frame that OpenNI2Camera adds to those of OpenNI2 itself
  (peer "openni2": the same frames read through OpenNI2 alone), as measured, not rounded (a fraction is an
  allocation some frames make);
- intrinsics_error_px: the largest difference between the fixture's intrinsics and those OpenNI2Camera
  derives from the fields of view the driver reports;
- wave_same_box: LocateHandWithWave, recorded on the simulated robot (a scene with distractors and
  flicker) and replayed on its own frames through OpenNI2Camera (runs/wave_replay.py), finds the same box, with
  the same matching blocks and decisions, as on the simulated robot and as from the fixture read
  directly; wave_ncc_max_diff is the largest difference of the NCC maps (OpenNI2 counts whole microseconds).

The helpers below run the probe and the recorder inside with_fixture_driver.sh (a private mount
namespace, see firmware_host/devices/openni2/README.md); the tests of tests/python/openni2 use them too.
"""
import json
import tempfile
from pathlib import Path

from amb_harness.fixtures.generate import ensure_fixture
from amb_harness.fixtures.scenario import load_scenario
from amb_harness.runs.openni import (
    crc_of, find_tools, fixture_frames, fixture_times, fixture_uri, matches_fixture, probe, record
)
from amb_harness.runs.wave_replay import (
    compare_locations, location_json, record_wave_search, replay_wave_search, run_openni2_replay
)
from amb_harness.sim.hand_scenes import make_scene
from amb_harness.support.paths import SCENARIOS
from amb_harness.support.robot_description import load_robot_description

DESCRIPTION = "Kinect through OpenNI2: fixture driver and .oni record/replay against the fixture"
WAVE_SCENE_SEED = 2      # a scene with distractors (a sliding box, a pendulum) and flicker


def measure(options):

    tools = find_tools()
    if tools is None:
        raise SystemExit("amb eval openni: the build has no OpenNI2 driver or probe (libopenni2-dev and "
                         "GoogleTest are needed)")
    folder = ensure_fixture(load_scenario(SCENARIOS / "wave.toml"))
    meta = json.loads((folder / "meta.json").read_text())
    truth = [crc_of(d, c) for d, c in fixture_frames(folder)]
    times = fixture_times(folder)
    uri = fixture_uri(folder)

    direct = probe(tools, uri)
    bare = probe(tools, uri, bare=True)
    paced = probe(tools, uri, speed=1.0)
    with tempfile.TemporaryDirectory() as scratch:
        oni = Path(scratch) / "wave.oni"
        recorded = record(tools, uri, oni)
        if recorded.returncode != 0:
            raise RuntimeError(f"amb-host record failed: {recorded.stderr.strip()}")
        replay = probe(tools, str(oni))

    wave = wave_comparison(tools, options.realism)
    k = direct["intrinsics"]
    camera = meta["camera"]
    counted = max(direct["counted_frames"], 1)
    bare_per_frame = bare["allocations"] / max(bare["counted_frames"], 1)
    return {
        "metrics": {
            "realism_of_the_wave_comparison": options.realism,
            "roundtrip_exact": matches_fixture(replay, truth, times),
            "fixture_exact": matches_fixture(direct, truth, times),
            "frames": len(replay["frames"]),
            "fixture_frames": len(truth),
            "dropped": paced["dropped"],
            "per_frame_overhead_ms": direct["copy_ms_per_frame"],
            "allocations_per_frame": direct["allocations"] / counted - bare_per_frame,
            "intrinsics_error_px": max(abs(k[key] - camera[key]) for key in ("fx", "fy", "cx", "cy")),
            "wave_same_box": wave["same_box"],
            "wave_box": wave["box"],
            "wave_ncc_max_diff": wave["ncc_max_diff"],
        },
        "peers": {"openni2": {"allocations_per_frame": bare_per_frame}},
    }


def wave_comparison(tools, realism):
    """LocateHandWithWave recorded on the simulated robot (at the realism level given), then replayed through
    the direct fixture path and through OpenNI2Camera: whether all three agree (wave_replay.compare_locations)."""
    description = load_robot_description()
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch) / "wave_search"
        original = location_json(record_wave_search(make_scene(description, WAVE_SCENE_SEED, True, realism),
                                                    folder, description), 0)
        direct = compare_locations(location_json(*replay_wave_search(folder)), original)
        through_openni2 = compare_locations(run_openni2_replay(tools, folder), original)
    return {"same_box": original["outcome"] == "found" and all(c["same_box"] and c["same_episodes"]
                                                                for c in (direct, through_openni2)),
            "box": original["box"],
            "ncc_max_diff": max(direct["ncc_max_diff"], through_openni2["ncc_max_diff"])}
