"""amb eval sim: the simulated world against its own ground truth and models.

- the Kinect's depth noise on a flat wall at 0.6, 1, 2 and 3 m: each pixel's spread over NOISE_FRAMES
  frames against sigma_z(z) of Nguyen et al.; what stays from frame to frame (a real device's fixed
  pattern); the distance at which two pixels' noise stops being alike (correlation length, 1/e);
- its lateral noise at a board's straight edge 1 m away, the board turned 0, 45 and 70 degrees: how far
  the edge's pixels stray from a line, against sigma_L(theta) of Nguyen et al.;
- the hand mask: the ground-truth hand mesh, posed by T_cam_hand and projected with the intrinsics by an
  independent rasteriser, against the rendered segmentation, over the 180 degree wrist turn of Sec. 4.2.3
  with distractors in view;
- determinism: the same seed gives the same frames bit for bit, another seed other noise;
- the joints over that episode: encoders off their motors by exactly the hidden offset, speeds within
  their limits;
- the simulator against the real BERT (metrics/thesis_figures.py), with the thesis's own methods: over
  THESIS_SEEDS worlds, the hand model built and tracked as the thesis did (THESIS_HAND_MODEL, in the model
  and in the tracker) through the test poses of Sec. 4.3.2, the precision per axis against Table 4.1 and
  the accuracy against its 2 mm (thesis_table_4_1_ratio, thesis_accuracy_ratio); and the ISO 9283
  repeatability against its 2.91 mm (thesis_repeatability_ratio). A ratio is the simulator's over the
  thesis's; within a factor 2 (1.5 for the repeatability) is the simulator's goal at `real`.
"""
import numpy as np

from amb_harness.metrics.depth_noise import correlation_length_px, edge_straying_px, fixed_pattern_rms, temporal_sigma
from amb_harness.metrics.thesis_figures import (
    BERT_REPEATABILITY_MM, TABLE_4_1_PRECISION_DEG, TABLE_4_1_PRECISION_MM, TRACKING_ACCURACY_MM
)
from amb_harness.metrics.tracking import precision_and_accuracy
from amb_harness.runs.arm_motion import track_test_poses
from amb_harness.runs.chain import HAND_MODEL_LAYERS, run_chain
from amb_harness.runs.iso9283 import measure_arm
from amb_harness.sim import SceneOptions, SimWorld
from amb_harness.sim.kinect import axial_sigma_m
from amb_harness.sim.kinect_device import lateral_sigma_px
from amb_harness.sim.noise_targets import board_edge_columns, edge_board_world, flat_wall_world, wall_depths_m
from amb_harness.sim.rasterise import intersection_over_union, predicted_hand_mask
from amb_harness.support.behaviour_settings import THESIS_HAND_MODEL
from amb_harness.support.core import amb_core
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT, load_robot_description

DESCRIPTION = "simulated Kinect noise, hand-mask truth, determinism and joints against their models"
NOISE_DISTANCES_M = (0.6, 1.0, 2.0, 3.0)
NOISE_FRAMES = 8
LATERAL_DISTANCE_M = 1.0
LATERAL_ANGLES_DEG = (0, 45, 70)
WRIST_TURN_FRAMES = 36          # one every 5 degrees of the 180 degree turn
WRIST_TURN_SPEED_RAD_S = np.pi / 6
DETERMINISM_FRAMES = 5
SCENE = SceneOptions(distractors=("periodic", "pendulum", "random_box"), flicker=True)
THESIS_SEEDS = 3                # worlds, from the eval's seed on
THESIS_REPETITIONS = 10         # ISO 9283's, as in the thesis
FOLDER = RESULTS / "sim"


def measure(options):
    description = load_robot_description(options.robot)
    metrics = {"realism": options.realism}
    errors, lengths = [], []
    for distance in NOISE_DISTANCES_M:
        with flat_wall_world(description, distance, seed=options.seed, realism=options.realism) as world:
            measured, true = wall_depths_m(world, NOISE_FRAMES)
        sigma, mean_rms = temporal_sigma(measured, true)
        errors.append(abs(sigma / axial_sigma_m(distance) - 1))
        metrics[f"noise_sigma_mm_at_{distance:g}m"] = 1000 * sigma
        metrics[f"noise_sigma_model_mm_at_{distance:g}m"] = 1000 * axial_sigma_m(distance)
        metrics[f"fixed_pattern_rms_mm_at_{distance:g}m"] = 1000 * fixed_pattern_rms(sigma, mean_rms, NOISE_FRAMES)
        metrics[f"valid_fraction_at_{distance:g}m"] = float((measured > 0).mean())
        if np.all(measured > 0):
            lengths.append(correlation_length_px(measured))
    metrics["noise_sigma_rel_err_max"] = max(errors)
    metrics["noise_correlation_length_px"] = float(np.median(lengths)) if lengths else None
    metrics.update(_lateral_noise(description, options.seed, options.realism))
    metrics.update(_wrist_turn(description, options.seed, options.realism))
    metrics["deterministic"] = _deterministic(description, options.seed, options.realism)
    metrics.update(_against_the_thesis(str(options.robot or DEFAULT_ROBOT), description, options.seed, options.realism))
    return {"metrics": metrics, "peers": {}}


