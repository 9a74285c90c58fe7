"""Layer: the hand's surfel model from the wrist turn of Sec. 4.2.3 on the simulated robot, then tracking
the hand with it through a short move of the arm; errors against the simulator's truth."""
import time

import numpy as np

from amb_harness.demo import Figure
from amb_harness.evals.hand_model import assess, sample_mesh, seen_mask
from amb_harness.figures.hand_model import draw_surfel_model
from amb_harness.hand_model_pipeline import (build_from_recording, record_arm_motion, record_wrist_turn, track_frames,
                                             tracking_errors)
from amb_harness.robot_description import load_robot_description
from amb_harness.sim import SimWorld

TITLE = "hand model"
MESH_SAMPLES = 5000
SEED = 0


def run(context):
    description = load_robot_description()
    started = time.perf_counter()
    with SimWorld(description, seed=SEED) as world:
        rect, turn = record_wrist_turn(world, description, keep_noise_free=True)
        move = record_arm_motion(world, description)
        hand = world.robot_truth()
    tracker, poses = build_from_recording(description.camera, rect, turn)

    samples = sample_mesh(hand["hand_vertices"], hand["hand_faces"], MESH_SAMPLES, np.random.default_rng(SEED))
    model = assess(tracker, turn, samples, seen_mask(samples, turn, description.camera))

    model_path = context["out"] / "hand_surfel_model.png"
    draw_surfel_model(tracker.positions, tracker.normals, tracker.colours, tracker.radii, model_path)
    context["artifacts"].append(model_path)
    move_poses = track_frames(tracker, move)
    translation, rotation = tracking_errors(move_poses, turn[0], move, tracker.positions.mean(axis=0))
    elapsed = time.perf_counter() - started
    return [
        Figure(TITLE, "wrist turn", f"{len(turn)} frames, {sum(p is None for p in poses)} lost, "
                                    f"{tracker.merges} merges"),
        Figure(TITLE, "surfels", model["surfels"]),
        Figure(TITLE, "model rms_mm (true mesh to model)", round(model["rms_mm"], 2), "mm"),
        Figure(TITLE, "model coverage (seen mesh within 3 mm)", round(100 * model["coverage"], 1), "%"),
        Figure(TITLE, "tracked arm move", f"{len(translation)} of {len(move)} frames"),
        Figure(TITLE, "tracking error (mean)", round(float(1000 * np.mean(np.linalg.norm(translation, axis=1))), 2),
               "mm"),
        Figure(TITLE, "tracking error (mean)", round(float(np.degrees(np.mean(np.linalg.norm(rotation, axis=1)))), 3),
               "degrees"),
        Figure(TITLE, "layer ran in", round(elapsed, 1), "s"),
    ]
