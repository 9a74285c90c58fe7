"""BoxWorld: the box scene simulated (scene.py), with its two cameras and the pusher's force sensor.

The box is laid flat on the table by setting its pose (the holding arm's moves between tests are not
simulated); hold() welds one face where it is, as the suction gripper does; play() steps the physics while
the pusher follows the test motion, reading the force sensor at 100 Hz with noise and rendering the front
camera at frame_rate_hz. Everything random (noise, placement errors) comes from `seed`. Truth: every face's
pose, and the fold angle at any real hinge.
"""
import math

import mujoco
import numpy as np

from amb_harness.sim.box.bend_motion import BendMotion
from amb_harness.sim.box.geometry import TOP_CAMERA_HEIGHT_M, body_name, build_box_scene
from amb_harness.sim.kinect import KinectNoise
from amb_harness.sim.kinect_device import draw_kinect_device
from amb_harness.sim.render import OffscreenCamera, render_margin_px
from amb_harness.support.realism import check_realism
from amb_harness.support.robot_description import CameraSpec

# The Kinect's colour camera, for both cameras of the scene.
KINECT_COLOUR = CameraSpec(width=640, height=480, fx=525.0, fy=525.0, cx=319.5, cy=239.5, rate_hz=30.0,
                           depth_min_m=0.4, depth_max_m=4.0, projector_baseline_m=0.075)
FORCE_RATE_HZ = 100.0
FORCE_NOISE_N = 1.0          # per axis, white: the thesis calls the effort "very noisy"
# Our camera frame (x right, y down, z forward) in MuJoCo's (x right, y up, looking along -z).
_MUJOCO_FROM_CAMERA = np.diag([1.0, -1.0, -1.0, 1.0])


def _pose(rotation, position):
    T = np.eye(4)
    T[:3, :3] = np.asarray(rotation).reshape(3, 3)
    T[:3, 3] = position
    return T


