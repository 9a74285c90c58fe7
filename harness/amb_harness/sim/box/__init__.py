"""The flat-pack box scene of Ch. 6 (Fig. 6.1) in MuJoCo: boxes of rigid faces joined by hinges, a suction
gripper that holds them, a pusher with a noisy force sensor that bends them, and two calibrated cameras."""
from amb_harness.sim.box.bend_motion import BendMotion
from amb_harness.sim.box.designs import BoxDesign, Line, box_a, box_b, designs, random_box
from amb_harness.sim.box.world import KINECT_COLOUR, BoxWorld

__all__ = ["BoxDesign", "BoxWorld", "KINECT_COLOUR", "Line", "BendMotion", "box_a", "box_b", "designs", "random_box"]
