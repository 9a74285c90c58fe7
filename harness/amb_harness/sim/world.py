"""SimWorld: the simulated robot with its Kinect in a room, with the ground truth of everything.

The robot's joints follow EPOS-like position profiles (joint_profiles.py) and are read by incremental
encoders whose power-on zero is off by a hidden offset: reading = true angle - offset, exactly. The
world is kinematic: advance(dt) moves time on and every joint, distractor and light is where its closed
form puts it. capture() renders the Kinect's view at the current time and adds its noise (kinect.py);
frame_truth() gives the hand's pose and mask and the joint angles at the current time.

Everything random (offsets, noise, distractors) is drawn from `seed`: the same seed and the same calls
give the same frames bit for bit. Call close() (or use `with`) to free the renderer.

The truth is for scoring only: every call that reads it (true_positions, render_noise_free, frame_truth,
truth_at, robot_truth) counts in truth_reads, so an eval can show that a run of the robot's behaviours
read none of it.
"""
import math
import numbers

import mujoco
import numpy as np

from amb_harness.sim.arm_errors import PATH_SAMPLE_S, ArmErrors, load_arm_error_parameters
from amb_harness.sim.distractors import Distractors
from amb_harness.sim.environment import FLOOR_Z_M, TABLE_TOP_Z_M
from amb_harness.sim.frame import Frame, FrameTruth
from amb_harness.sim.hand_mesh import hand_mesh_from_model
from amb_harness.sim.joint_profiles import JointProfiles
from amb_harness.sim.kinect import KinectNoise
from amb_harness.sim.kinect_device import draw_kinect_device
from amb_harness.sim.model import build_model
from amb_harness.sim.render import OffscreenCamera, render_margin_px
from amb_harness.sim.scene import SceneOptions
from amb_harness.support.realism import check_realism