class BoxWorld:
    def __init__(self, design, seed=0, camera=KINECT_COLOUR, realism="ideal"):
        """realism: a level of support/realism.py (`real` adds a real Kinect's depth errors and its colour's
        misregistration)."""
        self.design, self.camera = design, camera
        self.realism = check_realism(realism)
        # Spawned seeds depend on their index only: the fourth, the device's, leaves the first three as they were.
        force_seed, colour_seed, depth_seed, device_seed = np.random.SeedSequence(seed).spawn(4)
        self._force_rng = np.random.default_rng(force_seed)
        self.kinect_device = draw_kinect_device(camera, np.random.default_rng(device_seed)) if realism == "real" else None
        colour_offset = self.kinect_device.colour_offset_px if self.kinect_device is not None else (0, 0)
        self.model, self.tree = build_box_scene(design, camera, render_margin_px(colour_offset))
        self.data = mujoco.MjData(self.model)
        self._noise = KinectNoise(camera, np.random.default_rng(depth_seed), np.random.default_rng(colour_seed),
                                  self.kinect_device)
        self._cameras = {name: OffscreenCamera(self.model, name, camera.width, camera.height, colour_offset)
                         for name in ("front", "top")}
        self._rgb = np.empty((camera.height, camera.width, 3), np.uint8)
        self._depth = np.empty((camera.height, camera.width), np.float32)
        self._bodies = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, body_name(f)) for f in range(len(self.tree.faces))]
        self._holds = [mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_EQUALITY, f"hold{f}") for f in range(len(self.tree.faces))]
        self._root_qpos = self.model.jnt_qposadr[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_JOINT, "box")]
        self._pusher = self.model.body_mocapid[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, "pusher")]
        self._force = self.model.sensor_adr[mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SENSOR, "tip_force")]
        self.time_s = 0.0

    # -- the box -----------------------------------------------------------------------------------
    def lay_flat(self, x, y, yaw_rad):
        """Puts the box flat on the table, its design frame at (x, y) turned by yaw, every hinge at 0, at rest."""
        self.release()
        self.data.qpos[:] = self.model.qpos0
        self.data.qvel[:] = 0.0
        self.data.qpos[self._root_qpos:self._root_qpos + 3] = [x, y, 0.0]
        self.data.qpos[self._root_qpos + 3:self._root_qpos + 7] = [math.cos(yaw_rad / 2), 0.0, 0.0, math.sin(yaw_rad / 2)]
        self.park_pusher()
        mujoco.mj_forward(self.model, self.data)

    def hold(self, face):
        """The suction gripper takes face where it is now (a weld to the world)."""
        self.release()
        body = self._bodies[face]
        # The weld keeps the world's pose in the face's frame: position -R^T p, orientation conj(q).
        R = self.data.xmat[body].reshape(3, 3)
        relpos = -R.T @ self.data.xpos[body]
        relquat = self.data.xquat[body] * np.array([1.0, -1.0, -1.0, -1.0])
        eq = self._holds[face]
        self.model.eq_data[eq, :3] = 0.0
        self.model.eq_data[eq, 3:6] = relpos
        self.model.eq_data[eq, 6:10] = relquat
        self.model.eq_data[eq, 10] = 1.0
        self.data.eq_active[eq] = 1

    def release(self):
        self.data.eq_active[:] = 0

    def face_pose(self, face):
        """T_world_face (4x4); a face's frame is the design frame while the box lies flat."""
        body = self._bodies[face]
        return _pose(self.data.xmat[body], self.data.xpos[body])

    def fold_angle_rad(self, fixed_face, turning_face, axis_world):
        """How far turning_face has turned from fixed_face about axis_world (right-handed)."""
        a, b = self.face_pose(fixed_face)[:3, 2], self.face_pose(turning_face)[:3, 2]
        axis = np.asarray(axis_world, float) / np.linalg.norm(axis_world)
        return math.atan2(float(np.dot(np.cross(a, b), axis)), float(np.dot(a, b)))

    # -- the pusher and time -----------------------------------------------------------------------
    def park_pusher(self):
        self.data.mocap_pos[self._pusher] = [0.2, 0.0, -0.2]

    def play(self, motion: BendMotion, on_force, on_frame, frame_rate_hz=15.0):
        """Steps the physics through the test motion. on_force(t, force) gets the sensor at 100 Hz (noisy,
        newtons, 3-vector) and returns True to stop the motion; on_frame(t, rgb) gets the front camera."""
        steps = int(round(motion.duration_s / self.model.opt.timestep))
        force_every = int(round(1.0 / (FORCE_RATE_HZ * self.model.opt.timestep)))
        frame_every = int(round(1.0 / (frame_rate_hz * self.model.opt.timestep)))
        start = self.time_s
        self.data.mocap_pos[self._pusher] = motion.tip_position(0.0)
        mujoco.mj_forward(self.model, self.data)
        for step in range(steps + 1):
            t = step * self.model.opt.timestep
            self.data.mocap_pos[self._pusher] = motion.tip_position(t)
            mujoco.mj_step(self.model, self.data)
            self.time_s = start + t
            if step % force_every == 0:
                force = self.data.sensordata[self._force:self._force + 3] + self._force_rng.normal(0.0, FORCE_NOISE_N, 3)
                if on_force(t, force):
                    break
            if step % frame_every == 0:
                on_frame(t, self.render("front"))
        self.park_pusher()

    # -- the cameras ---------------------------------------------------------------------------------
    def render(self, camera):
        """The colour image of "front" or "top" with the camera's noise (uint8 RGB)."""
        self._cameras[camera].render(self.data, self._rgb, self._depth)
        return self._noise.colour(self._rgb, self.time_s)

    def T_world_camera(self, camera):
        """The camera's frame (x right, y down, z forward) in the world."""
        cam = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        return _pose(self.data.cam_xmat[cam], self.data.cam_xpos[cam]) @ _MUJOCO_FROM_CAMERA

    @property
    def top_view_height_m(self):
        return TOP_CAMERA_HEIGHT_M

    def intrinsics(self):
        c = self.camera
        return (c.fx, c.fy, c.cx, c.cy, c.width, c.height)

    def close(self):
        for camera in self._cameras.values():
            camera.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
