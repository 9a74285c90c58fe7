"""Where the identification gets the hand's pose in each simulated frame. Two sources, by name (SOURCES):

"tracker": the project's own tracker, firmware_host's HandTracker (through amb_core), as onboard (Sec.
  4.2.3.3). The hand model is built first by the wrist turn of Sec. 4.2.3 (hand_model_pipeline: the wrist
  turns to +90 and -90 degrees and back, the model merged every phi_model); from then on every frame is
  tracked from the last pose. The hand's 2D box for the first frame comes from the simulator's hand mask,
  standing in for the wave detector's box (amb eval wave measures that step). The tracker's hand frame is its
  own (the first view's centroid with that camera's axes), so the evaluation needs where it sits on the
  simulated hand: T_hand_tracked, from the truth of the first frame, used only to compare with the truth.
  What the hand's box holds that the wrist joint does not turn (the UR5's wrist 2 housing) shows itself
  staying where it was seen while the wrist turns, and goes at the end of the turn (build_from_recording).
  The hand's box also holds the part of the wrist that the wrist joint turns (BERT's wrist cover): it enters
  the model and, left there, stays behind when a joint between it and the hand turns (BERT's wrist flexion
  and deviation), holding the tracked turn short of the true one. So, beyond the thesis, those joints
  then turn each way, LEFT_BEHIND_ROUNDS times, every frame counting per surfel whether it stayed where it
  was or followed the hand, and the surfels shown staying leave the model
  (hand_model_pipeline.remove_what_stays_behind); what is left of the wrist, hidden just behind its visible
  surface, stops pulling once ICP's finer gate applies (the tracker's fine_max_distance_m).
"truth": the simulator's pose of the hand with Kinect-like tracking noise (the precision of Table 4.1: about
  1 mm and 0.1-0.2 degrees per axis); the hand counts as tracked while at least half as much of it is in
  view as at the start (from the rendered hand mask, so occlusion counts).
"""
import numpy as np

import amb_core
from amb_harness.hand_model_pipeline import build_from_recording, record_wrist_turn, remove_what_stays_behind

# Table 4.1, average precision of repeated pose measurements: x, y, z in metres, rotations in radians.
POSITION_SIGMA_M = np.array([1.14, 1.68, 0.31]) * 1e-3
ROTATION_SIGMA_RAD = np.radians([0.13, 0.10, 0.18])
VISIBLE_FRACTION = 0.5
LEFT_BEHIND_ROUNDS = 2


class HandModelFailed(RuntimeError):
    """The hand model could not be built: the tracker lost the hand during the wrist turn."""


class TrackedHand:
    DESCRIPTION = "the project's HandTracker (ICP on the surfel model built by the wrist turn, Sec. 4.2.3)"

    def __init__(self, world, seed):
        """Builds the hand model on world's robot (the wrist turns and comes back to where it was); the
        tracker is deterministic, so seed is unused."""
        del seed
        self.world = world
        self.converged = False
        rect, frames = record_wrist_turn(world, world.description)
        self.tracker, poses = build_from_recording(world.description.camera, rect, frames)
        lost = sum(pose is None for pose in poses)
        if lost:
            raise HandModelFailed(f"the tracker lost the hand in {lost} of the wrist turn's {len(frames)} frames")
        # Each round tracks the distal joints' turns better than the one before, with less left behind.
        self.surfels_left_behind = 0
        for _ in range(LEFT_BEHIND_ROUNDS):
            turns, lost, removed = remove_what_stays_behind(world, world.description, self.tracker)
            if lost:
                raise HandModelFailed(f"the tracker lost the hand in {lost} of the distal joints' {turns} frames")
            self.surfels_left_behind += removed
        # The tracked hand frame in the simulated hand body's frame (the model's frame is the first frame's
        # camera frame).
        self.T_hand_tracked = np.linalg.inv(frames[0].T_cam_hand) @ self.tracker.T_model_hand

    def observe(self):
        """The hand's pose in the current frame (4x4, the tracker's hand frame), or None when it is lost;
        converged then says whether the alignment converged."""
        frame = self.world.capture()
        tracked = self.tracker.track(frame.depth_mm, frame.rgb, frame.time)
        self.converged = tracked and self.tracker.last_alignment["converged"]
        return self.tracker.T_cam_hand if tracked else None


class NoisyTruthHand:
    DESCRIPTION = "ground-truth pose + Kinect-like noise (Table 4.1)"
    T_hand_tracked = np.eye(4)  # its poses are the simulated hand body's
    converged = True            # every pose it gives is one to measure with

    def __init__(self, world, seed):
        self.world = world
        self.rng = np.random.default_rng(seed)
        self.reference_pixels = None

    def observe(self):
        """The hand's pose in the current frame (4x4), or None when it counts as not tracked."""
        truth = self.world.frame_truth()
        pixels = int(truth.hand_mask.sum())
        if self.reference_pixels is None:
            self.reference_pixels = pixels
        if pixels == 0 or pixels < VISIBLE_FRACTION * self.reference_pixels:
            return None
        rotation_vector = self.rng.normal(scale=ROTATION_SIGMA_RAD)
        angle = np.linalg.norm(rotation_vector)
        turn = amb_core.screw_to_transform(rotation_vector / angle, np.zeros(3), angle, 0.0) if angle > 0 else np.eye(4)
        pose = truth.T_cam_hand.copy()
        pose[:3, :3] = turn[:3, :3] @ pose[:3, :3]
        pose[:3, 3] += self.rng.normal(scale=POSITION_SIGMA_M)
        return pose


SOURCES = {"tracker": TrackedHand, "truth": NoisyTruthHand}
