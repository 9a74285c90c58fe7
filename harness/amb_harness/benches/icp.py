"""amb bench icp: tracking the hand in one 640x480 frame with a 20k-surfel model, to convergence.

The frames are the simulated robot's (noise model on): the hand model is the one the chain builds
(find_hand, centre, hand_model: runs/chain.py), read back from its models folder and cut to 20,000 surfels
(a seeded random subset); then the arm moves and each frame is tracked from the previous frame's true pose. Our time per frame is the whole step: the frame to a
filtered, oriented cloud (box, normals) and projective ICP to convergence, on one core (libcore is
single-threaded). merge_ms is the time of merging one aligned frame into the 20k model.

Peers on the same frames, one thread each, from the same starting poses:
- Open3D's registration_icp, point-to-plane, from the model's points to the frame's filtered cloud with our
  normals (the same input as our ICP; its time is the registration alone);
- OpenCV's rgbd ICP odometry (contrib), frame to frame on the depth images masked to the hand's box (its
  own pyramid and normals included, as it computes them).
Both are installed by this bench into build/peers/ when missing, at the versions pinned below. Times are the
median over REPETITIONS repetitions after a warm-up, every method timed within each repetition. Pose errors
are those of the model's centroid (mm) and the rotation (degrees) against the truth, mean over the frames.
allocations_per_frame is counted by a C++ program that replaces malloc (tests/support/allocation_counter.cpp).
"""
import importlib
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from amb_harness.behaviours import behaviour_settings
from amb_harness.metrics.tracking import rotation_angle_deg
from amb_harness.paths import BUILD
from amb_harness.peers import install_peer
from amb_harness.robot_description import DEFAULT_ROBOT, load_robot_description
from amb_harness.runs.arm_motion import record_arm_motion
from amb_harness.runs.chain import run_chain

DESCRIPTION = "hand tracking ms/frame (640x480, 20k surfels) against Open3D point-to-plane ICP and OpenCV ICP odometry"

OPEN3D_REQUIREMENT = "open3d-cpu==0.20.0"
OPENCV_REQUIREMENT = "opencv-contrib-python-headless==4.14.0.94"
MODEL_SURFELS = 20000
ARENA_SURFELS = 65536
REPETITIONS = 7
ALLOCATION_COUNTER = BUILD / "tests" / "libcore_icp_allocations"


def import_open3d():
    # One thread: Open3D runs its loops through OpenMP, which reads this when it starts.
    os.environ["OMP_NUM_THREADS"] = "1"
    folder = str(install_peer(OPEN3D_REQUIREMENT, "open3d", "icp", with_dependencies=True))
    if folder not in sys.path:
        sys.path.append(folder)  # after .venv, so the project's numpy is the one imported
    open3d = importlib.import_module("open3d")
    open3d.utility.set_verbosity_level(open3d.utility.VerbosityLevel.Error)
    return open3d


def import_opencv_contrib():
    folder = str(install_peer(OPENCV_REQUIREMENT, "opencv-contrib", "icp"))
    if "cv2" in sys.modules and not sys.modules["cv2"].__file__.startswith(folder):
        raise RuntimeError("amb bench icp: another cv2 was imported first; run the bench in its own process")
    if folder not in sys.path:
        sys.path.insert(0, folder)  # before .venv's opencv-python-headless, which has no rgbd module
    cv2 = importlib.import_module("cv2")
    cv2.setNumThreads(1)
    return cv2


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


def pose_error(T, truth, centroid):
    return (1000 * float(np.linalg.norm((T @ centroid)[:3] - (truth @ centroid)[:3])),
            rotation_angle_deg(truth[:3, :3].T @ T[:3, :3]))


class Ours:
    def __init__(self, tracker, saved):
        self.tracker, self.saved = tracker, saved

    def track(self, frame, guess):
        self.tracker.T_cam_model = guess
        start = time.perf_counter()
        self.tracker.track(frame.depth_mm, frame.rgb, frame.time_s)
        return time.perf_counter() - start, self.tracker.T_cam_model

    def merge_time(self):
        start = time.perf_counter()
        self.tracker.merge()
        elapsed = time.perf_counter() - start
        self.tracker.set_model(**self.saved)
        return elapsed


