"""Fig. 4.10 and 4.14 of Sec. 4.2.4 and 4.3.4, redrawn from a kinematic identification of the simulated BERT.

IdentifyKinematics sweeps every joint at the eval's speed (kinematics/sim_run.py's SIM_SETTINGS) while the
project's tracker follows the hand (hand_poses "tracker"), as amb eval kinematics does. The model it finds is
drawn with its axes in camera space over the camera's image (Fig. 4.10), and the errors of its predictions
over a 3x3x3 grid of targets reached by IK are histogrammed per axis (Fig. 4.14). The drawing is kinematics/figures.py's, which amb eval kinematics uses too.
"""
import tempfile
from pathlib import Path

from amb_harness.kinematics import figures
from amb_harness.kinematics.sim_run import SIM_SETTINGS, identify_and_test
from amb_harness.robot_description import load_robot_description

SEED = 0


def draw(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    description, run = record()
    written = [out_dir / "fig_4_10_kinematic_model.png", out_dir / "fig_4_14_prediction_errors.png"]
    figures.draw_model(run.reference_rgb, run.model, description.camera, written[0])
    figures.draw_histograms(run.grid["translation_m"], run.grid["rotation_rad"], written[1])
    return written


def record(grid_steps=3):
    """The simulated BERT identified with the tracker at the eval's sweeps and tested on a grid_steps^3 grid:
    (its description, the KinematicsRun)."""
    description = load_robot_description()
    with tempfile.TemporaryDirectory() as model_dir:
        return description, identify_and_test(description, SEED, SIM_SETTINGS, Path(model_dir), grid_steps,
                                                  hand_poses_from="tracker")
