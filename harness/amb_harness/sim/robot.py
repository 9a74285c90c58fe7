"""The simulated robot as the firmware's behaviours see it: a Robot and a Camera over a SimWorld.

Time advances in simulation only: a grab moves the world on by one camera period (1/30 s) and captures;
wait_until_settled moves it on until every joint has stopped. As the EPOS robot's safety layer does before
homing (Sec. 5.1.1), a command outside the exploratory joint space raises (JointLimitError) and moves
nothing, which the C++ side reports as a refused command; every accepted command is kept, so an eval can
check that none left the limits.
"""
import numpy as np

from amb_harness.sim import JointLimitError
from amb_harness.support.robot_description import exploratory_limits


class SimRobot:
    """Robot (firmware_host/include/amb/host/robot.hpp) over a SimWorld."""

    def __init__(self, world):
        self.world = world
        self.limits = np.array([exploratory_limits(j) for j in world.description.joints])
        self.commands = []          # every accepted target vector, in order
        self.refused = 0            # commands refused, here or by the world

    def joint_count(self):
        return len(self.world.description.joints)

    def joint_name(self, joint):
        return self.world.description.joints[joint].name

    def command_positions(self, targets, speeds):
        targets = np.asarray(targets, float)
        outside = np.flatnonzero((targets < self.limits[:, 0]) | (targets > self.limits[:, 1]))
        if outside.size:
            self.refused += 1
            joint = self.world.description.joints[outside[0]]
            raise JointLimitError(f"{joint.name}: target {targets[outside[0]]:.4f} {joint.unit} is outside the "
                                  f"exploratory limits [{self.limits[outside[0], 0]:.4f}, {self.limits[outside[0], 1]:.4f}]")
        try:
            self.world.command(targets, np.asarray(speeds, float))
        except JointLimitError:
            self.refused += 1
            raise
        self.commands.append(targets)

    def read_positions(self):
        return self.world.measured_positions().tolist(), self.world.time_s

    def wait_until_settled(self, timeout_s):
        period = 1.0 / self.world.description.camera.rate_hz
        waited = 0.0
        while not self.world.is_settled():
            if waited >= timeout_s:
                return False
            self.world.advance(period)
            waited += period
        return True


class SimCamera:
    """Camera (firmware_host/include/amb/host/camera.hpp) over a SimWorld's Kinect. depth=False serves colour
    alone (depth None), without the cost of the depth noise, to behaviours that look at colour only."""

    def __init__(self, world, depth=True):
        self.world = world
        self.depth = depth
        self.camera = world.description.camera
        self.last = None            # the latest Frame

    def intrinsics(self):
        c = self.camera
        return c.fx, c.fy, c.cx, c.cy, c.width, c.height

    def grab(self):
        self.world.advance(1.0 / self.camera.rate_hz)
        self.last = self.world.capture(depth=self.depth)
        return self.last.rgb, self.last.depth_mm, self.last.time_s, self.last.index
