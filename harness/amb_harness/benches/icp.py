"""amb bench icp: tracking the hand in one 640x480 frame with a 20k-surfel model, to convergence.

The frames are the simulated robot's (noise model on): the hand model is the one the chain builds
(find_hand, centre, hand_model: runs/chain.py), read back from its models folder and cut to 20,000 surfels
(a seeded random subset); then the arm moves. Our time per frame is the whole step of HandTracker::track:
the frame to a filtered, oriented cloud (box, normals, colour) and projective ICP to convergence (a
rotation update under 1e-4 rad and a translation update under 2e-5 m), on one core (libcore is
single-threaded). merge_ms is the time of merging one aligned frame into the 20k model.

Two tasks, each method on the same frames:
- one frame from the truth: each frame tracked from the previous frame's true pose; trans_err_mm and
  rot_err_deg are the mean errors of the model's centroid (mm) and of the rotation (degrees) against the
  truth, and ms_per_frame and iterations_per_frame the means per frame;
- the sequence: the first frame from the truth, every later one from the method's own estimate of the one
  before, never re-seeded; drift_mm and drift_deg are the errors at the last frame, drift_max_mm the worst.

Peers, one thread each:
- Open3D's registration_icp, point-to-plane, from the model's points to the frame's filtered cloud with our
  normals: the same input and the same frame-to-model task as our ICP, its time the registration alone. At
  its own defaults (relative fitness and RMSE 1e-6, at most 30 iterations), and matched: exactly as many
  iterations as ours took on each frame (relative criteria 0). It does not report its iterations; they are
  found by rerunning it with fewer (untimed).
- OpenCV's rgbd ICP odometry (contrib): a different task, frame to frame on the depth images masked to the
  hand's box (its own pyramid and normals included, as it computes them); the previous frame stands for the
  model. It does not report the iterations it ran, only its caps per pyramid level.
Both are installed by this bench into build/peers/ when missing, at the versions pinned below. Times are the
median over REPETITIONS repetitions after a warm-up, every method timed within each repetition.
allocations_per_frame is counted inside HandTracker::track with colour (and allocations_per_merge inside
HandTracker::merge) by a C++ program that replaces malloc (tests/cpp/behaviours/hand_tracker_allocations.cpp).
"""
import importlib
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from amb_harness.runs.icp_workload import (
    ARENA_SURFELS, MODEL_SURFELS, Ours, allocations, chain_model_and_arm_motion, cut_model
)
from amb_harness.support.core import amb_core
from amb_harness.support.peers import import_open3d, install_peer
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description
from amb_harness.support.rotations import rotation_angle_deg

DESCRIPTION = "hand tracking ms/frame (640x480, 20k surfels) against Open3D point-to-plane ICP and OpenCV ICP odometry"

OPENCV_REQUIREMENT = "opencv-contrib-python-headless==4.14.0.94"
REPETITIONS = 7


def import_opencv_contrib():
    folder = str(install_peer(OPENCV_REQUIREMENT, "opencv-contrib", "bench icp"))
    if "cv2" in sys.modules and not sys.modules["cv2"].__file__.startswith(folder):
        raise RuntimeError("amb bench icp: another cv2 was imported first; run the bench in its own process")
    if folder not in sys.path:
        sys.path.insert(0, folder)  # before .venv's opencv-python-headless, which has no rgbd module
    cv2 = importlib.import_module("cv2")
    cv2.setNumThreads(1)
    return cv2


def pose_error(T, truth, centroid):
    return (1000 * float(np.linalg.norm((T @ centroid)[:3] - (truth @ centroid)[:3])),
            rotation_angle_deg(truth[:3, :3].T @ T[:3, :3]))


