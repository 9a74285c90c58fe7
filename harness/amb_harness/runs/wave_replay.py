"""LocateHandWithWave recorded as a fixture and replayed through the camera paths.

A search on the simulated robot is recorded: every frame the behaviour grabbed goes into a fixture folder
(the format of fixtures/__init__.py, depth and colour), and every answer the robot gave it (positions,
settling, the commands it took) into robot_calls.json beside the frames. A replay runs the same behaviour
with the same configuration on those frames, through one of two cameras:

- direct: the fixture folder read by the harness (fixtures/loader.py);
- openni2: amb_core.OpenNI2Camera on "amb-fixture:<folder>", the project's OpenNI2 driver handing out one
  frame per grab (playback speed -1), the path the onboard program takes to a Kinect. OpenNI2 must load
  the driver, so this replay runs in a process of its own under with_fixture_driver.sh:
  `python -m amb_harness.runs.wave_replay FOLDER --openni2` prints the location as one JSON object.

The robot is a ReplayRobot: it answers every question as the simulated robot did, and refuses a command
that differs from the recorded one, so a replay that took another decision fails loudly instead of
drifting. The same frames must give the same location both ways.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

from amb_harness.fixtures.generate import finish_fixture
from amb_harness.fixtures.loader import load_fixture
from amb_harness.fixtures.writer import FixtureWriter
from amb_harness.runs.openni import run_with_driver
from amb_harness.sim.robot import SimCamera, SimRobot
from amb_harness.support.core import amb_core
from amb_harness.support.paths import ROOT
from amb_harness.support.robot_description import load_robot_description

CALLS_FILE = "robot_calls.json"
# OpenNI2 stamps frames in whole microseconds from the first: the wave's targets (Eq. 4.1, A 2 pi f at most a
# few rad/s) may then move by a few microradians.
COMMAND_TOLERANCE_RAD = 1e-5


class RecordingRobot(SimRobot):
    """A SimRobot that keeps every answer it gives, in order."""

    def __init__(self, world, writer):
        super().__init__(world)
        self.writer = writer
        self.calls = []

    def command_positions(self, targets, speeds):
        super().command_positions(targets, speeds)
        self.calls.append({"call": "command", "targets": list(map(float, targets))})
        self.writer.add_joint_sample(self.world.time_s, targets, self.world.measured_positions())

    def read_positions(self):
        positions, time_s = super().read_positions()
        self.calls.append({"call": "read", "positions": positions, "time_s": time_s})
        return positions, time_s

    def wait_until_settled(self, timeout_s):
        settled = super().wait_until_settled(timeout_s)
        self.calls.append({"call": "settled", "settled": settled})
        return settled


class FixtureRecordingCamera(SimCamera):
    """A SimCamera that writes every frame it serves, depth and colour, into a fixture."""

    def __init__(self, world, writer):
        super().__init__(world)
        self.writer = writer

    def grab(self):
        self.world.advance(1.0 / self.camera.rate_hz)
        self.last = self.world.capture()
        self.writer.add_frame(self.last, self.world.frame_truth())
        return self.last.rgb, self.last.depth_mm, self.last.time_s, self.last.index


def record_wave_search(scene, folder, description=None):
    """Runs LocateHandWithWave in the hand scene `scene` (hand_scenes.make_scene) and records it into
    `folder`; returns the behaviour's location."""
    description = description or load_robot_description()
    writer = FixtureWriter(folder, [j.name for j in description.joints])
    try:
        with scene.world(description) as world:
            robot, camera = RecordingRobot(world, writer), FixtureRecordingCamera(world, writer)
            location = amb_core.locate_hand_with_wave(robot, camera, str(description.path))
            robot_truth, duration = world.robot_truth(), world.time_s
    except BaseException:
        writer.abandon()
        raise
    (writer.partial / CALLS_FILE).write_text(json.dumps(robot.calls) + "\n")
    finish_fixture(writer, description, description.path,
                   {"name": "wave_search", "description": "LocateHandWithWave on the simulated robot, as it ran"},
                   scene.seed, duration, robot_truth)
    return location


