"""The recorded test motion of the bending arm (Sec. 6.4.4.2): its tip, under the flap at radius_m from the
ideal hinge line, turns about that line up to lift_rad and back down, after holding still for settle_s."""
import math
from dataclasses import dataclass

import numpy as np

from amb_harness.sim.box.geometry import IDEAL_HINGE, THICKNESS_M, TIP_RADIUS_M


@dataclass(frozen=True)
class BendMotion:
    radius_m: float = 0.015
    lift_rad: float = math.radians(40.0)
    settle_s: float = 0.3
    rise_s: float = 1.5
    fall_s: float = 1.5

    @property
    def duration_s(self):
        return self.settle_s + self.rise_s + self.fall_s

    def angle_rad(self, t):
        """The angle the tip has turned about the ideal line at time t (a smooth rise and fall)."""
        if t <= self.settle_s:
            return 0.0
        t -= self.settle_s
        phase = t / self.rise_s if t < self.rise_s else max(0.0, 1.0 - (t - self.rise_s) / self.fall_s)
        return self.lift_rad * 0.5 * (1.0 - math.cos(math.pi * min(phase, 1.0)))

    def tip_position(self, t):
        """The tip sphere's centre (world) at time t: under the flap's bottom face, turned about the line."""
        (ax, ay), (bx, by) = IDEAL_HINGE
        along = np.array([bx - ax, by - ay, 0.0])
        along /= np.linalg.norm(along)
        out = np.array([-along[1], along[0], 0.0])            # the flap side: left of the line
        up = np.array([0.0, 0.0, 1.0])
        centre = np.array([0.5 * (ax + bx), 0.5 * (ay + by), THICKNESS_M])
        phi = self.angle_rad(t)
        flap = math.cos(phi) * out + math.sin(phi) * up         # along the turned flap
        below = math.sin(phi) * out - math.cos(phi) * up        # away from its bottom face
        return centre + self.radius_m * flap + (THICKNESS_M + TIP_RADIUS_M) * below