class Open3dIcp:
    """Open3D's point-to-plane ICP from the model's points (its legacy pipeline: its tensor pipeline takes
    seconds per frame on one thread); max_iteration None: its default criteria, else that many iterations
    exactly (relative criteria 0)."""

    DEFAULTS = {"relative_fitness": 1e-6, "relative_rmse": 1e-6, "max_iteration": 30}

    def __init__(self, open3d, saved, max_distance_m):
        self.o3d = open3d
        self.source = open3d.geometry.PointCloud(open3d.utility.Vector3dVector(saved["positions"].astype(np.float64)))
        self.max_distance_m = max_distance_m
        self.estimation = open3d.pipelines.registration.TransformationEstimationPointToPlane()

    def criteria(self, max_iteration=None):
        """Its defaults, or with max_iteration exactly that many iterations (relative criteria 0)."""
        if max_iteration is None:
            return self.o3d.pipelines.registration.ICPConvergenceCriteria(**self.DEFAULTS)
        return self.o3d.pipelines.registration.ICPConvergenceCriteria(relative_fitness=0.0, relative_rmse=0.0,
                                                                      max_iteration=max_iteration)

    def capped(self, max_iteration, count):
        """The criteria of a run (defaults for max_iteration None) stopped after count iterations at most."""
        if max_iteration is not None:
            return self.criteria(count)
        return self.o3d.pipelines.registration.ICPConvergenceCriteria(**dict(self.DEFAULTS, max_iteration=count))

    def target(self, cloud_points, cloud_normals):
        target = self.o3d.geometry.PointCloud(self.o3d.utility.Vector3dVector(cloud_points.astype(np.float64)))
        target.normals = self.o3d.utility.Vector3dVector(cloud_normals.astype(np.float64))
        return target

    def align(self, target, guess, criteria):
        return np.asarray(self.o3d.pipelines.registration.registration_icp(
            self.source, target, self.max_distance_m, guess, self.estimation, criteria).transformation)

    def track(self, cloud_points, cloud_normals, guess, max_iteration=None):
        """(seconds, pose) of aligning the model with a frame's cloud from guess."""
        target = self.target(cloud_points, cloud_normals)
        criteria = self.criteria(max_iteration)
        start = time.perf_counter()
        pose = self.align(target, guess, criteria)
        return time.perf_counter() - start, pose

    def iterations(self, cloud_points, cloud_normals, guess, max_iteration=None):
        """The iterations the run of track() made (its legacy pipeline does not report them): the fewest after
        which a run stopped there ends where the whole run ends (to 1e-9, below any pose the bench measures)."""
        target = self.target(cloud_points, cloud_normals)
        full = self.align(target, guess, self.criteria(max_iteration))
        cap = max_iteration or self.DEFAULTS["max_iteration"]
        return next((count for count in range(1, cap)
                     if np.allclose(self.align(target, guess, self.capped(max_iteration, count)), full, rtol=0.0,
                                    atol=1e-9)), cap)


class OpenCvOdometry:
    def __init__(self, cv2, camera):
        matrix = np.array([[camera.fx, 0, camera.cx], [0, camera.fy, camera.cy], [0, 0, 1]], np.float64)
        self.cv2 = cv2
        self.odometry = cv2.rgbd.ICPOdometry_create(matrix, camera.depth_min_m, camera.depth_max_m)
        self.iteration_caps = [int(n) for n in np.ravel(self.odometry.getIterationCounts())]

    def track(self, previous, depth, previous_pose):
        """previous, depth: (grey image, depth in metres, mask) of the two frames."""
        start = time.perf_counter()
        ok, Rt = self.odometry.compute(*previous, *depth)
        elapsed = time.perf_counter() - start
        # Rt maps the previous frame's points into the current frame's: the hand moved by Rt.
        return elapsed, (Rt @ previous_pose) if ok else previous_pose


def hand_mask(tracker, shape):
    """The pixels our cloud kept in the last frame (the hand's box), as OpenCV's uint8 mask."""
    mask = np.zeros(shape, np.uint8)
    mask.flat[tracker.cloud_pixels] = 255
    return mask


def arena_bytes(camera):
    """Memory of the tracker's components for a 64k-surfel model and 640x480 frames."""
    k = amb_core.Intrinsics(fx=camera.fx, fy=camera.fy, cx=camera.cx, cy=camera.cy, width=camera.width,
                            height=camera.height)
    return int(amb_core.HandTracker(k, camera.depth_min_m, camera.depth_max_m, capacity=ARENA_SURFELS).memory_bytes)


