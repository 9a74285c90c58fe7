"""Where the identification gets the hand's pose in each simulated frame.

The project's own tracker (libcore icp/surfel, issue 4) is not available yet; until it is, the pose is the
simulator's ground truth with Kinect-like tracking noise (the precision of Table 4.1: about 1 mm and
0.1-0.2 degrees per axis), and the hand counts as tracked while at least half as much of it is in view as
at the start (from the rendered hand mask, so occlusion counts).
"""
import numpy as np

import amb_core

# Table 4.1, average precision of repeated pose measurements: x, y, z in metres, rotations in radians.
POSITION_SIGMA_M = np.array([1.14, 1.68, 0.31]) * 1e-3
ROTATION_SIGMA_RAD = np.radians([0.13, 0.10, 0.18])
VISIBLE_FRACTION = 0.5

DESCRIPTION = "ground-truth pose + Kinect-like noise (Table 4.1); the project's tracker is not ready"


class NoisyTruthHand:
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
