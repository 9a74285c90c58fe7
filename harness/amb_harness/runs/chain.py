"""One run of the chain on the simulated robot: firmware_host's chain (through amb_core) over SimRobot and
a camera that notes each frame's time and joint readings, in a seeded world; the world's truth is read
only once the chain is done (truth_reads_during_chain counts any read before).

The noted readings are the robot's own; with the homing offsets (read afterwards) they give the true joint
angles of every frame, so the scoring can render what each frame saw (SimWorld.truth_at)."""
import json
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from amb_harness.sim.hand_scenes import make_scene
from amb_harness.sim.robot import SimCamera, SimRobot
from amb_harness.support.core import amb_core
from amb_harness.support.robot_description import load_robot_description

HAND_MODEL_LAYERS = ("find_hand", "centre", "hand_model")   # the layers up to a hand model to track


class NotingCamera(SimCamera):
    """A SimCamera that notes (time, joint readings) of every frame it serves."""

    def __init__(self, world):
        super().__init__(world)
        self.noted = []

    def grab(self):
        grabbed = super().grab()
        self.noted.append((self.last.time_s, self.world.measured_positions()))
        return grabbed


def simulated_devices(world):
    """The robot and camera of a chain run: SimRobot and a NotingCamera over the world."""
    return SimRobot(world), NotingCamera(world)


@dataclass
class ChainRun:
    robot_file: str
    seed: int
    distractors: bool
    folder: Path
    result: dict                  # amb_core.run_chain's: ok, failed_layer, reason, records
    truth_reads_during_chain: int
    refused_commands: int         # commands the robot refused (SimRobot's count; None for another robot)
    wall_time_s: float
    scores: dict = field(default_factory=dict)

    @property
    def records(self):
        return {record["layer"]: record for record in self.result["records"]}

    @property
    def robot_time_s(self):
        return sum(record["robot_time_s"] for record in self.result["records"] if not record["reused"])


def run_chain(robot_file, seed, distractors, folder, layers=(), overrides="", resume=False, fresh=False, score=None,
              progress=None, devices=simulated_devices, realism="ideal"):
    """The chain in the world of seed (a start pose with the hand in view, distractors or not, as the wave
    eval draws them, at the realism level given) into folder (fresh: emptied first; resume: the chain reuses what it can of an earlier
    run there, which must have had the same seed), over devices(world) -> (robot, camera); score(run,
    world, camera), when given, fills run.scores with the world still open. ValueError when the chain
    cannot start (its message says why)."""
    description = load_robot_description(robot_file)
    scene = make_scene(description, seed, distractors, realism)
    folder = Path(folder)
    if fresh:
        shutil.rmtree(folder, ignore_errors=True)
    with scene.world(description) as world:
        robot, camera = devices(world)
        reads_before = world.truth_reads
        started = time.perf_counter()
        result = amb_core.run_chain(robot, camera, str(description.path), str(folder), list(layers), resume=resume,
                                    overrides=overrides, progress=progress)
        run = ChainRun(str(description.path), seed, distractors, folder, result, world.truth_reads - reads_before,
                       getattr(robot, "refused", None), time.perf_counter() - started)
        if score is not None:
            score(run, world, camera)
    return run


def stderr_progress(prefix):
    """A progress callback printing the chain's lines on standard error, each after prefix."""
    def progress(layer, message):
        print(f"{prefix}[{layer}] {message}", file=sys.stderr, flush=True)
    return progress


def hand_model_state(folder):
    """hand_model.json of a chain's folder: the tracker's pose, box and hand frame (4x4 arrays)."""
    state = json.loads((Path(folder) / "hand_model.json").read_text())
    return {key: np.reshape(value, (4, 4)) if len(value) == 16 else np.asarray(value) for key, value in state.items()}