def sequence_drift(track, start, truths, centroid):
    """The sequence task: track(k, guess) -> pose for every frame k, the first from start (the true pose of
    the frame before) and each later one from the pose before; drift_mm and drift_deg at the last frame and
    the largest drift_mm on the way."""
    pose, worst = start, 0.0
    for k in range(len(truths)):
        pose = track(k, pose)
        worst = max(worst, pose_error(pose, truths[k], centroid)[0])
    drift_mm, drift_deg = pose_error(pose, truths[-1], centroid)
    return {"drift_mm": drift_mm, "drift_deg": drift_deg, "drift_max_mm": worst}


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    camera = load_robot_description(robot_file).camera
    open3d, cv2 = import_open3d("bench icp"), import_opencv_contrib()
    with tempfile.TemporaryDirectory() as scratch:
        models = Path(scratch) / "models"
        tracker, frames, truths = chain_model_and_arm_motion(robot_file, options.seed, models)
        saved = cut_model(tracker, MODEL_SURFELS, options.seed)
        guesses = truths[:-1]
        frames, truths = frames[1:], truths[1:]  # each frame from the previous frame's true pose
        per_frame, per_merge = allocations(robot_file, models, saved, frames, guesses, scratch)
    centroid = np.append(saved["positions"].mean(axis=0), 1.0)

    ours = Ours(tracker, saved)
    o3d_icp = Open3dIcp(open3d, saved, tracker.options["max_distance_m"])
    ocv = OpenCvOdometry(cv2, camera)
    # The peers' inputs, prepared outside their timing: our filtered clouds, and the depth in metres with the
    # mask of the same pixels.
    clouds, odometry_frames, our_iterations = [], [], []
    for frame, guess in zip(frames, guesses):
        our_iterations.append(ours.track(frame, guess)[2])
        clouds.append((tracker.cloud_points.copy(), tracker.cloud_normals.copy()))
        odometry_frames.append((cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY), frame.depth_mm.astype(np.float32) / 1000,
                                hand_mask(tracker, frame.depth_mm.shape)))

    methods = ("ours", "open3d", "open3d_matched", "opencv")
    runs = {name: [] for name in (*methods, "merge")}
    errors = {name: [] for name in methods}
    iterations = {name: [] for name in methods if name != "opencv"}
    for repetition in range(REPETITIONS + 1):  # the first is the warm-up
        times = {name: [] for name in runs}
        for k, (frame, guess, truth) in enumerate(zip(frames, guesses, truths)):
            results = {"ours": ours.track(frame, guess)}
            times["merge"].append(ours.merge_time())
            results["open3d"] = (*o3d_icp.track(*clouds[k], guess),
                                 o3d_icp.iterations(*clouds[k], guess) if repetition == 1 else None)
            results["open3d_matched"] = (*o3d_icp.track(*clouds[k], guess, max_iteration=our_iterations[k]),
                                         o3d_icp.iterations(*clouds[k], guess, our_iterations[k]) if repetition == 1 else None)
            if k > 0:
                elapsed, T = ocv.track(odometry_frames[k - 1], odometry_frames[k], guess)
                results["opencv"] = (elapsed, T, None)
            for name, (elapsed, T, count) in results.items():
                times[name].append(elapsed)
                if repetition == 1:
                    errors[name].append(pose_error(T, truth, centroid))
                    if count is not None:
                        iterations[name].append(count)
        if repetition:
            for name, values in times.items():
                runs[name].append(1000 * float(np.mean(values)))
    median = {name: float(np.median(values)) for name, values in runs.items()}
    mean_error = {name: np.mean(values, axis=0) for name, values in errors.items()}
    mean_iterations = {name: float(np.mean(values)) for name, values in iterations.items()}

    # The sequence task (not timed): each method from its own estimate of the frame before.
    drift = {
        "ours": sequence_drift(lambda k, pose: ours.track(frames[k], pose)[1], guesses[0], truths, centroid),
        "open3d": sequence_drift(lambda k, pose: o3d_icp.track(*clouds[k], pose)[1], guesses[0], truths, centroid),
        # OpenCV starts at the second frame, the first being its model.
        "opencv": sequence_drift(lambda k, pose: truths[0] if k == 0 else ocv.track(odometry_frames[k - 1],
                                                                                     odometry_frames[k], pose)[1],
                                 guesses[0], truths, centroid),
    }
    metrics = {
        "ms_per_frame": median["ours"],
        "iterations_per_frame": mean_iterations["ours"],
        "merge_ms": median["merge"],
        "allocations_per_frame": per_frame,
        "allocations_per_merge": per_merge,
        "arena_bytes": arena_bytes(camera),
        "model_surfels": int(len(saved["radii"])),
        "frames": len(frames),
        "frame_points_mean": float(np.mean([len(c[0]) for c in clouds])),
        "trans_err_mm": float(mean_error["ours"][0]),
        "rot_err_deg": float(mean_error["ours"][1]),
        **drift["ours"],
        "stopping_rule": {key: tracker.options[key] for key in
                          ("converged_rotation_rad", "converged_translation_m", "max_iterations")},
        "open3d_over_ours": median["open3d"] / median["ours"],
        "open3d_matched_over_ours": median["open3d_matched"] / median["ours"],
        "opencv_over_ours": median["opencv"] / median["ours"],
        "repetitions": REPETITIONS,
    }
    open3d_common = {"version": open3d.__version__, "threads": 1, "task": "frame to model (our filtered cloud and normals)",
                     "max_correspondence_distance_m": float(tracker.options["max_distance_m"])}
    peers = {
        "open3d_point_to_plane": {**open3d_common, "settings": dict(Open3dIcp.DEFAULTS),
                                  "ms_per_frame": median["open3d"], "iterations_per_frame": mean_iterations["open3d"],
                                  "trans_err_mm": float(mean_error["open3d"][0]),
                                  "rot_err_deg": float(mean_error["open3d"][1]), **drift["open3d"]},
        "open3d_point_to_plane_matched": {**open3d_common, "settings": "as many iterations as ours on each frame",
                                          "ms_per_frame": median["open3d_matched"],
                                          "iterations_per_frame": mean_iterations["open3d_matched"],
                                          "trans_err_mm": float(mean_error["open3d_matched"][0]),
                                          "rot_err_deg": float(mean_error["open3d_matched"][1])},
        "opencv_icp_odometry": {"version": cv2.__version__, "threads": 1,
                                "task": "frame to frame (the previous frame masked to the hand's box, not the model)",
                                "settings": {"iteration_counts_per_level": ocv.iteration_caps,
                                             "min_depth_m": camera.depth_min_m, "max_depth_m": camera.depth_max_m},
                                "iterations_per_frame": None, "iterations_per_frame_at_most": sum(ocv.iteration_caps),
                                "ms_per_frame": median["opencv"], "trans_err_mm": float(mean_error["opencv"][0]),
                                "rot_err_deg": float(mean_error["opencv"][1]), **drift["opencv"]},
    }
    return {"metrics": metrics, "peers": peers}
