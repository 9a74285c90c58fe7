"""Fig. 4.6 and 4.7 of Sec. 4.2.3, and tracking error histograms (in the manner of Fig. 4.14), redrawn
from a chained run of the simulated robot.

The chain (find_hand, centre, hand_model: runs/chain.py) builds the hand's surfel model (Fig. 4.6: the
surfels seen from several sides, shaded by how directly they face the viewer); a short move of the first
two centring joints after it is tracked with the tracker the chain left (amb_core.HandTracker.from_models).
The errors against the simulator's truth of every frame tracked make the histograms: the model centroid's
error along the camera's x, y, z in mm and the rotation error about them in degrees. Fig. 4.7, the
phi_model x d_max study with the RMS distance from the true hand mesh per cell, is read from the last
`amb eval hand_model` (build/results/); without one it is skipped with a note.
"""
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from amb_harness.drawing.hand_model import draw_error_histograms, draw_parameter_study, draw_surfel_model
from amb_harness.metrics.tracking import tracking_errors
from amb_harness.runs.arm_motion import record_arm_motion
from amb_harness.runs.chain import HAND_MODEL_LAYERS, run_chain
from amb_harness.support.behaviour_settings import behaviour_settings
from amb_harness.support.core import amb_core
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT

SEED = 0


def draw(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    recorded = {}

    def track_a_move(run, world, camera):
        tracker = amb_core.HandTracker.from_models(run.robot_file, str(run.folder))
        T_hand_model = np.linalg.inv(world.frame_truth().T_cam_hand) @ tracker.T_cam_model
        move = record_arm_motion(world, behaviour_settings(world.description)["centre"]["joints"][:2])
        poses = [tracker.T_cam_model if tracker.track(f.depth_mm, f.rgb, f.time_s) else None for f in move]
        recorded.update(tracker=tracker, move=move, poses=poses, T_hand_model=T_hand_model)

    with tempfile.TemporaryDirectory() as folder:
        run = run_chain(DEFAULT_ROBOT, SEED, False, Path(folder) / "models", HAND_MODEL_LAYERS, score=track_a_move)
    if not run.result["ok"]:
        raise RuntimeError(f"figures hand_model: {run.result['failed_layer']} failed: {run.result['reason']}")
    tracker = recorded["tracker"]
    written = [out_dir / "fig_4_6_hand_surfel_model.png"]
    draw_surfel_model(tracker.positions, tracker.normals, tracker.colours, tracker.radii, written[0])
    result = RESULTS / "eval-hand_model.json"
    if result.exists():
        written.append(out_dir / "fig_4_7_phi_model_x_d_max.png")
        draw_parameter_study(json.loads(result.read_text())["metrics"]["phi_model_x_d_max_rms_mm"], written[-1])
    else:
        print(f"figure 4.7 skipped: no {result}; run `./amb eval hand_model` first", file=sys.stderr)
    move, poses = recorded["move"], recorded["poses"]
    errors = {f"arm move ({sum(p is not None for p in poses)} of {len(move)} frames)":
              tracking_errors(poses, [f.T_cam_hand for f in move], recorded["T_hand_model"],
                              tracker.positions.mean(axis=0))}
    written.append(out_dir / "tracking_error_histograms.png")
    draw_error_histograms(errors, written[-1])
    return written