class Open3dIcp:
    def __init__(self, open3d, saved, max_distance_m):
        self.o3d = open3d
        self.source = open3d.geometry.PointCloud(open3d.utility.Vector3dVector(saved["positions"].astype(np.float64)))
        self.max_distance_m = max_distance_m
        registration = open3d.pipelines.registration
        self.estimation = registration.TransformationEstimationPointToPlane()
        self.criteria = registration.ICPConvergenceCriteria(relative_fitness=1e-6, relative_rmse=1e-6, max_iteration=30)

    def track(self, cloud_points, cloud_normals, guess):
        target = self.o3d.geometry.PointCloud(self.o3d.utility.Vector3dVector(cloud_points.astype(np.float64)))
        target.normals = self.o3d.utility.Vector3dVector(cloud_normals.astype(np.float64))
        start = time.perf_counter()
        result = self.o3d.pipelines.registration.registration_icp(self.source, target, self.max_distance_m, guess,
                                                                 self.estimation, self.criteria)
        return time.perf_counter() - start, np.asarray(result.transformation)


class OpenCvOdometry:
    def __init__(self, cv2, camera):
        matrix = np.array([[camera.fx, 0, camera.cx], [0, camera.fy, camera.cy], [0, 0, 1]], np.float64)
        self.cv2 = cv2
        self.odometry = cv2.rgbd.ICPOdometry_create(matrix, camera.depth_min_m, camera.depth_max_m)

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


def allocations(saved, frames, guesses, box, T_model_box):
    """Allocations per frame of tracking (and of merging), counted in C++; None without the program."""
    if not ALLOCATION_COUNTER.exists():
        print(f"amb bench icp: {ALLOCATION_COUNTER} is not built (GoogleTest missing?)", file=sys.stderr)
        return None, None
    with tempfile.TemporaryDirectory() as scratch:
        model_path, frames_path = Path(scratch) / "model.raw", Path(scratch) / "frames.raw"
        count = len(saved["radii"])
        model_path.write_bytes(np.int32(count).tobytes() + np.c_[saved["positions"], saved["normals"], saved["radii"]]
                               .astype(np.float32).tobytes())
        with open(frames_path, "wb") as out:
            out.write(np.array([640, 480, len(frames)], np.int32).tobytes())
            for frame, guess in zip(frames, guesses):
                out.write(frame.depth_mm.astype(np.uint16).tobytes())
                out.write((guess @ T_model_box).astype(np.float64).tobytes())
                out.write(box.half_size_m.astype(np.float64).tobytes())
                out.write(guess.astype(np.float64).tobytes())
        counted = json.loads(subprocess.run([str(ALLOCATION_COUNTER), str(model_path), str(frames_path)], check=True,
                                            capture_output=True, text=True).stdout)
    return counted["allocations"] / counted["frames"], counted["merge_allocations"] / counted["frames"]


def arena_bytes(camera):
    """Memory of the tracker's components for a 64k-surfel model and 640x480 frames."""
    import amb_core
    k = amb_core.Intrinsics(fx=camera.fx, fy=camera.fy, cx=camera.cx, cy=camera.cy, width=camera.width,
                            height=camera.height)
    return int(amb_core.HandTracker(k, camera.depth_min_m, camera.depth_max_m, capacity=ARENA_SURFELS).memory_bytes)


