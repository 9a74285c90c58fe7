"""The scenes where the Kinect's depth noise is measured, the robot at its zero pose (no homing offsets)
with no table and no distractors. It assumes, as BERT's model has it, that the camera looks along the
base's x axis at the zero pose.

- A bare wall a given distance in front of the camera, square on: the axial noise.
- A flat board with a vertical edge through the optical axis at a given distance, turned by an angle
  about that edge, and the wall BOARD_WALL_BEHIND_M further away: the lateral noise, as Nguyen et al.
  (2012) measured it, from how far the edge's pixels stray from a straight line.
"""
import mujoco
import numpy as np

from amb_harness.sim.scene import SceneOptions
from amb_harness.sim.world import SimWorld

CENTRE_PATCH = (slice(140, 340), slice(220, 420))   # 200 x 200 pixels about the principal point
EDGE_ROWS = slice(160, 320)
EDGE_SEARCH_PX = 40          # the edge is looked for this far either side of the image centre
BOARD_WALL_BEHIND_M = 1.5


def camera_position_at_zero_pose(description):
    """Where the camera body is in the base frame with every joint at zero."""
    model = mujoco.MjModel.from_xml_path(str(description.model_path))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, description.camera_body)].copy()


def flat_wall_world(description, distance_m, seed=0, realism="ideal"):
    """A SimWorld with the wall distance_m in front of the camera, square on."""
    wall_x = camera_position_at_zero_pose(description)[0] + distance_m
    return _zero_pose_world(description, SceneOptions(table=False, wall_distance_m=wall_x), seed, realism)


def edge_board_world(description, distance_m, angle_rad, seed=0, realism="ideal"):
    """A SimWorld with the board's edge distance_m in front of the camera on its optical axis, the board
    to the left of it in the image and turned by angle_rad."""
    camera = camera_position_at_zero_pose(description)
    scene = SceneOptions(table=False, wall_distance_m=camera[0] + distance_m + BOARD_WALL_BEHIND_M,
                         board=(camera[0] + distance_m, camera[1], camera[2], angle_rad))
    return _zero_pose_world(description, scene, seed, realism)


def _zero_pose_world(description, scene, seed, realism):
    zero = np.zeros(len(description.joints))
    return SimWorld(description, seed=seed, start_positions=zero, homing_offsets=zero, scene=scene, realism=realism)


def wall_depths_m(world, frames):
    """Measured depths (metres, 0: no reading) of `frames` captures over CENTRE_PATCH, one 1/30 s apart
    (frames x rows x columns), and the true depths there (rows x columns)."""
    measured = []
    for _ in range(frames):
        measured.append(world.capture().depth_mm[CENTRE_PATCH] / 1000.0)
        world.advance(1 / 30)
    return np.array(measured), world.frame_truth().depth_noise_free_m[CENTRE_PATCH].astype(np.float64)


def board_edge_columns(world, frames, distance_m):
    """Per frame (one 1/30 s apart) and row of EDGE_ROWS, the column of the board's last pixel before its
    edge in the measured depth (board_edge_of)."""
    columns = []
    for _ in range(frames):
        columns.append(board_edge_of(world.capture().depth_mm / 1000.0, distance_m))
        world.advance(1 / 30)
    return np.array(columns, dtype=np.float64)


def board_edge_of(depth_m, distance_m):
    """Per row of EDGE_ROWS of a depth image (metres, 0: no reading), the column of the board's last pixel:
    the end of the run of readings nearer than halfway to the wall, from EDGE_SEARCH_PX left of the image
    centre; a lost reading ends the run, as it ends the board in the image."""
    centre = depth_m.shape[1] // 2
    window = depth_m[EDGE_ROWS, centre - EDGE_SEARCH_PX:centre + EDGE_SEARCH_PX]
    board = (window > 0) & (window < distance_m + 0.5 * BOARD_WALL_BEHIND_M)
    return centre - EDGE_SEARCH_PX - 1 + np.argmin(board, axis=1)
