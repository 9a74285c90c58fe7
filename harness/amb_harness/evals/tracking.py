"""amb eval tracking: precision and accuracy of hand tracking, the experiments of Sec. 4.3.2, simulated.

The chain builds the hand model first (find_hand, centre, hand_model: runs/chain.py); the tracker is the
one it left in its models folder (amb_core.HandTracker.from_models). The arm then visits a grid of test
poses, 2 x 2 x 2 steps of the first three centring joints (the robot description's [behaviours.centre])
around the pose the chain left it in (the hand moving on a small 3D grid in camera space, as in
Fig. 4.12), and the hand is tracked at the camera rate all along. At each test pose, with the arm at rest,
10 frames are measured. The measured point is the model's centroid carried by the tracked pose (a point of
the hand, not the model frame's far-away origin).

- precision (Kijewski 1999: the standard deviation of repeated measurements of a fixed value): for each
  axis x, y, z of the camera, the mean over the test poses of the standard deviation of the 10 positions;
  precision_mm is the worst axis (the thesis: 1.14, 1.68, 0.31 mm). The same for the rotation, as the
  rotation vectors of each measurement relative to their mean (the thesis: 0.10-0.18 degrees). An arm
  that still rings at rest (the `real` level) moves the hand during the 10 frames, and that motion is in
  the precision, as it was in the thesis's; error_spread is the same spread of each measurement's error
  against the hand's true pose in its frame: the tracker's own.
- accuracy (the mean absolute error when measuring known values): the distances between all pairs of the
  8 test points, each the mean of its 10 measurements, against the distances between the hand's mean true
  points over the same frames (the thesis: 2 mm, with a spare hand on a table, measured with a ruler).

The same is measured for the thesis's own method (every addition beyond it off, in the model and in the
tracker): its hand model is rebuilt from the same find_hand and centre files (--resume with overrides) in
a world of the same seed, and the arm visits the same test poses.
"""
import shutil

from amb_harness.metrics.tracking import precision_and_accuracy
from amb_harness.runs.arm_motion import TRACKING_REPEATS, track_test_poses
from amb_harness.runs.chain import HAND_MODEL_LAYERS, run_chain
from amb_harness.support.behaviour_settings import THESIS_HAND_MODEL
from amb_harness.support.core import amb_core
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT

DESCRIPTION = "hand tracking precision (10 repeats on a 3D grid of poses) and accuracy (8-point distances), Sec. 4.3.2"

FOLDER = RESULTS / "tracking"


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    metrics = {"realism": options.realism}
    for label, overrides in (("", ""), ("thesis_method", THESIS_HAND_MODEL)):
        folder = FOLDER / options.realism / (label or "base")
        if overrides:
            shutil.rmtree(folder, ignore_errors=True)
            shutil.copytree(folder.parent / "base", folder)
        measured = {}

        def measure_tracking(run, world, camera, measured=measured, folder=folder):
            if not run.result["ok"]:
                return
            tracker = amb_core.HandTracker.from_models(robot_file, str(folder), overrides)
            measured["poses"], measured["lost"] = track_test_poses(world, tracker)
            measured["surfels"] = tracker.surfels

        run = run_chain(robot_file, options.seed, False, folder, HAND_MODEL_LAYERS, overrides, resume=bool(overrides),
                        fresh=not overrides, score=measure_tracking, realism=options.realism)
        if not run.result["ok"]:
            raise SystemExit(f"amb eval tracking: {run.result['failed_layer']} failed: {run.result['reason']}")
        figures = precision_and_accuracy(measured["poses"])
        figures.update({"lost_frames": int(measured["lost"]), "surfels": int(measured["surfels"])})
        if label:
            metrics[label] = figures
        else:
            metrics.update(figures)
    metrics.update({"test_poses": 8, "repeats": TRACKING_REPEATS})
    return {"metrics": metrics, "peers": {}}
