"""amb eval bunny: kd-tree ICP on real range scans, the Stanford bunny (Sec. 5.1.5's tool for clouds that are
not depth images).

bun045 and bun090 are registered to bun000, each from its bun.conf pose perturbed by 5 degrees about a
random axis and 1 cm in a random direction (PERTURBATIONS seeded draws per scan), with the point-to-plane
variant (the target's normals estimated from its neighbours) and, for comparison, Eq. 5.2's point-to-point.
Pairs farther apart than the current distance are outliers; the distance shrinks over the stages of
DISTANCE_SCHEDULE_M. Errors are against bun.conf: rot_err_deg_max and trans_err_mm_max over all draws.

bun.conf reads `bmesh FILE tx ty tz qx qy qz qw`; its quaternion rotates row vectors, so a scan's points
go into the common frame as p = R(q)^T p_scan + t (R(q) the usual column-vector rotation of the
quaternion). truth_median_gap_mm checks that reading: the median distance from a scan, placed by bun.conf,
to bun000 (a fraction of a millimetre where they overlap).
"""
import time

import numpy as np
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from amb_harness.support.core import amb_core
from amb_harness.support.paths import SHARED_DATA
from amb_harness.support.rotations import rotation_angle_deg

DESCRIPTION = "kd-tree ICP (FLANN + libcore steps) on the Stanford bunny scans against bun.conf, from 5 deg / 1 cm off"

SCANS = ("bun045.ply", "bun090.ply")
TARGET = "bun000.ply"
PERTURBATIONS = 4
PERTURB_DEG = 5.0
PERTURB_M = 0.01
DISTANCE_SCHEDULE_M = (0.02, 0.01, 0.005)
ITERATIONS_PER_STAGE = 40


def read_conf(path):
    """{file: 4x4 pose of the scan in the common frame}."""
    poses = {}
    for line in path.read_text().splitlines():
        words = line.split()
        if len(words) == 9 and words[0] == "bmesh":
            pose = np.eye(4)
            pose[:3, :3] = Rotation.from_quat([float(w) for w in words[5:9]]).as_matrix().T
            pose[:3, 3] = [float(w) for w in words[2:5]]
            poses[words[1]] = pose
    return poses


def perturbation(rng):
    axis, direction = rng.normal(size=3), rng.normal(size=3)
    T = np.eye(4)
    T[:3, :3] = Rotation.from_rotvec(np.radians(PERTURB_DEG) * axis / np.linalg.norm(axis)).as_matrix()
    T[:3, 3] = PERTURB_M * direction / np.linalg.norm(direction)
    return T


def register(source, target, T_init, method):
    T, iterations = T_init, 0
    for max_distance in DISTANCE_SCHEDULE_M:
        result = amb_core.register_clouds(source, target, T, method=method, max_distance_m=max_distance,
                                          max_iterations=ITERATIONS_PER_STAGE)
        T, iterations = result["transform"], iterations + result["iterations"]
    return T, iterations, result


def errors(T, truth):
    return (rotation_angle_deg(truth[:3, :3].T @ T[:3, :3]),
            float(1000 * np.linalg.norm(T[:3, 3] - truth[:3, 3])))


def measure(options):
    folder = SHARED_DATA / "stanford_bunny"
    if not (folder / "bun.conf").exists():
        raise SystemExit(f"amb eval bunny: the Stanford scans are not at {folder} (see ../shared/data/README.md)")
    poses = read_conf(folder / "bun.conf")
    target, _ = amb_core.read_point_cloud_ply(str(folder / TARGET))
    target_tree = cKDTree(target)
    rng = np.random.default_rng(options.seed)
    per_scan, worst = {}, {"point-to-plane": [0.0, 0.0], "point-to-point": [0.0, 0.0]}
    started = time.perf_counter()
    for scan in SCANS:
        source, _ = amb_core.read_point_cloud_ply(str(folder / scan))
        truth = np.linalg.inv(poses[TARGET]) @ poses[scan]
        gap = float(1000 * np.median(target_tree.query(source @ truth[:3, :3].T + truth[:3, 3])[0]))
        figures = {"points": int(len(source)), "truth_median_gap_mm": gap}
        for method in worst:
            rot, trans, iterations, inliers = [], [], [], []
            for _ in range(PERTURBATIONS):
                T, used, last = register(source, target, perturbation(rng) @ truth, method)
                r, t = errors(T, truth)
                rot.append(r), trans.append(t), iterations.append(used), inliers.append(last["inlier_fraction"])
            worst[method] = [max(worst[method][0], max(rot)), max(worst[method][1], max(trans))]
            figures[method] = {"rot_err_deg_max": max(rot), "trans_err_mm_max": max(trans),
                               "iterations_mean": float(np.mean(iterations)), "inlier_fraction": float(np.mean(inliers))}
        per_scan[scan] = figures
    metrics = {
        "rot_err_deg_max": worst["point-to-plane"][0],
        "trans_err_mm_max": worst["point-to-plane"][1],
        "point_to_point_rot_err_deg_max": worst["point-to-point"][0],
        "point_to_point_trans_err_mm_max": worst["point-to-point"][1],
        "scans": per_scan,
        "perturbations_per_scan": PERTURBATIONS,
        "distance_schedule_m": list(DISTANCE_SCHEDULE_M),
        "seconds": time.perf_counter() - started,
    }
    return {"metrics": metrics, "peers": {}}
