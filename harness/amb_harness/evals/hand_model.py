"""amb eval hand-model: the chain's surfel model of the hand against the true hand mesh (Sec. 4.2.3,
Sec. 4.3.3), and how its settings change it.

The chain runs find_hand, centre and hand_model in the world of --seed (runs/chain.py): the hand's box is
the centre layer's, never the simulator's. The model is measured as in Sec. 4.3.3 (metrics/surfel_model.py:
the seen points of the true mesh, each one's distance to the nearest disc). Each variant then reruns the
hand_model layer alone from the same find_hand and centre files (--resume in a copy of the folder) in a
world of the same seed, with some [behaviours.hand_model] keys overridden: the thesis's own method (every
addition beyond it off), the removal of unconfirmed surfels, erosion radii 0-2 px, and the phi_model x
d_max study of Fig. 4.7. The runs go in parallel (amb_harness.support.executor).

The model is written to build/results/hand_model.ply (binary PLY, readable by MeshLab and the rest).
metrics: rms_mm (goal <= 2.0, the thesis 4 mm), surfels, build_s (robot time of the layer), coverage, the
other way round model_to_mesh_rms_mm (goal <= 2.0) and off_mesh_surfel_fraction (surfels farther than 3 mm
from the true mesh, such as a wrist housing or the background; goal <= 0.05), the tracker's drift by the
layer's end, the most points one frame's cloud held (largest_cloud_points, of the tracker's max_points);
the same for each variant.
"""
import shutil

from amb_harness.metrics.chain import score_hand_model
from amb_harness.runs.chain import HAND_MODEL_LAYERS, run_chain
from amb_harness.support.behaviour_settings import THESIS_HAND_MODEL, behaviour_settings, hand_model_overrides
from amb_harness.support.executor import run_all
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description

DESCRIPTION = "hand surfel model: RMS distance from the true hand mesh (Sec. 4.3.3), the phi_model x d_max study"

MODEL_FILE = RESULTS / "hand_model.ply"
PHI_MODEL_DEG = (1.0, 5.0, 10.0)
D_MAX_M = (0.005, 0.01, 0.02)
EROSION_RADII_PX = (0, 1, 2)
FOLDER = RESULTS / "hand_model"


def variants():
    """name -> [behaviours.hand_model] overrides of every variant measured."""
    chosen = {"thesis_method": THESIS_HAND_MODEL,
              "with_unconfirmed_removed": hand_model_overrides(confirm_count=2, confirm_merges=3)}
    for radius in EROSION_RADII_PX:
        chosen[f"erosion_{radius}px"] = hand_model_overrides(erosion_radius_px=radius, normal_smoothing_px=radius + 1)
    for phi in PHI_MODEL_DEG:
        for d_max in D_MAX_M:
            chosen[f"phi{phi:g}_dmax{1000 * d_max:g}mm"] = hand_model_overrides(phi_model_deg=phi, d_max_m=d_max)
    return chosen


def build(job):
    """One hand model, job = (robot file, seed, folder, overrides, realism); its figures against the truth."""
    robot_file, seed, folder, overrides, realism = job
    resume = bool(overrides)
    if resume:
        shutil.rmtree(folder, ignore_errors=True)
        shutil.copytree(folder.parent / "base", folder)
    run = run_chain(robot_file, seed, False, folder, HAND_MODEL_LAYERS, overrides, resume=resume, fresh=not resume,
                    score=score_hand_model, realism=realism)
    if not run.result["ok"]:
        raise RuntimeError(f"amb eval hand_model: {run.result['failed_layer']} failed: {run.result['reason']}")
    figures = run.records["hand_model"]["figures"]
    return {**run.scores, "surfels": figures["surfels"], "merges": figures["merges"], "frames": figures["frames"],
            "lost_frames": figures["lost_frames"], "largest_cloud_points": figures["largest_cloud_points"],
            "build_s": run.records["hand_model"]["robot_time_s"],
            "processing_s": run.records["hand_model"]["wall_time_s"]}


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    description = load_robot_description(robot_file)
    folder = FOLDER / options.realism
    base = build((robot_file, options.seed, folder / "base", "", options.realism))
    MODEL_FILE.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(folder / "base" / "hand_model.ply", MODEL_FILE)
    # Variants whose settings are the base's are the base.
    base_text = behaviour_settings(description)["hand_model"]
    chosen = variants()
    distinct = {name: text for name, text in chosen.items() if behaviour_settings(description, text)["hand_model"] != base_text}
    results = run_all(build, [(robot_file, options.seed, folder / name, text, options.realism)
                              for name, text in distinct.items()],
                         "eval hand_model")
    measured = dict(zip(distinct, results))
    variant = {name: measured.get(name, base) for name in chosen}
    metrics = {"realism": options.realism, **base, "model_file": str(MODEL_FILE), "options": base_text,
               "thesis_method": variant["thesis_method"],
               "with_unconfirmed_removed": variant["with_unconfirmed_removed"],
               "erosion_rms_mm": {name: variant[name]["rms_mm"] for name in chosen if name.startswith("erosion")},
               "phi_model_x_d_max_rms_mm": {name: variant[name]["rms_mm"] for name in chosen if name.startswith("phi")}}
    return {"metrics": metrics, "peers": {}}
