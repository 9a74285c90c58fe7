"""The simulated robot as the firmware's behaviours see it: a Robot and a Camera over a SimWorld.

Time advances in simulation only: a grab moves the world on by one camera period (1/30 s) and captures;
wait_until_settled moves it on until every joint has stopped. A command outside the joint limits raises
(JointLimitError) and moves nothing, which the C++ side reports as a refused command. Every command is
kept, so an eval can check that none left the limits.
"""
import numpy as np

from amb_harness.sim import JointLimitError

SETTLE_STEP_S = 1.0 / 30.0


class SimRobot:
    """Robot (firmware_host/include/amb/host/robot.hpp) over a SimWorld."""

    def __init__(self, world):
        self.world = world
        self.commands = []          # every accepted target vector, in order
        self.refused = 0            # commands the world refused

    def joint_count(self):
        return len(self.world.description.joints)

    def joint_name(self, joint):
        return self.world.description.joints[joint].name

    def command_positions(self, targets, speeds):
        try:
            self.world.command(np.asarray(targets, float), np.asarray(speeds, float))
        except JointLimitError:
            self.refused += 1
            raise
        self.commands.append(np.array(targets, float))

    def read_positions(self):
        return self.world.measured_positions().tolist(), self.world.time

    def wait_until_settled(self, timeout_s):
        waited = 0.0
        while not self.world.is_settled():
            if waited >= timeout_s:
                return False
            self.world.advance(SETTLE_STEP_S)
            waited += SETTLE_STEP_S
        return True


class SimCamera:
    """Camera (firmware_host/include/amb/host/camera.hpp) over a SimWorld's Kinect."""

    def __init__(self, world):
        self.world = world
        self.camera = world.description.camera
        self.last = None            # the latest Frame, for the caller's ground truth

    def intrinsics(self):
        c = self.camera
        return c.fx, c.fy, c.cx, c.cy, c.width, c.height

    def grab(self):
        self.world.advance(1.0 / self.camera.rate_hz)
        self.last = self.world.capture(depth=False)     # the hand-finding behaviours see colour only
        return self.last.rgb, self.last.time, self.last.index


def behaviour_config(description, **overrides):
    """The keyword configuration of amb_core.locate_hand_with_wave / centre_hand for a robot description.

    Before homing, joints move within the exploratory limits of Sec. 5.1.1 only. The wave (Eq. 4.1): the
    wrist's flexion joint, A = 0.05 rad at f = 1.6 Hz for 5 cycles. Small, so that the long fingers stay
    near the blocks they cover at rest (Sec. 4.2.1) and the matching blocks' box is the hand's and not the
    fan it sweeps; as fast as the wrist's acceleration allows (A (2 pi f)^2 = 5.1 of 6 rad/s^2), because
    the image velocity of Eq. 4.2-4.4 grows with A f (peak 0.5 rad/s: about 2 px per frame at the
    fingertips, 0.7 px on the palm, which the sub-pixel flow resolves). An inconclusive episode is
    repeated at 1.1 Hz with the amplitude that keeps the peak speed. Frames are scaled to one brightness,
    so that flickering light moves no block, and each block's motion is averaged over 5 frames (a quarter
    of the wave's period) before the correlation."""
    from amb_harness.robot_description import exploratory_limits
    joints = description.joints
    names = [j.name for j in joints]
    config = {
        "camera_rate_hz": description.camera.rate_hz,
        "limits": [exploratory_limits(j) for j in joints],
        "max_speeds_rad_s": [j.max_speed_rad_s for j in joints],
        "search_radius_px": 8,
        "subpixel": True,
        "still_margin": 64,
        "normalise_brightness": True,
        "smoothing_frames": 5,
        "lambda_hand": 0.52,           # Sec. 4.2.1
        "wave_joint": names.index("wrist_flexion"),
        "amplitude_rad": 0.05,
        "frequency_hz": 1.6,
        "cycles": 5.0,
        "hold_s": 0.4,
        "settle_s": 0.5,
        "second_frequency_hz": 1.1,
        "second_amplitude_rad": 0.05 * 1.6 / 1.1,
        # Algorithm 1: the shoulder and the elbow move the hand; the wrist mostly turns it.
        "centring_joints": [names.index(n) for n in ("shoulder_flexion", "shoulder_abduction", "shoulder_rotation",
                                                    "elbow_flexion")],
        "exploratory_step_rad": 0.04,
        "gain": 1.0,
        "epsilon_hand_px": 5.0,
        "max_iterations": 3,
    }
    config.update(overrides)
    return config
