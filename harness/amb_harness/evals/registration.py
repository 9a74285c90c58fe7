"""amb eval registration: `amb register`'s kd-tree ICP, with its own defaults, on the real Stanford scans.

Each pair of PAIRS is registered from its bun.conf transform perturbed by PERTURB_DEG about a random axis
and PERTURB_M in a random direction (PERTURBATIONS seeded draws per pair), with exactly the defaults that
`amb register SOURCE TARGET` uses: point-to-plane (the target's normals estimated from its neighbours),
Tukey weights, gates halving from 32 to 2 times the target's point spacing. Eq. 5.2's point-to-point runs
beside it with the same defaults. Errors are against bun.conf; rot_err_deg_max and trans_err_mm_max are
the worst over every pair and draw.

The peer is Open3D's registration_icp, point-to-point and point-to-plane (normals from its
estimate_normals), with its documented convergence criteria, on the same pairs from the same starts. A
single gate is all it takes, so it is given ours three ways: our first (coarsest) gate, our last
(finest), and our whole schedule, one call per gate. The work differs in that Open3D weights every pair
within the gate alike; each searches the pairs with its own kd-tree (ours FLANN's), on one thread.
"""
import time

import numpy as np

from amb_harness.fixtures.stanford_scans import (
    median_gap_mm, perturbation, read_conf, read_scan, require, true_transform
)
from amb_harness.support.core import amb_core
from amb_harness.support.peers import import_open3d
from amb_harness.support.rotations import rotation_angle_deg

DESCRIPTION = "amb register's defaults on the real Stanford bunny scan pairs from 5 deg / 1 cm off, beside Open3D's ICP"

PAIRS = (("bun045.ply", "bun000.ply"), ("bun090.ply", "bun000.ply"), ("bun090.ply", "bun045.ply"))
PERTURBATIONS = 5
PERTURB_DEG = 5.0
PERTURB_M = 0.01
METHODS = ("point-to-plane", "point-to-point")


def errors(T, truth):
    """(rotation error in degrees, translation error in mm) of T against truth."""
    return (rotation_angle_deg(truth[:3, :3].T @ T[:3, :3]), float(1000 * np.linalg.norm(T[:3, 3] - truth[:3, 3])))


def worst(runs):
    """The largest rotation and translation errors, the mean seconds (and iterations, where counted) of a
    list of (rot, trans, seconds[, iterations])."""
    columns = np.array(runs).T
    figures = {"rot_err_deg_max": float(columns[0].max()), "trans_err_mm_max": float(columns[1].max()),
               "seconds_mean": float(columns[2].mean())}
    if len(columns) > 3:
        figures["iterations_mean"] = float(columns[3].mean())
    return figures


class Open3dRegistration:
    """Open3D's registration_icp on one pair, with its documented defaults, at the gates it is given."""

    def __init__(self, open3d, source, target):
        self.o3d = open3d
        registration = open3d.pipelines.registration
        self.source = open3d.geometry.PointCloud(open3d.utility.Vector3dVector(source.astype(np.float64)))
        self.target = open3d.geometry.PointCloud(open3d.utility.Vector3dVector(target.astype(np.float64)))
        self.target.estimate_normals()
        self.estimations = {"point-to-plane": registration.TransformationEstimationPointToPlane(),
                            "point-to-point": registration.TransformationEstimationPointToPoint()}

    def register(self, T_init, method, gates):
        T = T_init
        for gate in gates:
            T = self.o3d.pipelines.registration.registration_icp(self.source, self.target, gate, T,
                                                                 self.estimations[method]).transformation
        return np.asarray(T)


def measure(options):
    folder = require("amb eval registration")
    open3d = import_open3d("eval registration")
    poses = read_conf(folder / "bun.conf")
    rng = np.random.default_rng(options.seed)
    ours = {method: [] for method in METHODS}
    peer = {f"{method} {gates}": [] for method in METHODS for gates in ("coarse gate", "fine gate", "our schedule")}
    per_pair, schedule = {}, None
    for source_name, target_name in PAIRS:
        source, target = read_scan(folder, source_name), read_scan(folder, target_name)
        truth = true_transform(poses, source_name, target_name)
        o3d_pair = Open3dRegistration(open3d, source, target)
        pair = f"{source_name[:-4]} -> {target_name[:-4]}"
        figures = {"points": [int(len(source)), int(len(target))],
                   "truth_median_gap_mm": median_gap_mm(source, target, truth)}
        starts = [perturbation(rng, PERTURB_DEG, PERTURB_M) @ truth for _ in range(PERTURBATIONS)]
        for method in METHODS:
            runs = []
            for start in starts:
                began = time.perf_counter()
                result = amb_core.register_clouds(source, target, start, method=method)
                runs.append((*errors(result["transform"], truth), time.perf_counter() - began, result["iterations"]))
                schedule = result["gates_m"]
            ours[method] += runs
            figures[method] = {**worst(runs), "point_spacing_mm": 1000 * result["point_spacing_m"]}
            for gates, chosen in (("coarse gate", schedule[:1]), ("fine gate", schedule[-1:]), ("our schedule", schedule)):
                peer_runs = []
                for start in starts:
                    began = time.perf_counter()
                    T = o3d_pair.register(start, method, chosen)
                    peer_runs.append((*errors(T, truth), time.perf_counter() - began))
                peer[f"{method} {gates}"] += peer_runs
                figures[f"open3d {method} {gates}"] = worst(peer_runs)
        per_pair[pair] = figures
        print(f"amb eval registration: {pair}: ours {figures['point-to-plane']['rot_err_deg_max']:.3f} deg "
              f"{figures['point-to-plane']['trans_err_mm_max']:.3f} mm", flush=True)
    plane, point = worst(ours["point-to-plane"]), worst(ours["point-to-point"])
    metrics = {"rot_err_deg_max": plane["rot_err_deg_max"], "trans_err_mm_max": plane["trans_err_mm_max"],
               "seconds_mean": plane["seconds_mean"],
               "point_to_point_rot_err_deg_max": point["rot_err_deg_max"],
               "point_to_point_trans_err_mm_max": point["trans_err_mm_max"],
               "point_to_point_seconds_mean": point["seconds_mean"],
               "iterations_mean": plane["iterations_mean"], "point_to_point_iterations_mean": point["iterations_mean"],
               "pairs": per_pair, "perturbations_per_pair": PERTURBATIONS,
               "gates_m_of_the_last_pair": schedule}
    return {"metrics": metrics, "peers": {"open3d": {name: worst(runs) for name, runs in peer.items()}}}
