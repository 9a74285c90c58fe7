"""Joints that move like Maxon EPOS controllers in profile position mode, computed exactly.

A command gives each joint a target and a profile speed; the controller's demand then follows the
time-optimal trapezoidal (or triangular) profile from its current demand position and velocity to the
target, accelerating at the joint's acceleration limit and never faster than the profile speed. The
joint itself follows the demand through a first-order lag of time constant LAG_S (the settling of the
position loop). A lag is a weighted average of the demand's past, so the joint is never faster than the
demand and never leaves the range the demand covers. Everything is closed form: a joint's angle at any
time is exact, whatever steps the caller advances by.

Angles are the controller's, i.e. the encoder's frame. JointProfiles drives all the joints of a robot
and refuses, as a whole, a command whose target is outside a joint's limits, as the EPOS's software
position limits do. Checking targets is enough: a time-optimal profile brakes just in time, so the point
where it could stop never passes its target, and a new profile started anywhere on an old one stays
between where the old one could stop and the new target. The true angle is the encoder angle plus the
hidden power-on offset, so before homing the true joint may pass its limits by up to that offset: which
is why behaviours keep to the exploratory joint space of Sec. 5.1.1 until then.
"""
import math
from dataclasses import dataclass

import numpy as np

LAG_S = 0.02


class JointLimitError(ValueError):
    """A command that would take a joint outside its limits; it was refused and nothing moved."""


@dataclass(frozen=True)
class _Segment:
    """A stretch of constant demand acceleration from time `start` until the next segment's: demand
    p(s) = p + v s + a s^2 / 2, s the time since start; y is the joint's (lagged) angle at start."""
    start: float
    p: float
    v: float
    a: float
    y: float

    def demand(self, s):
        return self.p + self.v * s + 0.5 * self.a * s * s

    def demand_velocity(self, s):
        return self.v + self.a * s

    def actual(self, s):
        """Exact solution of tau y' = p - y: the particular solution for a quadratic demand is
        p - tau p' + tau^2 p'', plus the decaying difference at the start of the segment."""
        particular_start = self.p - LAG_S * self.v + LAG_S * LAG_S * self.a
        particular = self.demand(s) - LAG_S * self.demand_velocity(s) + LAG_S * LAG_S * self.a
        return particular + (self.y - particular_start) * math.exp(-s / LAG_S)


def trapezoid(position, velocity, target, speed, acceleration):
    """The time-optimal move from (position, velocity) to rest at target with |v| <= speed (once reached)
    and |a| <= acceleration, as a list of (duration, acceleration) stretches."""
    distance = target - position
    stopping = velocity * abs(velocity) / (2 * acceleration)
    if distance == stopping:
        return [(abs(velocity) / acceleration, -math.copysign(acceleration, velocity))] if velocity else []
    sign = 1.0 if distance > stopping else -1.0
    distance, velocity = sign * distance, sign * velocity   # now the move is towards +
    stretches = []
    if velocity > speed:                                    # the speed was lowered: slow down first
        stretches.append(((velocity - speed) / acceleration, -acceleration))
        distance -= (velocity * velocity - speed * speed) / (2 * acceleration)
        velocity = speed
    # Accelerate from velocity to peak, then brake to rest: (2 peak^2 - velocity^2) / (2 a) = distance.
    peak = math.sqrt((2 * acceleration * distance + velocity * velocity) / 2)
    if peak <= speed:
        stretches += [((peak - velocity) / acceleration, acceleration), (peak / acceleration, -acceleration)]
    else:
        cruise = (distance - (2 * speed * speed - velocity * velocity) / (2 * acceleration)) / speed
        stretches += [((speed - velocity) / acceleration, acceleration), (cruise, 0.0),
                      (speed / acceleration, -acceleration)]
    return [(duration, sign * a) for duration, a in stretches if duration > 0]


