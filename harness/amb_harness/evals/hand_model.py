"""amb eval hand-model: the surfel model of the hand against the true hand mesh (Sec. 4.2.3, Sec. 4.3.3).

The simulated robot turns its wrist through 180 degrees in front of the Kinect (noise model on), a frame
about every degree; the model is built by tracking each frame and merging every phi_model. As in
Sec. 4.3.3 (where MeshLab sampled a 3dMD scan), points are sampled on the true hand mesh and their
distances to the model are measured; the distance to the model is the distance to the nearest surfel's
disc. Only mesh points that some frame saw (inside the image, in front of nothing nearer) are measured:
the rest of the mesh (its inside, the wrist's cut) no view could have modelled. `coverage` is the
fraction of those seen points within 3 mm of the model.

The model is written to build/results/hand_model.ply (binary PLY, readable by MeshLab and the rest).
metrics: rms_mm (goal <= 2.0, the thesis 4 mm), surfels, build_s (simulated time of the turn), coverage,
tracking drift at the end of the turn; the same for the thesis's own method (additions off) and for the
confirmation-count removal of unconfirmed surfels; rms_mm for erosion radii 0-2 px; and the phi_model x
d_max study of Fig. 4.7, rms_mm per cell (the recording replayed through each setting).
"""
import time

import numpy as np

from amb_harness.hand_model_pipeline import THESIS_METHOD, build_from_recording, record_wrist_turn, rotation_angle_deg
from amb_harness.metrics.surfel_model import MESH_SAMPLES, model_against_mesh, sample_mesh, seen_mask
from amb_harness.paths import BUILD
from amb_harness.robot_description import load_robot_description

DESCRIPTION = "hand surfel model: RMS distance from the true hand mesh (Sec. 4.3.3), the phi_model x d_max study"

MODEL_FILE = BUILD / "results" / "hand_model.ply"
PHI_MODEL_DEG = (1.0, 5.0, 10.0)
D_MAX_M = (0.005, 0.01, 0.02)
CONFIRMING = dict(confirm_count=2, confirm_merges=3)
EROSION_RADII_PX = (0, 1, 2)


def assess(tracker, frames, samples_hand, seen):
    """rms_mm and coverage of a built model, and the tracking error at the last frame."""
    T_hand_model = np.linalg.inv(frames[0].T_cam_hand)  # the model frame is the first frame's camera frame
    truth = frames[-1].T_cam_hand @ T_hand_model
    return {**model_against_mesh(tracker.positions, tracker.normals, tracker.radii, T_hand_model, samples_hand[seen]),
            "surfels": int(tracker.surfels), "merges": tracker.merges,
            "drift_mm": float(1000 * np.linalg.norm(truth[:3, 3] - tracker.T_cam_model[:3, 3])),
            "drift_deg": rotation_angle_deg(truth[:3, :3].T @ tracker.T_cam_model[:3, :3])}


def measure(options):
    from amb_harness.sim import SimWorld
    description = load_robot_description(options.robot)
    camera = description.camera
    with SimWorld(description, seed=options.seed) as world:
        rect, frames = record_wrist_turn(world, description, keep_noise_free=True)
        hand = world.robot_truth()
    rng = np.random.default_rng(options.seed)
    samples = sample_mesh(hand["hand_vertices"], hand["hand_faces"], MESH_SAMPLES, rng)
    seen = seen_mask(samples, [(f.T_cam_hand, f.depth_noise_free_m) for f in frames[::3]], camera)

    started = time.perf_counter()
    tracker, poses = build_from_recording(camera, rect, frames)
    build_wall_s = time.perf_counter() - started
    result = assess(tracker, frames, samples, seen)
    lost = sum(pose is None for pose in poses)
    import amb_core  # after the build, which measurement.run brings up to date
    MODEL_FILE.parent.mkdir(parents=True, exist_ok=True)
    amb_core.write_surfel_ply(str(MODEL_FILE), tracker.positions, tracker.normals, tracker.radii, tracker.colours,
                              tracker.confirmations)

    def rms_with(**options):
        return assess(build_from_recording(camera, rect, frames, **options)[0], frames, samples, seen)

    thesis = rms_with(**THESIS_METHOD)
    confirming = rms_with(**CONFIRMING)
    erosion = {f"erosion_{radius}px": rms_with(erosion_radius_px=radius, normal_smoothing_px=radius + 1)["rms_mm"]
               for radius in EROSION_RADII_PX}
    study = {f"phi{phi:g}_dmax{1000 * d_max:g}mm": rms_with(phi_model_deg=phi, d_max_m=d_max)["rms_mm"]
             for phi in PHI_MODEL_DEG for d_max in D_MAX_M}

    metrics = {
        "rms_mm": result["rms_mm"],
        "surfels": result["surfels"],
        "build_s": float(frames[-1].time_s - frames[0].time_s),
        "coverage": result["coverage"],
        "merges": result["merges"],
        "frames": len(frames),
        "lost_frames": lost,
        "drift_mm": result["drift_mm"],
        "drift_deg": result["drift_deg"],
        "seen_mesh_samples": int(seen.sum()),
        "processing_s": build_wall_s,
        "model_file": str(MODEL_FILE),
        "options": tracker.options,
        "thesis_method": thesis,
        "with_unconfirmed_removed": confirming,
        "erosion_rms_mm": erosion,
        "phi_model_x_d_max_rms_mm": study,
    }
    return {"metrics": metrics, "peers": {}}
