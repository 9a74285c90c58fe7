"""amb eval kinematics: the chain's kinematic model of the simulated robot (Sec. 4.2.4) against the truth.

The chain runs in the world of --seed (runs/chain.py): IdentifyKinematics sweeps every joint while the
hand is tracked by the model the hand_model layer built from the centre layer's box, and writes the
zero-reference model, its DH table and a URDF into build/results/kinematics/, with the model drawn over
the camera's image (model_axes.png, Fig. 4.10) and the grid's error histograms (grid_errors.png,
Fig. 4.14). Against the simulator's truth (metrics/chain.py):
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
  sim_time_s           robot time of the kinematics layer (the thesis: about 20 minutes for 9 joints)
"""
import json

from amb_harness.drawing import kinematics as kinematics_drawing
from amb_harness.metrics.chain import score_chain
from amb_harness.runs.chain import run_chain
from amb_harness.support.model_file import load_model
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description

DESCRIPTION = "kinematic identification on the simulated robot: axis errors, IK grid prediction errors"
SCORES = ("axis_dir_err_deg_max", "axis_dir_err_deg_mean", "axis_pos_err_mm_max", "axis_pos_err_mm_mean",
          "endpoint_axis_dir_err_deg_max", "endpoint_axis_pos_err_mm_max", "prismatic_dir_err_deg_max",
          "axis_err_by_joint", "prismatic_joints_true", "prismatic_joints_identified", "joints_misclassified",
          "grid_targets", "grid_reached_by_ik", "grid_unreached_at_limits", "pred_err_mm_median", "pred_err_mm_p95",
          "pred_err_mm_max", "rot_err_deg_median", "rot_err_deg_p95", "urdf_accepted_by_check_urdf")


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    description = load_robot_description(robot_file)
    out = RESULTS / "kinematics" / options.realism
    reference = {}

    def score(run, world, camera):
        reference["rgb"] = world.capture().rgb  # the joints are back at the reference pose
        score_chain(run, world, camera)

    run = run_chain(robot_file, options.seed, False, out, fresh=True, score=score, realism=options.realism)
    if not run.result["ok"]:
        raise SystemExit(f"amb eval kinematics: {run.result['failed_layer']} failed: {run.result['reason']}")
    model = load_model(out / "model.json")
    kinematics_drawing.draw_model(reference["rgb"], model, description.camera, out / "model_axes.png")
    grid = run.scores["grid"]
    (out / "grid_errors.json").write_text(json.dumps(grid) + "\n")
    kinematics_drawing.draw_histograms(grid["translation_m"], grid["rotation_rad"], out / "grid_errors.png")
    layer = run.records["kinematics"]
    metrics = {
        "realism": options.realism,
        "joints_identified": layer["figures"]["joints_identified"],
        "sweeps_redone": layer["figures"]["sweeps_redone"],
        "prismatic_joints": [j["name"] for j in model.joints if j["type"] == "prismatic"],
        **{key: run.scores[key] for key in SCORES},
        "sim_time_s": round(layer["robot_time_s"], 1),
    }
    return {"metrics": metrics, "peers": {}}
