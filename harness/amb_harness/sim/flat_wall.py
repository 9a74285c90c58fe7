"""The scene where the Kinect's depth noise is measured: the robot at its zero pose, looking straight
ahead at a bare wall (no table, no distractors) a given distance in front of the camera. It assumes,
as BERT's model has it, that the camera looks along the base's x axis at the zero pose."""
import mujoco
import numpy as np

from amb_harness.sim.scene import SceneOptions
from amb_harness.sim.world import SimWorld

CENTRE_PATCH = (slice(140, 340), slice(220, 420))   # 200 x 200 pixels about the principal point


def camera_position_at_zero_pose(description):
    """Where the camera body is in the base frame with every joint at zero."""
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, description.camera_body)].copy()


def flat_wall_world(description, distance_m, seed=0, realism="ideal"):
    """A SimWorld at the zero pose (no homing offsets) with the wall distance_m in front of the camera;
    the camera then looks along the base's x axis, square on to the wall."""
    zero = np.zeros(len(description.joints))
    wall_x = camera_position_at_zero_pose(description)[0] + distance_m
    return SimWorld(description, seed=seed, start_positions=zero, homing_offsets=zero,
                    scene=SceneOptions(table=False, wall_distance_m=wall_x), realism=realism)


def wall_depths_m(world, frames):
    """Measured depths (metres, 0: no reading) of `frames` captures over CENTRE_PATCH, one 1/30 s apart
    (frames x rows x columns), and the true depths there (rows x columns)."""
    measured = []
    for _ in range(frames):
        measured.append(world.capture().depth_mm[CENTRE_PATCH] / 1000.0)
        world.advance(1 / 30)
    return np.array(measured), world.frame_truth().depth_noise_free_m[CENTRE_PATCH].astype(np.float64)
