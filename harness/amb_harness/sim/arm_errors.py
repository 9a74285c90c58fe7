"""What a geared arm adds between its motors and its links (the `real` realism level): play in the gears and
links that bend under their own weight.

The encoders are on the motors (the EPOS reads the motor's encoder), so they read the motor angle m; the
link is at

    q = m - (b / 2) s - tau(q) / k

- b, the joint's backlash: the play of its gears and printed parts.
- s, the side of the play the link rests on: the side gravity pulls it to, s = sign(tau), when the
  gravity torque tau about the joint exceeds preload_torque_nm; otherwise the side the motor last pushed
  it from, the direction the joint last moved.
- tau(q) / k, the deflection under gravity of a joint of stiffness k, at the pose the link is in.

tau is MuJoCo's bias force with the arm at rest (mj_rne without velocities): the torque each motor must
give to hold the arm where it is, from the masses of the bodies' geoms. q is found by fixed-point
iteration from q = m, to FIXED_POINT_TOLERANCE_RAD. The parameters are a robot's own, in simulation.toml
beside its description (`[arm]` preload_torque_nm; one `[[joint]]` per joint with its name, and
backlash_rad and stiffness_nm_per_rad, or for a prismatic joint backlash_m and stiffness_n_per_m, its
force in newtons).
"""
import math
import tomllib
from dataclasses import dataclass

import mujoco
import numpy as np

from amb_harness.support.robot_description import PRISMATIC

FIXED_POINT_ITERATIONS = 20   # each shrinks the error by the deflection's own share of it, a few percent
FIXED_POINT_TOLERANCE_RAD = 1e-13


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
    description sit at qpos_addresses and dof_addresses."""

    def __init__(self, model, parameters, qpos_addresses, dof_addresses):
        self.parameters = parameters
        self._model = model
        self._data = mujoco.MjData(model)
        self._qpos, self._dofs = list(qpos_addresses), list(dof_addresses)
        self._bias = np.zeros(model.nv)

    def gravity_torques(self, q):
        """The torque (N m) each joint's motor gives to hold the arm at rest at q."""
        self._data.qpos[self._qpos] = q
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_comPos(self._model, self._data)
        mujoco.mj_rne(self._model, self._data, 0, self._bias)
        return self._bias[self._dofs].copy()

    def links(self, motors, directions):
        """q from the motor angles m (true frame) and the way each joint last moved (+1 or -1)."""
        p = self.parameters
        q = np.array(motors, dtype=np.float64)
        for _ in range(FIXED_POINT_ITERATIONS):
            tau = self.gravity_torques(q)
            side = np.where(np.abs(tau) > p.preload_torque_nm, np.sign(tau), directions)
            q, previous = motors - 0.5 * p.backlash_rad * side - tau / p.stiffness_nm_per_rad, q
            if np.max(np.abs(q - previous)) < FIXED_POINT_TOLERANCE_RAD:
                break
        return q
