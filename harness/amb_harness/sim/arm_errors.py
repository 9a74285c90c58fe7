"""What a geared arm adds between its motors and its links (the `real` realism level): play in the gears and
links that bend under their own weight.

The encoders are on the motors (the EPOS reads the motor's encoder), so they read the motor angle m; the
link is at

    q = m + o - tau(q) / k

- o, where the link sits in the play of its gears and printed parts, -b/2 <= o <= b/2 for a joint of
  backlash b. The link stays where it is until the motor takes up the play and pushes it, the play
  (hysteresis) operator of the motor's path,

      o <- clip(o + m_before - m, -b/2, b/2),

  so a motor that reverses first crosses the play with the link at rest, and the link then follows b/2
  behind it, with no jump. Where the gravity torque tau about the joint exceeds preload_torque_nm (the
  friction that holds a link in its play), gravity slides the link through the play towards the side it
  pulls to, at PLAY_SLIDE_RATE per newton metre past the preload:

      do/dt = -sign(tau) max(|tau| - preload, 0) PLAY_SLIDE_RATE.

  A well loaded joint crosses its play in milliseconds, and one just past the preload creeps; so where a
  link ends in its play depends on its load continuously, as on a real arm, and not by a threshold.
- tau(q) / k, the deflection under gravity of a joint of stiffness k, at the pose the link is in.

tau is MuJoCo's bias force with the arm at rest (mj_rne without velocities): the torque each motor must
give to hold the arm where it is, from the masses of the bodies' geoms. q is found by fixed-point
iteration from q = m, to FIXED_POINT_TOLERANCE_RAD. The world moves the motors along their paths in
samples PATH_SAMPLE_S apart (follow): the operator is exact for a path monotone between samples, so a
reversal is cut short by at most half the motor's acceleration times the sample time squared, micro-
radians; each sample's slide takes tau with the links where the motors pushed them (deflected as at the
sample before). At power-on the arm has been at rest long enough for gravity to take up the play it
loads past the preload; the rest of the links sit behind their motors as if these had last moved up.
The parameters are a robot's own, in simulation.toml beside its description (`[arm]`
preload_torque_nm; one `[[joint]]` per joint with its name, and backlash_rad and stiffness_nm_per_rad,
or for a prismatic joint backlash_m and stiffness_n_per_m, its force in newtons).
"""
import math
import tomllib
from dataclasses import dataclass

import mujoco
import numpy as np

from amb_harness.support.robot_description import PRISMATIC

FIXED_POINT_ITERATIONS = 20   # each shrinks the error by the deflection's own share of it, a few percent
FIXED_POINT_TOLERANCE_RAD = 1e-13
PATH_SAMPLE_S = 1e-3
PLAY_SLIDE_RATE = 1.0         # rad/s per N m (m/s per N for a prismatic joint): a loaded link's speed in its play


class ArmErrorsError(ValueError):
    """A simulation.toml that cannot be used; the message names the file and the key."""


@dataclass(frozen=True)
class ArmErrorParameters:
    preload_torque_nm: float
    backlash_rad: np.ndarray
    stiffness_nm_per_rad: np.ndarray

    def truth(self):
        return {"preload_torque_nm": self.preload_torque_nm, "backlash_rad": self.backlash_rad.tolist(),
                "stiffness_nm_per_rad": self.stiffness_nm_per_rad.tolist()}


