"""The simulated world: a BERT-like robot (or any robot description) with a Kinect, in a room with a table,
a wall and optional distractors, rendered offscreen by MuJoCo, with the ground truth of every frame."""
from amb_harness.sim.frame import Frame, FrameTruth
from amb_harness.sim.joint_profiles import JointLimitError
from amb_harness.sim.scene import DISTRACTORS, SceneOptions
from amb_harness.sim.world import SimWorld

__all__ = ["DISTRACTORS", "Frame", "FrameTruth", "JointLimitError", "SceneOptions", "SimWorld"]