class ReplayRobot:
    """Answers as the recorded robot did (Robot of firmware_host/include/amb/host/robot.hpp)."""

    def __init__(self, folder, joint_names):
        self.calls = json.loads(Path(folder, CALLS_FILE).read_text())
        self.joint_names = joint_names
        self.next = 0

    def _take(self, kind):
        if self.next >= len(self.calls):
            raise RuntimeError(f"replay: the behaviour asked for more than the recording holds ({kind})")
        call = self.calls[self.next]
        if call["call"] != kind:
            raise RuntimeError(f"replay: call {self.next} was {call['call']} in the recording, now {kind}")
        self.next += 1
        return call

    def joint_count(self):
        return len(self.joint_names)

    def joint_name(self, joint):
        return self.joint_names[joint]

    def command_positions(self, targets, speeds):
        recorded = self._take("command")["targets"]
        if np.max(np.abs(np.subtract(targets, recorded))) > COMMAND_TOLERANCE_RAD:
            raise RuntimeError(f"replay: command {self.next - 1} differs from the recording: {targets} vs {recorded}")

    def read_positions(self):
        call = self._take("read")
        return call["positions"], call["time_s"]

    def wait_until_settled(self, timeout_s):
        return self._take("settled")["settled"]


class FixtureCamera:
    """The fixture's frames in order, read by the harness (Camera of firmware_host)."""

    def __init__(self, fixture):
        self.fixture = fixture
        self.next = 0

    def intrinsics(self):
        c = self.fixture.camera
        return c["fx"], c["fy"], c["cx"], c["cy"], c["width"], c["height"]

    def grab(self):
        if self.next >= len(self.fixture):
            raise RuntimeError(f"{self.fixture.path.name}: the recording ended after frame {self.next}")
        frame = self.fixture.frame(self.next)
        self.next += 1
        return frame.rgb, frame.depth_mm, frame.time_s, frame.index + 1


def replay_wave_search(folder, openni2=False):
    """LocateHandWithWave on a recorded search's frames; the location, and the robot calls left unasked."""
    fixture = load_fixture(folder)
    description = load_robot_description(ROOT / fixture.meta["robot"]["description_file"])
    robot = ReplayRobot(folder, fixture.joint_names)
    if openni2:
        camera = amb_core.OpenNI2Camera(f"amb-fixture:{Path(folder).resolve()}", playback_speed=-1.0)
    else:
        camera = FixtureCamera(fixture)
    location = amb_core.locate_hand_with_wave(robot, camera, str(description.path))
    return location, len(robot.calls) - robot.next


def location_json(location, unasked):
    """The parts of a location a comparison needs, as JSON-ready values."""
    return {"outcome": location["outcome"], "box": list(location["box"]), "unasked_robot_calls": unasked,
            "episodes": [{"frames": e["frames"], "ncc_x": np.asarray(e["ncc_x"]).tolist(),
                          "ncc_y": np.asarray(e["ncc_y"]).tolist(), "labels": np.asarray(e["labels"]).tolist()}
                         for e in location["episodes"]]}


def compare_locations(got, expected):
    """How a replay's location (location_json) compares with the recorded one: the same outcome and box,
    the same matching blocks in each episode, every robot call asked, and the largest NCC difference."""
    pairs = list(zip(got["episodes"], expected["episodes"]))
    same_episodes = len(got["episodes"]) == len(expected["episodes"]) and all(
        mine["frames"] == theirs["frames"] and mine["labels"] == theirs["labels"] for mine, theirs in pairs)
    ncc = [np.max(np.abs(np.subtract(mine[key], theirs[key]))) for mine, theirs in pairs for key in ("ncc_x", "ncc_y")]
    return {"same_box": got["outcome"] == expected["outcome"] and got["box"] == expected["box"],
            "same_episodes": same_episodes and got["unasked_robot_calls"] == 0,
            "ncc_max_diff": float(max(ncc)) if ncc else 0.0}


def run_openni2_replay(tools, folder):
    """The replay through OpenNI2Camera, in a process of its own under with_fixture_driver.sh
    (evals/openni.py's tools); its location_json."""
    result = run_with_driver(tools, [sys.executable, "-m", "amb_harness.runs.wave_replay", folder, "--openni2"])
    if result.returncode != 0:
        raise RuntimeError(f"the wave replay through OpenNI2 failed ({result.returncode}): {result.stderr.strip()}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m amb_harness.runs.wave_replay", description=__doc__.split("\n")[0])
    parser.add_argument("folder", help="a fixture recorded by record_wave_search")
    parser.add_argument("--openni2", action="store_true", help="through OpenNI2Camera (under with_fixture_driver.sh)")
    args = parser.parse_args(argv)
    location, unasked = replay_wave_search(args.folder, openni2=args.openni2)
    print(json.dumps(location_json(location, unasked)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
