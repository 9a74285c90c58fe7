"""Rotation errors as every measurement reads them.

The rotation vector (axis times angle, angle in [0, pi]) of a rotation matrix goes through its unit
quaternion (scipy's Rotation), which stays accurate near 0 and near pi, where acos((trace R - 1) / 2) loses
half its digits (libcore's kinematics/screw.cpp makes the same choice). The angle between two lines is
atan2(|u x v|, |u . v|), for the same reason near 0.
"""
import numpy as np
from scipy.spatial.transform import Rotation


def rotation_vector(rotation):
    """Axis times angle (radians) of a 3x3 rotation matrix."""
    return Rotation.from_matrix(np.asarray(rotation, float)).as_rotvec()


def rotation_angle_deg(rotation):
    """The angle of a 3x3 rotation matrix, in degrees."""
    return float(np.degrees(np.linalg.norm(rotation_vector(rotation))))


def line_angle_rad(u, v):
    """The angle between two lines of directions u and v (either sign), in [0, pi/2]."""
    u, v = np.asarray(u, float), np.asarray(v, float)
    cross = np.cross(u, v) if u.size == 3 else u[0] * v[1] - u[1] * v[0]
    return float(np.arctan2(np.linalg.norm(cross), abs(float(np.dot(u, v)))))
