"""A chained run's models against the world's truth, read once the chain is done:

hand model   rms_mm and coverage of the surfel model against the true hand mesh (metrics.surfel_model),
             its frame placed by the truth of the layer's first frame (the model's frame is that frame's
             camera frame), the mesh points seen in every VIEW_EVERY-th frame of the layer measured; the
             tracker's drift by the layer's end (its pose in hand_model.json against the truth there)
kinematics   every identified axis against the true one at the layer's reference pose (kinematics.errors),
             the model's predictions over a 3D grid of targets reached by IK (Fig. 4.12, 4.14), and whether
             check_urdf accepts the URDF
"""
import shutil
import subprocess
from types import SimpleNamespace

import numpy as np

from amb_harness.metrics.kinematics import axis_errors, grid_errors, joint_types
from amb_harness.metrics.surfel_model import (
    MESH_SAMPLES, mesh_as_discs, model_against_mesh, model_to_mesh, sample_mesh, seen_mask
)
from amb_harness.metrics.true_axes import true_axes_in_camera
from amb_harness.runs.chain import hand_model_state
from amb_harness.runs.ik_grid import run_grid
from amb_harness.support.core import amb_core
from amb_harness.support.model_file import load_model
from amb_harness.support.rotations import rotation_angle_deg

VIEW_EVERY = 6
GRID_STEPS = 3


def layer_frames(camera, record):
    """The (time, readings) a NotingCamera noted for the frames of a layer's record."""
    start, end = record["robot_start_s"], record["robot_start_s"] + record["robot_time_s"]
    return [(t, q) for t, q in camera.noted if start < t <= end + 1e-9]


def finished(run, layer):
    record = run.records.get(layer)
    return record if record is not None and record["status"] == "ok" else None


def T_hand_model(run, world, camera):
    """Where the hand model's frame (the camera frame of the layer's first frame) sits in the true hand's."""
    first_time, first_readings = layer_frames(camera, run.records["hand_model"])[0]
    T_cam_hand, _ = world.truth_at(first_time, world.true_links(first_readings, first_time))
    return np.linalg.inv(T_cam_hand)


def score_hand_model(run, world, camera):
    """rms_mm, coverage, seen_mesh_samples, model_to_mesh_rms_mm, off_mesh_surfel_fraction, drift_mm and
    drift_deg of the chain's hand model."""
    record = finished(run, "hand_model")
    if record is None:
        return
    truth = world.robot_truth()
    frames = layer_frames(camera, record)
    # What the model should cover is what the camera saw while it was built: the wrist turn's frames (the
    # distal turns after it only track and remove, and show the hand from angles it never merged).
    built_until = frames[0][0] + record["figures"]["turn_s"] + 1e-6
    views = [world.truth_at(t, world.true_links(q, t)) for t, q in frames[::VIEW_EVERY] if t <= built_until]
    samples = sample_mesh(truth["hand_vertices"], truth["hand_faces"], MESH_SAMPLES, np.random.default_rng(run.seed))
    seen = seen_mask(samples, views, world.description.camera)
    surfels = amb_core.read_surfel_ply(str(run.folder / "hand_model.ply"))
    placed = T_hand_model(run, world, camera)
    run.scores.update(model_against_mesh(surfels["positions"], surfels["normals"], surfels["radii"].ravel(), placed,
                                         samples[seen]))
    discs = mesh_as_discs(truth["hand_vertices"], truth["hand_faces"], np.random.default_rng(run.seed))
    run.scores.update(model_to_mesh(surfels["positions"], placed, discs))
    # The tracker's pose at the layer's end against the truth there (the model frame carried by each).
    last_time, last_readings = frames[-1]
    T_cam_hand_end, _ = world.truth_at(last_time, world.true_links(last_readings, last_time))
    true_end = T_cam_hand_end @ placed
    tracked = hand_model_state(run.folder)["T_cam_model"]
    run.scores.update({"seen_mesh_samples": int(seen.sum()),
                       "drift_mm": float(1000 * np.linalg.norm(true_end[:3, 3] - tracked[:3, 3])),
                       "drift_deg": rotation_angle_deg(true_end[:3, :3].T @ tracked[:3, :3])})


def score_kinematics(run, world, camera):
    """The identified axes against the true ones, the IK grid's prediction errors and check_urdf."""
    record = finished(run, "kinematics")
    if record is None:
        return
    description = world.description
    model = load_model(run.folder / "model.json")
    # The layer's reference pose: where the layer before it left the joints, and the kinematics layer too.
    reference_true = world.true_links(run.records["hand_model"]["readings"])
    endpoints = [SimpleNamespace(name=j["name"], endpoints=SimpleNamespace(**j["endpoint"]))
                 for j in record["figures"]["joints"]]
    identified = SimpleNamespace(model=model, true_axes=true_axes_in_camera(world, reference_true),
                                 identified=[{"name": e.name, "endpoints": e.endpoints} for e in endpoints])
    run.scores.update(axis_errors(identified, description))
    run.scores.update(joint_types(model, description))
    T_hand_tracked = T_hand_model(run, world, camera) @ hand_model_state(run.folder)["T_model_hand"]
    grid = run_grid(world, model, T_hand_tracked, steps=GRID_STEPS, seed=run.seed)
    run.scores.update({"grid_targets": grid["targets"], "grid_reached_by_ik": grid["reached"],
                       "grid_unreached_at_limits": sum(bool(u["at_limits"]) for u in grid["unreached"]),
                       **grid_errors(grid), "grid": grid})
    run.scores["urdf_accepted_by_check_urdf"] = check_urdf(run.folder / "model.urdf")


def score_chain(run, world, camera):
    score_hand_model(run, world, camera)
    score_kinematics(run, world, camera)


def check_urdf(path):
    """Whether ROS's check_urdf accepts the file; None where check_urdf is not installed."""
    if shutil.which("check_urdf") is None:
        return None
    return subprocess.run(["check_urdf", str(path)], capture_output=True).returncode == 0
