"""Fig. 4.10's skeleton: each revolute axis is drawn at its point nearest the previous joint; a prismatic
axis, which has a direction alone, where the chain reaches the next joint (or the hand)."""
import numpy as np

from amb_harness.drawing.kinematics import skeleton_points
from amb_harness.support.model_file import KinematicModelFile


def joint(kind, direction, point):
    return {"type": kind, "direction": list(direction), "point": list(point)}


def model(joints, hand_position):
    hand = np.eye(4)
    hand[:3, 3] = hand_position
    return KinematicModelFile(robot="test", joints=joints, T_cam_hand_reference=hand)


def test_revolute_axes_are_drawn_nearest_the_previous_joint():
    points = skeleton_points(model([joint("revolute", (1, 0, 0), (5, 0.1, 0.8)),
                                    joint("revolute", (0, 1, 0), (0.2, 7, 0.8))], (0.3, 0.3, 0.9)))
    np.testing.assert_allclose(points[0], [0.0, 0.1, 0.8])   # nearest the camera's origin
    np.testing.assert_allclose(points[1], [0.2, 0.1, 0.8])   # nearest points[0]


def test_a_prismatic_axis_is_drawn_at_the_next_joint_or_the_hand():
    rail = joint("prismatic", (0, 1, 0), (9, 9, 9))          # its point is arbitrary along the chain
    points = skeleton_points(model([rail, joint("revolute", (1, 0, 0), (5, 0.1, 0.8)), rail], (0.3, 0.3, 0.9)))
    np.testing.assert_allclose(points[0], points[1])
    np.testing.assert_allclose(points[1], [0.0, 0.1, 0.8])
    np.testing.assert_allclose(points[2], [0.3, 0.3, 0.9])