class ProfileAxis:
    """One joint under profile position control, in the controller's (encoder) frame."""

    def __init__(self, position, time=0.0):
        self._segments = [_Segment(time, position, 0.0, 0.0, position)]
        self.target = position

    def plan(self, time, target, speed, acceleration):
        """The segments of a move to target starting at time, without adopting them."""
        segment = self._segment_at(time)
        s = time - segment.start
        p, v, y = segment.demand(s), segment.demand_velocity(s), segment.actual(s)
        segments = []
        for duration, a in trapezoid(p, v, target, speed, acceleration):
            segments.append(_Segment(time, p, v, a, y))
            p, v, y = segments[-1].demand(duration), v + a * duration, segments[-1].actual(duration)
            time += duration
        segments.append(_Segment(time, target, 0.0, 0.0, y))
        return segments

    def adopt(self, segments):
        self._segments = segments
        self.target = segments[-1].p

    def sample(self, time):
        """(demand, actual angle) at time (not before the last command)."""
        segment = self._segment_at(time)
        s = time - segment.start
        return segment.demand(s), segment.actual(s)

    def finished(self, time):
        return time >= self._segments[-1].start

    def _segment_at(self, time):
        for segment in reversed(self._segments):
            if time >= segment.start:
                return segment
        raise ValueError(f"time {time} s is before the current move started ({self._segments[0].start} s)")


class JointProfiles:
    """The joints of a robot (JointSpec, in order) under profile position control.

    true_positions: true angles at `time`, the joints at rest; offsets: the power-on offsets, so that
    the encoders read true - offset.
    """

    def __init__(self, joints, true_positions, offsets, time=0.0):
        self.joints = list(joints)
        self.offsets = np.asarray(offsets, dtype=np.float64)
        self._axes = [ProfileAxis(float(true - offset), time) for true, offset in zip(true_positions, self.offsets)]

    def command(self, time, targets, speeds=None):
        """Moves every joint towards targets (encoder frame) at the given profile speeds (None: each
        joint's maximum). Refuses the whole command, moving nothing, when any joint would leave its limits."""
        targets = self._per_joint(targets, "targets_rad")
        speeds = [joint.max_speed_rad_s for joint in self.joints] if speeds is None \
            else self._per_joint(speeds, "max_speeds_rad_s")
        plans = []
        for joint, axis, target, speed, offset in zip(self.joints, self._axes, targets, speeds, self.offsets):
            if not 0 < speed <= joint.max_speed_rad_s:
                raise ValueError(f"{joint.name}: profile speed {speed} {joint.unit}/s must be in (0, "
                                 f"{joint.max_speed_rad_s}] (max_speed_rad_s)")
            if not joint.lower_rad <= target <= joint.upper_rad:
                raise JointLimitError(f"{joint.name}: target {target:.6g} {joint.unit} is outside the joint limits "
                                      f"[{joint.lower_rad}, {joint.upper_rad}]")
            # The hardware's range is in the true frame: before homing, a target inside the limits may
            # still drive the joint into its end stop by the hidden offset (Sec. 5.1.1).
            if not joint.lower_rad <= target + offset <= joint.upper_rad:
                raise JointLimitError(f"{joint.name}: target {target:.6g} {joint.unit} would drive the joint to "
                                      f"{target + offset:.6g} {joint.unit}, past its end stop; before homing, keep "
                                      f"targets inside the exploratory joint space")
            plans.append(axis.plan(time, target, speed, joint.max_accel_rad_s2))
        for axis, plan in zip(self._axes, plans):
            axis.adopt(plan)

    def measured(self, time):
        """What the encoders read: the joints' angles in the encoder frame."""
        return np.array([axis.sample(time)[1] for axis in self._axes])

    def true(self, time):
        return self.measured(time) + self.offsets

    def targets(self):
        return np.array([axis.target for axis in self._axes])

    def settled(self, time):
        """Every profile finished and every joint within one encoder count of its target."""
        return all(axis.finished(time) and abs(axis.sample(time)[1] - axis.target) <= joint.encoder_count_rad
                   for joint, axis in zip(self.joints, self._axes))

    def _per_joint(self, values, what):
        values = np.asarray(values, dtype=np.float64)
        if values.shape != (len(self.joints),):
            raise ValueError(f"{what}: expected {len(self.joints)} values (one per joint), got shape {values.shape}")
        if not np.all(np.isfinite(values)):
            raise ValueError(f"{what}: every value must be finite, got {values.tolist()}")
        return values