def load_arm_error_parameters(description):
    """The arm's error parameters from simulation.toml beside the robot description, one per joint."""
    path = description.path.parent / "simulation.toml"
    where = path.name
    try:
        data = tomllib.loads(path.read_bytes().decode("utf-8"))
    except OSError as error:
        raise ArmErrorsError(f"{description.path.name}: the `real` level needs {path.name} beside it "
                             f"(the arm's backlash and stiffness): {error.strerror}") from error
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
        raise ArmErrorsError(f"{where}: not valid TOML: {error}") from error
    arm, entries = data.get("arm"), data.get("joint", [])
    if not isinstance(arm, dict):
        raise ArmErrorsError(f"{where}: arm: expected a table with preload_torque_nm, got {arm!r}")
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise ArmErrorsError(f"{where}: joint: expected an array of tables ([[joint]])")
    preload = _number(where, "arm.preload_torque_nm", arm.get("preload_torque_nm"), positive=False)
    joints = {str(entry.get("name")): entry for entry in entries}
    backlash, stiffness = [], []
    for joint in description.joints:
        entry = joints.pop(joint.name, None)
        if entry is None:
            raise ArmErrorsError(f"{where}: joint {joint.name}: missing")
        keys = ("backlash_m", "stiffness_n_per_m") if joint.type == PRISMATIC else ("backlash_rad", "stiffness_nm_per_rad")
        backlash.append(_number(where, f"joint {joint.name}: {keys[0]}", entry.get(keys[0]), positive=False))
        stiffness.append(_number(where, f"joint {joint.name}: {keys[1]}", entry.get(keys[1]), positive=True))
    if joints:
        raise ArmErrorsError(f"{where}: joints {sorted(joints)} are not the robot's")
    return ArmErrorParameters(preload, np.array(backlash), np.array(stiffness))


def _number(where, key, value, positive):
    """value as a float, or a one-line error naming the key: finite, and > 0 (positive) or >= 0."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value) \
            or (value <= 0 if positive else value < 0):
        raise ArmErrorsError(f"{where}: {key}: expected a number {'> 0' if positive else '>= 0'}, got {value!r}")
    return float(value)


class ArmErrors:
    """The links' angles from the motors' (true frame) for a world's MuJoCo model, whose joints of the
    description sit at qpos_addresses and dof_addresses, with the motors at `motors` since power-on."""

    def __init__(self, model, parameters, qpos_addresses, dof_addresses, motors):
        self.parameters = parameters
        self._model = model
        self._data = mujoco.MjData(model)
        self._qpos, self._dofs = list(qpos_addresses), list(dof_addresses)
        self._bias = np.zeros(model.nv)
        self._motors = np.array(motors, dtype=np.float64)
        half = 0.5 * parameters.backlash_rad
        tau = self.gravity_torques(self.links(self._motors, -half))
        self.play = np.where(np.abs(tau) > parameters.preload_torque_nm, -half * np.sign(tau), -half)
        self._tau = self.gravity_torques(self.links(self._motors, self.play))

    def gravity_torques(self, q):
        """The torque (N m) each joint's motor gives to hold the arm at rest at q."""
        self._data.qpos[self._qpos] = q
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_comPos(self._model, self._data)
        mujoco.mj_rne(self._model, self._data, 0, self._bias)
        return self._bias[self._dofs].copy()

    def follow(self, path, sample_s):
        """Moves the motors along path (rows of motor angles, sample_s seconds apart, the first one
        sample_s after now, monotone between rows), each link in its play pushed by its motor and slid
        by its load."""
        p = self.parameters
        half = 0.5 * p.backlash_rad
        for motors in np.asarray(path, dtype=np.float64):
            pushed = np.clip(self.play + self._motors - motors, -half, half)
            tau = self.gravity_torques(motors + pushed - self._tau / p.stiffness_nm_per_rad)
            slide = np.sign(tau) * np.maximum(np.abs(tau) - p.preload_torque_nm, 0.0) * PLAY_SLIDE_RATE * sample_s
            self.play = np.clip(pushed - slide, -half, half)
            self._motors, self._tau = motors, tau

    def links(self, motors, play):
        """q from the motor angles m (true frame) and each link's place in its play o (self.play when
        the motors are where follow left them)."""
        p = self.parameters
        q = np.array(motors, dtype=np.float64)
        for _ in range(FIXED_POINT_ITERATIONS):
            q, previous = motors + play - self.gravity_torques(q) / p.stiffness_nm_per_rad, q
            if np.max(np.abs(q - previous)) < FIXED_POINT_TOLERANCE_RAD:
                break
        return q