def chain_model_and_arm_motion(robot_file, seed):
    """The tracker the chain's hand_model layer left, and the frames of an arm move after it with the true
    pose of the model in each."""
    import amb_core
    recorded = {}

    def record(run, world, camera):
        recorded["tracker"] = amb_core.HandTracker.from_models(run.robot_file, str(run.folder))
        T_hand_model = np.linalg.inv(world.frame_truth().T_cam_hand) @ recorded["tracker"].T_cam_model
        recorded["frames"] = record_arm_motion(world, behaviour_settings(world.description)["centre"]["joints"][:2])
        recorded["truths"] = [frame.T_cam_hand @ T_hand_model for frame in recorded["frames"]]

    with tempfile.TemporaryDirectory() as folder:
        run = run_chain(robot_file, seed, False, Path(folder) / "models", ("find_hand", "centre", "hand_model"),
                        score=record)
    if not run.result["ok"]:
        raise SystemExit(f"amb bench icp: {run.result['failed_layer']} failed: {run.result['reason']}")
    return recorded["tracker"], recorded["frames"], recorded["truths"]


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    camera = load_robot_description(robot_file).camera
    open3d, cv2 = import_open3d(), import_opencv_contrib()
    tracker, frames, truths = chain_model_and_arm_motion(robot_file, options.seed)
    saved = cut_model(tracker, MODEL_SURFELS, options.seed)
    centroid = np.append(saved["positions"].mean(axis=0), 1.0)
    guesses = truths[:-1]
    frames, truths = frames[1:], truths[1:]  # each frame from the previous frame's true pose

    ours = Ours(tracker, saved)
    o3d_icp = Open3dIcp(open3d, saved, tracker.options["max_distance_m"])
    ocv = OpenCvOdometry(cv2, camera)
    # The peers' inputs, prepared outside their timing: our filtered clouds, and the depth in metres with the
    # mask of the same pixels.
    clouds, odometry_frames = [], []
    for frame, guess in zip(frames, guesses):
        ours.track(frame, guess)
        clouds.append((tracker.cloud_points.copy(), tracker.cloud_normals.copy()))
        odometry_frames.append((cv2.cvtColor(frame.rgb, cv2.COLOR_RGB2GRAY), frame.depth_mm.astype(np.float32) / 1000,
                                hand_mask(tracker, frame.depth_mm.shape)))

    runs = {name: [] for name in ("ours", "merge", "open3d", "opencv")}
    errors = {name: [] for name in ("ours", "open3d", "opencv")}
    for repetition in range(REPETITIONS + 1):  # the first is the warm-up
        times = {name: [] for name in runs}
        for k, (frame, guess, truth) in enumerate(zip(frames, guesses, truths)):
            elapsed, T = ours.track(frame, guess)
            times["ours"].append(elapsed)
            times["merge"].append(ours.merge_time())
            elapsed_o3d, T_o3d = o3d_icp.track(*clouds[k], guess)
            times["open3d"].append(elapsed_o3d)
            if k > 0:
                elapsed_cv, T_cv = ocv.track(odometry_frames[k - 1], odometry_frames[k], guess)
                times["opencv"].append(elapsed_cv)
            if repetition == 1:
                errors["ours"].append(pose_error(T, truth, centroid))
                errors["open3d"].append(pose_error(T_o3d, truth, centroid))
                if k > 0:
                    errors["opencv"].append(pose_error(T_cv, truth, centroid))
        if repetition:
            for name, values in times.items():
                runs[name].append(1000 * float(np.mean(values)))
    median = {name: float(np.median(values)) for name, values in runs.items()}
    mean_error = {name: np.mean(values, axis=0) for name, values in errors.items()}
    T_model_box = np.linalg.inv(tracker.T_cam_model) @ tracker.box.T_cam_box
    per_frame, per_merge = allocations(saved, frames, guesses, tracker.box, T_model_box)
    metrics = {
        "ms_per_frame": median["ours"],
        "merge_ms": median["merge"],
        "allocations_per_frame": per_frame,
        "allocations_per_merge": per_merge,
        "arena_bytes": arena_bytes(camera),
        "model_surfels": int(len(saved["radii"])),
        "frames": len(frames),
        "frame_points_mean": float(np.mean([len(c[0]) for c in clouds])),
        "trans_err_mm": float(mean_error["ours"][0]),
        "rot_err_deg": float(mean_error["ours"][1]),
        "open3d_over_ours": median["open3d"] / median["ours"],
        "opencv_over_ours": median["opencv"] / median["ours"],
        "repetitions": REPETITIONS,
    }
    peers = {
        "open3d_point_to_plane": {"ms_per_frame": median["open3d"], "trans_err_mm": float(mean_error["open3d"][0]),
                                  "rot_err_deg": float(mean_error["open3d"][1]), "version": open3d.__version__,
                                  "threads": 1},
        "opencv_icp_odometry": {"ms_per_frame": median["opencv"], "trans_err_mm": float(mean_error["opencv"][0]),
                                "rot_err_deg": float(mean_error["opencv"][1]), "version": cv2.__version__, "threads": 1},
    }
    return {"metrics": metrics, "peers": peers}
