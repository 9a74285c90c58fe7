"""The simulated robot's true joint axes, as the camera sees them, at any joint angles (MuJoCo's model)."""
import mujoco
import numpy as np

from amb_harness.support.robot_description import _is_ancestor


def true_axes_in_camera(world, true_angles):
    """For each joint (robot order): (unit direction, point) in the camera frame at those true angles, with
    the direction the camera sees the hand turn about as the joint's reading grows. A joint that moves the
    camera (between the camera and the root) turns the hand the other way in the camera's view."""
    model, description = world.model, world.description
    data = mujoco.MjData(model)
    joint_ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j.name) for j in description.joints]
    for joint_id, angle in zip(joint_ids, true_angles):
        data.qpos[model.jnt_qposadr[joint_id]] = angle
    mujoco.mj_kinematics(model, data)
    camera = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, description.camera_body)
    hand = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, description.hand_body)
    R_world_cam, t_world_cam = data.xmat[camera].reshape(3, 3), data.xpos[camera]
    axes = []
    for joint_id in joint_ids:
        direction = R_world_cam.T @ data.xaxis[joint_id]
        point = R_world_cam.T @ (data.xanchor[joint_id] - t_world_cam)
        moves_camera = _is_ancestor(model, model.jnt_bodyid[joint_id], camera) and not _is_ancestor(
            model, model.jnt_bodyid[joint_id], hand)
        axes.append((-direction if moves_camera else direction, point))
    return axes


def line_distance(point, line_point, line_direction):
    offset = np.asarray(point) - line_point
    return float(np.linalg.norm(offset - (offset @ line_direction) * line_direction))
