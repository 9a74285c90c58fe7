"""Fig. 4.10 and 4.14 of Sec. 4.2.4 and 4.3.4, redrawn from a chained run of the simulated BERT.

The chain runs every layer (runs/chain.py), as amb eval kinematics does: IdentifyKinematics sweeps every
joint while the hand model's tracker follows the hand. The model it finds is drawn with its axes in camera
space over the camera's image (Fig. 4.10), and the errors of its predictions over a 3x3x3 grid of targets
reached by IK are histogrammed per axis (Fig. 4.14). The drawing is drawing/kinematics.py's, which amb eval
kinematics uses too.
"""
import tempfile
from pathlib import Path

from amb_harness.drawing import kinematics as kinematics_drawing
from amb_harness.metrics.chain import score_kinematics
from amb_harness.runs.chain import run_chain
from amb_harness.support.model_file import load_model
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description

SEED = 0


def draw(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    description = load_robot_description(DEFAULT_ROBOT)
    reference = {}

    def score(run, world, camera):
        reference["rgb"] = world.capture().rgb  # the joints are back at the reference pose
        score_kinematics(run, world, camera)

    with tempfile.TemporaryDirectory() as folder:
        run = run_chain(DEFAULT_ROBOT, SEED, False, Path(folder) / "models", score=score)
        if not run.result["ok"]:
            raise RuntimeError(f"figures kinematics: {run.result['failed_layer']} failed: {run.result['reason']}")
        model = load_model(run.folder / "model.json")
    written = [out_dir / "fig_4_10_kinematic_model.png", out_dir / "fig_4_14_prediction_errors.png"]
    kinematics_drawing.draw_model(reference["rgb"], model, description.camera, written[0])
    grid = run.scores["grid"]
    kinematics_drawing.draw_histograms(grid["translation_m"], grid["rotation_rad"], written[1])
    return written