def _lateral_noise(description, seed, realism):
    metrics, errors = {}, []
    for degrees in LATERAL_ANGLES_DEG:
        with edge_board_world(description, LATERAL_DISTANCE_M, np.radians(degrees), seed=seed, realism=realism) as world:
            straying = edge_straying_px(board_edge_columns(world, NOISE_FRAMES, LATERAL_DISTANCE_M))
        model = float(lateral_sigma_px(np.radians(degrees)))
        metrics[f"lateral_sigma_px_at_{degrees}deg"] = straying
        metrics[f"lateral_sigma_model_px_at_{degrees}deg"] = model
        errors.append(abs(straying / model - 1))
    metrics["lateral_sigma_rel_err_max"] = max(errors)
    return metrics


def _wrist_turn(description, seed, realism):
    """Turns the wrist from -90 to +90 degrees; the hand-mask IoU and the joints, frame by frame."""
    pronation = description.joint_names.index("wrist_pronation")
    max_speeds = np.array([joint.max_speed_rad_s for joint in description.joints])
    ious, offset_errors, speed_ratios = [], [], []
    with SimWorld(description, seed=seed, scene=SCENE, realism=realism) as world:
        robot = world.robot_truth()
        targets = world.measured_positions()
        targets[pronation] = -np.pi / 2
        world.command(targets)
        while not world.is_settled():
            world.advance(0.1)
        targets[pronation] = np.pi / 2
        speeds = max_speeds.copy()
        speeds[pronation] = WRIST_TURN_SPEED_RAD_S
        world.command(targets, speeds)
        dt = (np.pi / WRIST_TURN_SPEED_RAD_S) / WRIST_TURN_FRAMES
        previous = world.true_positions()
        for _ in range(WRIST_TURN_FRAMES):
            world.advance(dt)
            world.capture()
            truth = world.frame_truth()
            ious.append(intersection_over_union(predicted_hand_mask(truth, robot, description.camera), truth.hand_mask))
            offset_errors.append(np.abs(truth.motors_true - truth.joints_measured - robot["homing_offsets"]).max())
            speed_ratios.append((np.abs(truth.joints_true - previous) / dt / max_speeds).max())
            previous = truth.joints_true
    return {"mask_iou_min": min(ious), "mask_iou_mean": float(np.mean(ious)),
            "encoder_offset_error_max_rad": float(max(offset_errors)),
            "joint_speed_fraction_of_limit_max": float(max(speed_ratios))}


def _deterministic(description, seed, realism):
    """Two worlds of one seed give identical frames; a world of another seed gives other ones."""
    runs = []
    for run_seed in (seed, seed, seed + 1):
        with SimWorld(description, seed=run_seed, scene=SCENE, realism=realism) as world:
            world.command(world.measured_positions() + 0.05)
            frames = []
            for _ in range(DETERMINISM_FRAMES):
                world.advance(1 / 30)
                frames.append(world.capture())
            runs.append(frames)
    same = all(np.array_equal(a.depth_mm, b.depth_mm) and np.array_equal(a.rgb, b.rgb)
               for a, b in zip(runs[0], runs[1]))
    other = all(not np.array_equal(a.depth_mm, c.depth_mm) for a, c in zip(runs[0], runs[2]))
    return bool(same and other)


def _against_the_thesis(robot_file, description, first_seed, realism):
    """The thesis's experiments with its own methods, over THESIS_SEEDS worlds: the mean figures and
    their ratios to the thesis's. A world whose chain fails before its hand model is counted by the
    layer that failed and left out of the tracking figures (ISO 9283 needs no chain)."""
    precision, accuracy, repeatability, failures = [], [], [], {}
    for seed in range(first_seed, first_seed + THESIS_SEEDS):
        folder = FOLDER / realism / f"thesis_method_{seed}"
        measured = {}

        def track(run, world, camera, folder=folder):
            if run.result["ok"]:
                tracker = amb_core.HandTracker.from_models(robot_file, str(folder), THESIS_HAND_MODEL)
                measured["poses"], _ = track_test_poses(world, tracker)

        run = run_chain(robot_file, seed, False, folder, HAND_MODEL_LAYERS, THESIS_HAND_MODEL, fresh=True,
                        score=track, realism=realism)
        repeatability.append(measure_arm(description, seed, THESIS_REPETITIONS, realism)["repeatability_mm"])
        if not run.result["ok"]:
            failures[run.result["failed_layer"]] = failures.get(run.result["failed_layer"], 0) + 1
            continue
        figures = precision_and_accuracy(measured["poses"])
        precision.append(figures["precision_mm_xyz"] + figures["precision_deg_xyz"])
        accuracy.append(figures["accuracy_mm"])
    table = np.mean(precision, axis=0) if precision else None
    thesis_table = np.array(TABLE_4_1_PRECISION_MM + TABLE_4_1_PRECISION_DEG)
    return {"thesis_method_precision_mm_deg": table.tolist() if precision else None,
            "thesis_table_4_1_ratio": (table / thesis_table).tolist() if precision else None,
            "thesis_method_accuracy_mm": float(np.mean(accuracy)) if accuracy else None,
            "thesis_accuracy_ratio": float(np.mean(accuracy)) / TRACKING_ACCURACY_MM if accuracy else None,
            "repeatability_mm": float(np.mean(repeatability)),
            "thesis_repeatability_ratio": float(np.mean(repeatability)) / BERT_REPEATABILITY_MM,
            "thesis_worlds": THESIS_SEEDS, "thesis_worlds_failed_by_layer": failures}
