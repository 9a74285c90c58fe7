"""Hinges placed wrongly on purpose near real ones (Sec. 6.5: ten of them, refined by Eq. 6.15), and the
errors of a hinge found against the true one."""
import math

import numpy as np

from amb_harness.support.rotations import line_angle_rad

# Offsets (metres, towards the flap side) and turns (radians) of the ten wrong hinges, in turn.
WRONG_PLACEMENTS = ((0.006, 0.0), (0.004, math.radians(4)), (0.008, math.radians(-3)), (0.005, math.radians(6)),
                    (0.010, 0.0), (0.003, math.radians(-6)), (0.007, math.radians(3)), (0.006, math.radians(-4)),
                    (0.009, math.radians(2)), (0.004, math.radians(-2)))


def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def outline_crossing(points, origin, direction):
    """The nearest edge point to where the ray origin + t direction (t > 0) first meets the closed outline."""
    best, hit = math.inf, None
    n = len(points)
    for i in range(n):
        a, b = points[i], points[(i + 1) % n]
        edge = b - a
        denominator = _cross(direction, edge)
        if abs(denominator) < 1e-15:
            continue
        t, u = _cross(a - origin, edge) / denominator, _cross(a - origin, direction) / denominator
        if 1e-9 < t < best and 0.0 <= u <= 1.0:
            best, hit = t, (i if u < 0.5 else (i + 1) % n)
    return hit


def wrong_hinge(points, true_a, true_b, flap_side_left, offset_m, turn_rad):
    """The hinge (edge points) of the line through the true hinge's middle moved offset_m towards the flap
    and turned by turn_rad, cut by the outline: None if it misses."""
    a, b = np.asarray(true_a, float), np.asarray(true_b, float)
    along = (b - a) / np.linalg.norm(b - a)
    left = np.array([-along[1], along[0]])
    middle = 0.5 * (a + b) + (offset_m if flap_side_left else -offset_m) * left
    c, s = math.cos(turn_rad), math.sin(turn_rad)
    direction = np.array([c * along[0] - s * along[1], s * along[0] + c * along[1]])
    ends = outline_crossing(points, middle, direction), outline_crossing(points, middle, -direction)
    if None in ends or ends[0] == ends[1]:
        return None
    return tuple(sorted(ends))


def hinge_errors(points, found, true_a, true_b):
    """(position error m, orientation error rad) of the found hinge (edge points) against the true line:
    the true middle's distance from the found line, and the angle between the two."""
    p, q = points[found[0]], points[found[1]]
    a, b = np.asarray(true_a, float), np.asarray(true_b, float)
    direction = (q - p) / np.linalg.norm(q - p)
    middle = 0.5 * (a + b)
    position = abs(_cross(direction, middle - p))
    true_direction = (b - a) / np.linalg.norm(b - a)
    return position, line_angle_rad(direction, true_direction)
