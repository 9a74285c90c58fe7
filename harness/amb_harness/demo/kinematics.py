"""Layer: the arm's kinematic model identified on the simulated BERT (Sec. 4.2.4): every joint swept while
the project's tracker follows the hand (kinematics/hand_poses.py, as amb eval kinematics), the
axes found against the simulator's true ones, the model's predictions tested over a grid of targets reached
by IK (Sec. 4.3.4), and the model drawn in camera space (Fig. 4.10)."""
import time

from amb_harness.demo import Figure
from amb_harness.figures.kinematics import record
from amb_harness.kinematics import figures
from amb_harness.kinematics.errors import axis_errors, grid_errors

TITLE = "kinematics"
GRID_STEPS = 3


def run(context):
    started = time.perf_counter()
    description, identification = record(GRID_STEPS)
    path = context["out"] / "kinematic_model.png"
    figures.draw_model(identification.reference_rgb, identification.model, description.camera, path)
    context["artifacts"].append(path)
    axes = axis_errors(identification, description)
    grid = grid_errors(identification.grid)
    prismatic = [j["name"] for j in identification.model.joints if j["type"] == "prismatic"]
    reached = f"{identification.grid['reached']} of {identification.grid['targets']}"
    return [
        Figure(TITLE, "hand poses from", "the project's tracker (ICP on the hand's surfel model)"),
        Figure(TITLE, "joints identified", len(identification.identified)),
        Figure(TITLE, "prismatic joints found", ", ".join(prismatic) or "none"),
        Figure(TITLE, "axis direction error (max)", round(axes["axis_dir_err_deg_max"], 3), "deg"),
        Figure(TITLE, "axis position error (max)", round(axes["axis_pos_err_mm_max"], 2), "mm"),
        Figure(TITLE, "grid targets reached by IK", reached, f"({GRID_STEPS}x{GRID_STEPS}x{GRID_STEPS} grid)"),
        Figure(TITLE, "prediction error (median)", round(grid["pred_err_mm_median"], 2), "mm"),
        Figure(TITLE, "prediction error (p95)", round(grid["pred_err_mm_p95"], 2), "mm"),
        Figure(TITLE, "rotation error (median)", round(grid["rot_err_deg_median"], 3), "deg"),
        Figure(TITLE, "simulated robot time", round(identification.sim_time_s, 1), "s"),
        Figure(TITLE, "kinematics layer ran in", round(time.perf_counter() - started, 1), "s"),
    ]
