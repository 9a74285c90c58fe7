"""Layer by layer, one chained run of the simulated BERT (runs/chain.py): find_hand among distractors and
flickering light, centre, hand_model, kinematics, each fed only by the ones before it, into one models
folder (out/demo/models); then its models against the simulator's truth (metrics/chain.py). Draws the hand
where the wave found it, the centring path (as Fig. 4.11), the surfel model (as Fig. 4.6) and the
kinematic model in camera space (as Fig. 4.10)."""
import shutil

import numpy as np
from PIL import Image, ImageDraw

from amb_harness.demo import Figure
from amb_harness.drawing import kinematics as kinematics_drawing
from amb_harness.drawing.hand_finding import draw_centring_paths
from amb_harness.drawing.hand_model import draw_surfel_model
from amb_harness.metrics.chain import score_chain
from amb_harness.runs.chain import run_chain, stderr_progress
from amb_harness.support.core import amb_core
from amb_harness.support.model_file import load_model
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description

TITLE = "the chain"
SEED = 70003            # a world with distractors (a sliding box, a pendulum) before the arm


def rest_image(folder, layer):
    return np.asarray(Image.open(folder / f"{layer}_rest.pgm"))


def draw_found_hand(folder, figures_of_layer, path):
    image = Image.fromarray(rest_image(folder, "find_hand")).convert("RGB")
    x, y, w, h = figures_of_layer["box"]
    ImageDraw.Draw(image).rectangle((x, y, x + w - 1, y + h - 1), outline=(255, 64, 64), width=2)
    image.save(path)


def run(context):
    description = load_robot_description(DEFAULT_ROBOT)
    folder = context["out"] / "models"
    shutil.rmtree(folder, ignore_errors=True)
    reference = {}

    def score(run, world, camera):
        reference["rgb"] = world.capture().rgb  # the joints are back at the kinematics' reference pose
        score_chain(run, world, camera)

    chained = run_chain(DEFAULT_ROBOT, SEED, True, folder, score=score, progress=stderr_progress("amb demo: "))
    records, scores = chained.records, chained.scores
    rows = [Figure(TITLE, "layers finished", " -> ".join(r["layer"] for r in chained.result["records"] if r["status"] == "ok")),
            Figure(TITLE, "truth read by the robot during the chain", chained.truth_reads_during_chain, "times"),
            Figure(TITLE, "commands refused as outside the limits", chained.refused_commands),
            Figure(TITLE, "robot time of the whole chain", round(chained.robot_time_s, 1), "s")]
    if not chained.result["ok"]:
        rows.append(Figure(TITLE, f"{chained.result['failed_layer']} failed", chained.result["reason"]))
    artifacts = context["artifacts"]
    if "find_hand" in records and records["find_hand"]["status"] == "ok":
        hand = records["find_hand"]["figures"]
        artifacts.append(context["out"] / "find_hand.png")
        draw_found_hand(folder, hand, artifacts[-1])
        rows += [Figure("find_hand", "outcome", f"{hand['outcome']} in {len(hand['episodes'])} wave episode(s)"),
                 Figure("find_hand", "robot time", round(records["find_hand"]["robot_time_s"], 1), "s")]
    if "centre" in records and records["centre"]["status"] == "ok":
        centre = records["centre"]["figures"]
        path = {"measured": [p for p in centre["path_px"] if p], "true_end": None, "iterations": centre["iterations"]}
        artifacts.append(context["out"] / "centring_path.png")
        draw_centring_paths([path], description.camera, artifacts[-1], background=rest_image(folder, "centre"))
        rows += [Figure("centre", "iterations of Algorithm 1", centre["iterations"]),
                 Figure("centre", "hand centre from the image centre (its own estimate)", round(centre["error_px"], 1), "px")]
    if "hand_model" in records and records["hand_model"]["status"] == "ok":
        surfels = amb_core.read_surfel_ply(str(folder / "hand_model.ply"))
        artifacts.append(context["out"] / "hand_surfel_model.png")
        draw_surfel_model(surfels["positions"], surfels["normals"], surfels["colours"], surfels["radii"].ravel(),
                          artifacts[-1])
        built = records["hand_model"]["figures"]
        rows += [Figure("hand_model", "surfels", built["surfels"]),
                 Figure("hand_model", "RMS distance from the true hand mesh", round(scores["rms_mm"], 2), "mm (thesis 4)"),
                 Figure("hand_model", "seen mesh within 3 mm of the model", round(100 * scores["coverage"], 1), "%"),
                 Figure("hand_model", "tracking drift by the layer's end", round(scores["drift_mm"], 2), "mm"),
                 Figure("hand_model", "robot time", round(records["hand_model"]["robot_time_s"], 1), "s")]
    if "kinematics" in records and records["kinematics"]["status"] == "ok":
        artifacts.append(context["out"] / "kinematic_model.png")
        kinematics_drawing.draw_model(reference["rgb"], load_model(folder / "model.json"), description.camera, artifacts[-1])
        identified = records["kinematics"]["figures"]
        rows += [Figure("kinematics", "joints identified", identified["joints_identified"],
                        f"({identified['sweeps_redone']} sweeps redone)"),
                 Figure("kinematics", "axis direction error (max)", round(scores["axis_dir_err_deg_max"], 3), "deg"),
                 Figure("kinematics", "axis position error (max)", round(scores["axis_pos_err_mm_max"], 2), "mm"),
                 Figure("kinematics", "grid targets reached by IK", f"{scores['grid_reached_by_ik']} of {scores['grid_targets']}"),
                 Figure("kinematics", "prediction error (p95)", round(scores["pred_err_mm_p95"], 2), "mm"),
                 Figure("kinematics", "URDF accepted by check_urdf", scores["urdf_accepted_by_check_urdf"]),
                 Figure("kinematics", "robot time", round(records["kinematics"]["robot_time_s"], 1), "s")]
    artifacts += [folder / "run.jsonl"]
    return rows
