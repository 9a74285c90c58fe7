"""The hand tracker's bench workload: the chain's hand model and a tracked arm move on the simulated robot, the
model cut to a number of surfels, and the C++ program that counts allocations per tracked frame (amb bench icp,
amb bench footprint)."""
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from amb_harness.runs.arm_motion import record_arm_motion
from amb_harness.runs.chain import HAND_MODEL_LAYERS, run_chain
from amb_harness.support.behaviour_settings import behaviour_settings
from amb_harness.support.core import amb_core
from amb_harness.support.paths import BUILD

MODEL_SURFELS = 20000
ARENA_SURFELS = 65536
ALLOCATION_COUNTER = BUILD / "tests" / "hand_tracker_allocations"


def cut_model(tracker, count, seed):
    """Keeps a seeded random subset of count surfels (all of them when there are fewer); returns the model."""
    keep = np.arange(tracker.surfels)
    if tracker.surfels > count:
        keep = np.sort(np.random.default_rng(seed).choice(tracker.surfels, count, replace=False))
    model = {"positions": tracker.positions[keep].copy(), "normals": tracker.normals[keep].copy(),
             "radii": tracker.radii[keep].copy(), "colours": tracker.colours[keep].copy(),
             "confirmations": tracker.confirmations[keep].copy()}
    tracker.set_model(**model)
    return model


class Ours:
    def __init__(self, tracker, saved):
        self.tracker, self.saved = tracker, saved

    def track(self, frame, guess):
        """(seconds, pose, iterations) of tracking frame from guess."""
        self.tracker.T_cam_model = guess
        start = time.perf_counter()
        self.tracker.track(frame.depth_mm, frame.rgb, frame.time_s)
        elapsed = time.perf_counter() - start
        return elapsed, self.tracker.T_cam_model, int(self.tracker.last_alignment["iterations"])

    def merge_time(self):
        start = time.perf_counter()
        self.tracker.merge()
        elapsed = time.perf_counter() - start
        self.tracker.set_model(**self.saved)
        return elapsed


def allocations(robot_file, models, saved, frames, guesses, scratch, prefix=()):
    """Allocations per frame of HandTracker::track with colour (and of HandTracker::merge), counted in C++
    with the tracker the chain left in models; None without the program; prefix: a command the program runs
    under (amb bench footprint's callgrind)."""
    if not ALLOCATION_COUNTER.exists():
        print(f"amb bench icp: {ALLOCATION_COUNTER} is not built (GoogleTest missing?)", file=sys.stderr)
        return None, None
    model_path, frames_path = Path(scratch) / "cut_model.ply", Path(scratch) / "frames.raw"
    amb_core.write_surfel_ply(str(model_path), saved["positions"], saved["normals"], saved["radii"].ravel(),
                              saved["colours"], saved["confirmations"].ravel())
    with open(frames_path, "wb") as out:
        height, width = frames[0].depth_mm.shape
        out.write(np.array([width, height, len(frames)], np.int32).tobytes())
        for frame, guess in zip(frames, guesses):
            out.write(np.ascontiguousarray(frame.depth_mm, np.uint16).tobytes())
            out.write(np.ascontiguousarray(frame.rgb, np.uint8).tobytes())
            out.write(np.ascontiguousarray(guess, np.float64).tobytes())
    counted = json.loads(subprocess.run([*prefix, str(ALLOCATION_COUNTER), str(robot_file), str(models), str(model_path),
                                         str(frames_path)], check=True, capture_output=True, text=True).stdout)
    return counted["allocations"] / counted["frames"], counted["merge_allocations"] / counted["frames"]


def chain_model_and_arm_motion(robot_file, seed, models):
    """The tracker the chain's hand_model layer left (in the folder models), and the frames of an arm move
    after it with the true pose of the model in each."""
    recorded = {}

    def record(run, world, camera):
        recorded["tracker"] = amb_core.HandTracker.from_models(run.robot_file, str(run.folder))
        T_hand_model = np.linalg.inv(world.frame_truth().T_cam_hand) @ recorded["tracker"].T_cam_model
        recorded["frames"] = record_arm_motion(world, behaviour_settings(world.description)["centre"]["joints"][:2])
        recorded["truths"] = [frame.T_cam_hand @ T_hand_model for frame in recorded["frames"]]

    run = run_chain(robot_file, seed, False, models, HAND_MODEL_LAYERS, score=record)
    if not run.result["ok"]:
        raise SystemExit(f"amb bench icp: {run.result['failed_layer']} failed: {run.result['reason']}")
    return recorded["tracker"], recorded["frames"], recorded["truths"]
