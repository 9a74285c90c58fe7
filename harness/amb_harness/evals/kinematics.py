"""amb eval kinematics: identify the arm's kinematics on the simulated robot (Sec. 4.2.4) and test the model.

IdentifyKinematics (the onboard behaviour) sweeps every joint of the simulated robot while the hand is
tracked (--hand-poses tracker, the default: the project's HandTracker; --hand-poses truth: the simulator's
pose with Kinect-like noise; see kinematics/hand_poses.py), fits each axis and writes the zero-reference
model, its DH table and a URDF into build/results/kinematics/, with the model drawn over the camera's image
(model_axes.png, Fig. 4.10) and the grid's error histograms (grid_errors.png, Fig. 4.14). Against the simulator's truth:
  axis_dir_err_deg_*   angle between each identified axis and the true one at the reference pose
  axis_pos_err_mm_*    distance of the identified axis point (the one nearest the hand) from the true axis,
                       over the revolute joints (a prismatic joint's axis has a direction only)
  axis_err_by_joint    each joint's direction (deg) and position (mm) errors
  endpoint_*           the same for the thesis's screw between the sweep's extreme poses (for comparison)
  prismatic_*          the joints the MJCF makes prismatic (slides): how many were identified as prismatic,
                       and the angle between their identified and true directions; joints_misclassified
                       names every joint identified with the other type
  pred_err_mm_*, rot_err_deg_*  over a 3D grid of targets reached by IK (Fig. 4.12): predicted hand pose
                       against the true one (Fig. 4.14)
  grid_unreached_at_limits  the grid's targets IK did not reach whose nearest attempt rests on a joint limit:
                       out of reach with the reference orientation (grid_errors.json names the joints)
  sim_time_s           simulated robot time spent identifying (the thesis: about 20 minutes for 9 joints)
"""
import json
import shutil
import subprocess

from amb_harness.kinematics import figures, hand_poses
from amb_harness.kinematics.errors import axis_errors, grid_errors, joint_types
from amb_harness.kinematics.sim_run import SIM_SETTINGS, IdentificationFailed, identify_and_test
from amb_harness.measurement import RESULTS
from amb_harness.robot_description import load_robot_description

DESCRIPTION = "kinematic identification on the simulated robot: axis errors, IK grid prediction errors"


def measure(options):
    description = load_robot_description(options.robot)
    out = RESULTS / "kinematics"
    try:
        run = identify_and_test(description, options.seed, SIM_SETTINGS, out, hand_poses_from=options.hand_poses)
    except (IdentificationFailed, hand_poses.HandModelFailed) as error:
        raise SystemExit(f"amb eval kinematics (hand poses from the {options.hand_poses}): {error}") from None
    figures.draw_model(run.reference_rgb, run.model, description.camera, out / "model_axes.png")
    (out / "grid_errors.json").write_text(json.dumps(run.grid) + "\n")
    figures.draw_histograms(run.grid["translation_m"], run.grid["rotation_rad"], out / "grid_errors.png")
    metrics = {
        "hand_poses": options.hand_poses,
        "tracker": hand_poses.SOURCES[options.hand_poses].DESCRIPTION,
        "joints_identified": len(run.identified),
        "sweeps_redone": int(sum(j["attempts"] - 1 for j in run.identified)),
        "prismatic_joints": [j["name"] for j in run.model.joints if j["type"] == "prismatic"],
        **axis_errors(run, description),
        **joint_types(run.model, description),
        "grid_targets": run.grid["targets"],
        "grid_reached_by_ik": run.grid["reached"],
        "grid_unreached_at_limits": sum(bool(u["at_limits"]) for u in run.grid["unreached"]),
        **grid_errors(run.grid),
        "sim_time_s": round(run.sim_time_s, 1),
        "urdf_accepted_by_check_urdf": check_urdf(run.paths["urdf"]),
    }
    return {"metrics": metrics, "peers": {}}


def check_urdf(path):
    if shutil.which("check_urdf") is None:
        return None
    return subprocess.run(["check_urdf", str(path)], capture_output=True).returncode == 0