class SimWorld:
    def __init__(self, description, seed=0, scene=None, homing_offsets=None, start_positions=None, realism="ideal"):
        """realism: a level of support/realism.py (`real` adds a real Kinect's and a geared arm's errors).
        homing_offsets: the hidden power-on offsets (rad, one per joint, each within the joint's
        homing_uncertainty_rad); None draws them uniformly within +-homing_uncertainty_rad from seed.
        start_positions: true joint angles at t = 0, the joints at rest; None is the description's start pose."""
        self.description = description
        self.scene = scene if scene is not None else SceneOptions()
        self.realism = check_realism(realism)
        # Spawned seeds depend on their index only: the fifth, the device's, leaves the first four as they were.
        offsets_seed, depth_seed, colour_seed, distractor_seed, device_seed = np.random.SeedSequence(seed).spawn(5)
        offsets = self._homing_offsets(homing_offsets, np.random.default_rng(offsets_seed))
        start = self._start_positions(start_positions)
        self.time_s = 0.0
        self._profiles = JointProfiles(description.joints, start, offsets)
        self._distractors = Distractors(self.scene, np.random.default_rng(distractor_seed), TABLE_TOP_Z_M, FLOOR_Z_M)
        camera = description.camera
        self.kinect_device = (draw_kinect_device(camera, np.random.default_rng(device_seed))
                              if self.realism == "real" else None)
        colour_offset = self.kinect_device.colour_offset_px if self.kinect_device is not None else (0, 0)
        self.model, camera_name = build_model(description, self.scene, self._distractors, render_margin_px(colour_offset))
        self._distractors.bind(self.model)
        self.data = mujoco.MjData(self.model)
        self._qpos_addresses = [self.model.jnt_qposadr[self._id(mujoco.mjtObj.mjOBJ_JOINT, joint.name)]
                                for joint in description.joints]
        self._hand_body = self._id(mujoco.mjtObj.mjOBJ_BODY, description.hand_body)
        self._camera_body = self._id(mujoco.mjtObj.mjOBJ_BODY, description.camera_body)
        self._hand_geoms = np.flatnonzero(self.model.geom_bodyid == self._hand_body)
        self._camera = OffscreenCamera(self.model, camera_name, camera.width, camera.height, colour_offset)
        self._noise = KinectNoise(camera, np.random.default_rng(depth_seed), np.random.default_rng(colour_seed),
                                  self.kinect_device)
        self._rgb_noise_free = np.empty((camera.height, camera.width, 3), np.uint8)
        self._depth_noise_free = np.empty((camera.height, camera.width), np.float32)
        self._posed_time = self._rendered_time = None
        self._frame_index = 0
        self._arm = self._arm_errors(description) if self.realism == "real" else None
        self._offsets_at_capture = {}    # capture time -> each link's angle less its motor's (the arm's errors)
        self.truth_reads = 0

    # -- the robot, as its controllers see it -------------------------------------------------------
    def command(self, targets_rad, max_speeds_rad_s=None):
        """Starts a move of every joint to targets_rad (the robot's own, encoder frame) at max_speeds_rad_s
        (None: each joint's maximum). A target outside the joint limits raises JointLimitError naming the
        joint, and nothing moves."""
        self._profiles.command(self.time_s, targets_rad, max_speeds_rad_s)

    def advance(self, dt):
        """Moves simulated time on by dt seconds."""
        if not (isinstance(dt, numbers.Real) and math.isfinite(dt) and dt >= 0):
            raise ValueError(f"advance: dt must be a finite number of seconds >= 0, got {dt!r}")
        start, self.time_s = self.time_s, self.time_s + dt
        if self._arm is not None and dt > 0:
            samples = math.ceil(dt / PATH_SAMPLE_S)
            self._arm.follow([self._profiles.true(start + dt * (i + 1) / samples) for i in range(samples)],
                             dt / samples)

    def measured_positions(self):
        """What the incremental encoders read (rad): true angle - power-on offset."""
        return self._profiles.measured(self.time_s)

    def true_positions(self):
        """The links' true angles now (at `real`, past the arm's play and deflection: arm_errors.py)."""
        self.truth_reads += 1
        return self._links_now()

    def true_links(self, readings, time_s=None):
        """The links' true angles when the encoders read `readings`: readings + the homing offsets, and at
        `real` the arm's play and deflection on top, as they were at the frame captured at time_s (None: now).
        For scoring a frame after a run from the readings noted with it."""
        self.truth_reads += 1
        motors = np.asarray(readings, dtype=np.float64) + self._profiles.offsets
        return self._links(motors, None if self._arm is None or time_s is None else self._offsets_at(time_s))

    def _offsets_at(self, time_s):
        """The arm's errors as they were at the frame captured at time_s (to within a microsecond)."""
        nearest = min(self._offsets_at_capture, key=lambda t: abs(t - time_s), default=None)
        if nearest is None or abs(nearest - time_s) > 1e-6:
            raise ValueError(f"true_links: no frame was captured at {time_s} s")
        return self._offsets_at_capture[nearest]

    def is_settled(self):
        """Every joint has reached its target and stopped."""
        return self._profiles.settled(self.time_s)

    # -- the Kinect --------------------------------------------------------------------------------
    def capture(self, depth=True):
        """The Kinect's frame at the current time: registered depth (uint16 mm) and colour, with noise.
        depth=False gives colour alone (depth_mm None), without the cost of the depth noise, for a caller
        that only looks at colour; the colour is the same either way."""
        self._render_noise_free()
        if self._arm is not None:
            self._offsets_at_capture[self.time_s] = self._arm.offsets
        frame = Frame(depth_mm=self._noise.depth_mm(self._depth_noise_free) if depth else None,
                      rgb=self._noise.colour(self._rgb_noise_free, self.time_s), time_s=self.time_s, index=self._frame_index)
        self._frame_index += 1
        return frame

    def render_noise_free(self):
        """The rendered colour (uint8) and depth (float32 metres, 0 where nothing is) at the current
        time, before the Kinect's noise; the arrays are the world's and change with the next render."""
        self.truth_reads += 1
        self._render_noise_free()
        return self._rgb_noise_free, self._depth_noise_free

    # -- ground truth ------------------------------------------------------------------------------
    def frame_truth(self):
        """The truth at the current time (that of the last capture when called right after it)."""
        self.truth_reads += 1
        self._render_noise_free()
        T_base_cam = self._pose_of(self._camera_body)
        T_cam_hand = np.linalg.inv(T_base_cam) @ self._pose_of(self._hand_body)
        measured = self.measured_positions()
        return FrameTruth(time_s=self.time_s, T_cam_hand=T_cam_hand, T_base_cam=T_base_cam,
                          hand_mask=self._camera.segment(self.data, self._hand_geoms),
                          joints_true=self._links_now(), joints_measured=measured,
                          motors_true=self._profiles.true(self.time_s),
                          depth_noise_free_m=self._depth_noise_free.copy())

    def robot_truth(self):
        """The truth of the robot: its hidden homing offsets; every joint's type (revolute or prismatic)
        and axis (unit direction and a point, metres; a prismatic joint's point is where its slide is
        anchored) in the camera frame with all joints at zero, and T_base_cam there; the hand mesh
        (vertices in the hand frame, triangle faces) as rendered; the realism level and, at `real`, what
        was drawn for the Kinect device (kinect_device.py)."""
        self.truth_reads += 1
        zero_pose = mujoco.MjData(self.model)
        mujoco.mj_kinematics(self.model, zero_pose)
        T_base_cam = self._pose_of(self._camera_body, zero_pose)
        R_cam_base, t_cam_base = T_base_cam[:3, :3].T, -T_base_cam[:3, :3].T @ T_base_cam[:3, 3]
        joint_ids = [self._id(mujoco.mjtObj.mjOBJ_JOINT, joint.name) for joint in self.description.joints]
        directions = zero_pose.xaxis[joint_ids] @ R_cam_base.T
        points = zero_pose.xanchor[joint_ids] @ R_cam_base.T + t_cam_base
        vertices, faces = hand_mesh_from_model(self.model, self._hand_body)
        return {"joint_names": self.description.joint_names,
                "homing_offsets": self._profiles.offsets.copy(),
                "joint_types": [joint.type for joint in self.description.joints],
                "joint_axis_directions": directions, "joint_axis_points": points,
                "T_base_cam_zero": T_base_cam,
                "hand_vertices": vertices, "hand_faces": faces, "realism": self.realism,
                "kinect_device": self.kinect_device.truth() if self.kinect_device is not None else None,
                "arm_errors": self._arm.parameters.truth() if self._arm is not None else None}

    def truth_at(self, time, joints_true):
        """The hand's pose in the camera (4x4) and the noise-free depth (float32 metres, a copy) with the
        joints at joints_true and the distractors where they were at `time`: the truth of a frame taken
        earlier, from the links' angles then (true_links of the readings the robot had; scoring after a
        run). The world's own state is left as it was."""
        self.truth_reads += 1
        self.data.qpos[self._qpos_addresses] = joints_true
        self._distractors.place(self.model, self.data, time)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)
        T_cam_hand = np.linalg.inv(self._pose_of(self._camera_body, self.data)) @ self._pose_of(self._hand_body, self.data)
        self._camera.render(self.data, self._rgb_noise_free, self._depth_noise_free)
        depth = self._depth_noise_free.copy()
        self._posed_time = self._rendered_time = None  # the next call poses the world at its own time again
        return T_cam_hand, depth

    def close(self):
        self._camera.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- inside ------------------------------------------------------------------------------------
    def _render_noise_free(self):
        if self._rendered_time != self.time_s:
            self._pose_world()
            self._camera.render(self.data, self._rgb_noise_free, self._depth_noise_free)
            self._rendered_time = self.time_s

    def _pose_world(self):
        """Puts the joints, distractors and lights where they are at the current time."""
        if self._posed_time == self.time_s:
            return
        self.data.qpos[self._qpos_addresses] = self._links_now()
        self._distractors.place(self.model, self.data, self.time_s)
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)
        self._posed_time = self.time_s

    def _links_now(self):
        return self._links(self._profiles.true(self.time_s))

    def _links(self, motors, offsets=None):
        """The links at motor angles `motors` (true frame) with the arm's errors `offsets` (None: as they are now)."""
        if self._arm is None:
            return motors
        return motors + (self._arm.offsets if offsets is None else offsets)

    def _arm_errors(self, description):
        joint_ids = [self._id(mujoco.mjtObj.mjOBJ_JOINT, joint.name) for joint in description.joints]
        return ArmErrors(self.model, load_arm_error_parameters(description), self._qpos_addresses,
                         [self.model.jnt_dofadr[j] for j in joint_ids], self._profiles.true(self.time_s))

    def _pose_of(self, body, data=None):
        if data is None:
            self._pose_world()
            data = self.data
        pose = np.eye(4)
        pose[:3, :3] = data.xmat[body].reshape(3, 3)
        pose[:3, 3] = data.xpos[body]
        return pose

    def _id(self, kind, name):
        return mujoco.mj_name2id(self.model, kind, name)

    def _homing_offsets(self, homing_offsets, rng):
        joints = self.description.joints
        if homing_offsets is None:
            alphas = np.array([joint.homing_uncertainty_rad for joint in joints])
            return rng.uniform(-alphas, alphas)
        offsets = self._per_joint(homing_offsets, "homing_offsets")
        for joint, offset in zip(joints, offsets):
            if abs(offset) > joint.homing_uncertainty_rad:
                raise ValueError(f"homing_offsets: {joint.name}: {offset} rad is beyond its "
                                 f"homing_uncertainty_rad {joint.homing_uncertainty_rad}")
        return offsets

    def _start_positions(self, start_positions):
        if start_positions is None:
            return np.array(self.description.start_positions_rad)
        start = self._per_joint(start_positions, "start_positions")
        for joint, angle in zip(self.description.joints, start):
            if not joint.lower_rad <= angle <= joint.upper_rad:
                raise ValueError(f"start_positions: {joint.name}: {angle} rad is outside its range "
                                 f"[{joint.lower_rad}, {joint.upper_rad}]")
        return start

    def _per_joint(self, values, what):
        values = np.asarray(values, dtype=np.float64)
        count = len(self.description.joints)
        if values.shape != (count,) or not np.all(np.isfinite(values)):
            raise ValueError(f"{what}: expected {count} finite values (one per joint), got {values.tolist()}")
        return values
