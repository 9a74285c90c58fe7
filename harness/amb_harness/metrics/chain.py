"""A chained run's models against the world's truth, read once the chain is done:

hand model   rms_mm and coverage of the surfel model against the true hand mesh (metrics.surfel_model),
             its frame placed by the truth of the layer's first frame (the model's frame is that frame's
             camera frame), the mesh points seen in every VIEW_EVERY-th frame of the layer measured
kinematics   every identified axis against the true one at the layer's reference pose (kinematics.errors),
             the model's predictions over a 3D grid of targets reached by IK (Fig. 4.12, 4.14), and whether
             check_urdf accepts the URDF
"""
import shutil
import subprocess

import numpy as np

from amb_harness.kinematics.errors import axis_errors, grid_errors
from amb_harness.kinematics.grid_test import run_grid
from amb_harness.kinematics.model_file import load_model
from amb_harness.kinematics.true_axes import true_axes_in_camera
from amb_harness.metrics.surfel_model import MESH_SAMPLES, model_against_mesh, sample_mesh, seen_mask
from amb_harness.runs.chain import hand_model_state

VIEW_EVERY = 6
GRID_STEPS = 3


class _Identified:
    """What kinematics.errors.axis_errors reads of a run: the model and the true axes (the chain's records
    hold no endpoint screws, so those metrics are None)."""

    def __init__(self, model, true_axes):
        self.model, self.true_axes, self.identified = model, true_axes, []


def layer_frames(camera, record):
    """The (time, readings) noted for the frames of a layer's record."""
    start, end = record["robot_start_s"], record["robot_start_s"] + record["robot_time_s"]
    return [(t, q) for t, q in camera.noted if start < t <= end + 1e-9]


def score_chain(run, world, camera):
    """Fills run.scores with the hand model's and the kinematics' errors, for the layers that finished."""
    import amb_core
    records = run.records
    description = world.description
    truth = world.robot_truth()
    offsets = truth["homing_offsets"]
    hand = records.get("hand_model")
    if hand is None or hand["status"] != "ok":
        return
    frames = layer_frames(camera, hand)
    first_time, first_readings = frames[0]
    T_cam_hand_first, _ = world.truth_at(first_time, first_readings + offsets)
    T_hand_model = np.linalg.inv(T_cam_hand_first)
    views = [world.truth_at(t, q + offsets) for t, q in frames[::VIEW_EVERY]]
    samples = sample_mesh(truth["hand_vertices"], truth["hand_faces"], MESH_SAMPLES, np.random.default_rng(run.seed))
    seen = seen_mask(samples, views, description.camera)
    surfels = amb_core.read_surfel_ply(str(run.folder / "hand_model.ply"))
    run.scores.update(model_against_mesh(surfels["positions"], surfels["normals"], surfels["radii"].ravel(), T_hand_model,
                                         samples[seen]))
    kinematics = records.get("kinematics")
    if kinematics is None or kinematics["status"] != "ok":
        return
    model = load_model(run.folder / "model.json")
    reference_true = np.asarray(hand["readings"]) + offsets  # the kinematics layer starts where hand_model ended
    identified = _Identified(model, true_axes_in_camera(world, reference_true))
    errors = axis_errors(identified, description)
    run.scores.update({key: errors[key] for key in ("axis_dir_err_deg_max", "axis_pos_err_mm_max", "axis_err_by_joint")})
    T_hand_tracked = T_hand_model @ hand_model_state(run.folder)["T_model_hand"]
    grid = run_grid(world, model, T_hand_tracked, steps=GRID_STEPS, seed=run.seed)
    run.scores.update({"grid_targets": grid["targets"], "grid_reached_by_ik": grid["reached"], **grid_errors(grid)})
    run.scores["urdf_accepted_by_check_urdf"] = check_urdf(run.folder / "model.urdf")


def check_urdf(path):
    """Whether ROS's check_urdf accepts the file; None where check_urdf is not installed."""
    if shutil.which("check_urdf") is None:
        return None
    return subprocess.run(["check_urdf", str(path)], capture_output=True).returncode == 0
