"""amb eval kinematics: identify the arm's kinematics on the simulated robot (Sec. 4.2.4) and test the model.

IdentifyKinematics (the onboard behaviour) sweeps every joint of the simulated robot while the hand is
tracked, fits each axis and writes the zero-reference model, its DH table and a URDF into
build/results/kinematics/, with the model drawn over the camera's image (model_axes.png, Fig. 4.10) and the
grid's error histograms (grid_errors.png, Fig. 4.14). Against the simulator's truth:
  axis_dir_err_deg_*   angle between each identified axis and the true one at the reference pose
  axis_pos_err_mm_*    distance of the identified axis point (the one nearest the hand) from the true axis
  endpoint_*           the same for the thesis's screw between the sweep's extreme poses (for comparison)
  pred_err_mm_*, rot_err_deg_*  over a 3D grid of targets reached by IK (Fig. 4.12): predicted hand pose
                       against the true one (Fig. 4.14)
  sim_time_s           simulated robot time spent identifying (the thesis: about 20 minutes for 9 joints)
"""
import json
import shutil
import subprocess

import numpy as np

from amb_harness.kinematics import figures, hand_poses
from amb_harness.kinematics.grid_test import run_grid
from amb_harness.kinematics.model_file import load_model
from amb_harness.kinematics.sim_identification import identify
from amb_harness.kinematics.true_axes import line_distance, true_axes_in_camera
from amb_harness.measurement import RESULTS

DESCRIPTION = "kinematic identification on the simulated robot: axis errors, IK grid prediction errors"

# Faster than the behaviour's defaults (which suit the real robot); tracking still sees < 2 mm per frame.
SETTINGS = {"max_sweep": 0.5, "max_sweep_speed": 0.2, "limit_margin": 0.12}
MAX_SIM_TIME_S = 20 * 60.0


def measure(options):
    from amb_harness.robot_description import load_robot_description
    from amb_harness.sim import SimWorld

    description = load_robot_description(options.robot)
    out = RESULTS / "kinematics"
    out.mkdir(parents=True, exist_ok=True)
    with SimWorld(description, seed=options.seed) as world:
        initial_true = world.true_positions()
        reference_rgb = world.capture().rgb
        hand = hand_poses.NoisyTruthHand(world, seed=options.seed)
        behaviour, sim_time_s = identify(world, hand, SETTINGS, MAX_SIM_TIME_S)
        if behaviour.progress != "done":
            raise SystemExit(f"amb eval kinematics: {behaviour.error}")
        paths = {"json": out / "model.json", "dh": out / "dh.csv", "urdf": out / "model.urdf"}
        behaviour.write_model(str(paths["json"]), str(paths["dh"]), str(paths["urdf"]))
        model = load_model(paths["json"])
        axes = axis_errors(behaviour, model, true_axes_in_camera(world, initial_true), description)
        figures.draw_model(reference_rgb, model, description.camera, out / "model_axes.png")
        grid = run_grid(world, model, seed=options.seed)
    (out / "grid_errors.json").write_text(json.dumps(grid) + "\n")
    figures.draw_histograms(grid["translation_m"], grid["rotation_rad"], out / "grid_errors.png")

    translation = np.linalg.norm(np.array(grid["translation_m"]).reshape(-1, 3), axis=1) * 1e3
    rotation = np.degrees(np.linalg.norm(np.array(grid["rotation_rad"]).reshape(-1, 3), axis=1))
    metrics = {
        "tracker": hand_poses.DESCRIPTION,
        "joints_identified": len(behaviour.joints),
        "sweeps_redone": int(sum(j["attempts"] - 1 for j in behaviour.joints)),
        "prismatic_joints": [j["name"] for j in model.joints if j["type"] == "prismatic"],
        **axes,
        "grid_targets": grid["targets"],
        "grid_reached_by_ik": grid["reached"],
        "pred_err_mm_median": percentile(translation, 50),
        "pred_err_mm_p95": percentile(translation, 95),
        "pred_err_mm_max": percentile(translation, 100),
        "rot_err_deg_median": percentile(rotation, 50),
        "rot_err_deg_p95": percentile(rotation, 95),
        "sim_time_s": round(sim_time_s, 1),
        "urdf_accepted_by_check_urdf": check_urdf(paths["urdf"]),
    }
    return {"metrics": metrics, "peers": {}}


def axis_errors(behaviour, model, truth, description):
    """Direction and position errors of the fitted axes and of the thesis's endpoint screws."""
    index = {j.name: i for i, j in enumerate(description.joints)}
    fit_dir, fit_pos, end_dir, end_pos = [], [], [], []
    for joint in model.joints:
        true_direction, true_point = truth[joint["robot_joint"]]
        direction = np.asarray(joint["direction"])
        fit_dir.append(angle_deg(direction, true_direction))
        fit_pos.append(line_distance(joint["point"], true_point, true_direction) * 1e3)
    for identified in behaviour.joints:
        true_direction, true_point = truth[index[identified["name"]]]
        screw = identified["endpoints"]
        end_dir.append(angle_deg(screw.direction, true_direction))
        point = np.asarray(screw.point)
        end_pos.append(line_distance(point, true_point, true_direction) * 1e3)
    return {"axis_dir_err_deg_max": max(fit_dir), "axis_dir_err_deg_mean": float(np.mean(fit_dir)),
            "axis_pos_err_mm_max": max(fit_pos), "axis_pos_err_mm_mean": float(np.mean(fit_pos)),
            "endpoint_axis_dir_err_deg_max": max(end_dir), "endpoint_axis_pos_err_mm_max": max(end_pos)}


def angle_deg(a, b):
    return float(np.degrees(np.arccos(np.clip(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))))


def percentile(values, q):
    return float(np.percentile(values, q)) if len(values) else None


def check_urdf(path):
    if shutil.which("check_urdf") is None:
        return None
    return subprocess.run(["check_urdf", str(path)], capture_output=True).returncode == 0
