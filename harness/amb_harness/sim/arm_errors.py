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
- d, the link's deflection: it bends on its joint's stiffness k, and rings. Each joint is a damped
  spring carrying the inertia I of everything beyond it (the joint's diagonal term of MuJoCo's mass
  matrix at the pose; the joints' coupling through the off-diagonal terms is left out), driven by its
  gear's output g = m + o:

      d'' + 2 zeta w d' + w^2 d = -w^2 tau(q) / k - g'',   w^2 = k / I,

  so at rest it sags by -tau(q) / k, and after a move it rings at w and dies away as exp(-zeta w t).
  zeta is the arm's damping_ratio, of its printed links' structure. A motor the EPOS says has reached
  its target has a link that still rings for a while, as a real arm's does.

tau is MuJoCo's bias force with the arm at rest (mj_rne without velocities): the torque each motor must
give to hold the arm where it is, from the masses of the bodies' geoms. The world moves the motors along
their paths in samples PATH_SAMPLE_S apart (follow): the operator is exact for a path monotone between
samples, so a reversal is cut short by at most half the motor's acceleration times the sample time
squared, micro-radians; each sample takes tau at the links' pose then, g'' as the change of g's mean
speed over the sample, I at the pose of at most INERTIA_UPDATE_S before, and steps d exactly for that
sample's constant drive. At power-on the arm has been at rest long enough to have sagged and for gravity
to have taken up the play it loads past the preload (q found by fixed-point iteration to
FIXED_POINT_TOLERANCE_RAD); the rest of the links sit behind their motors as if these had last moved up.

The parameters are a robot's own, in simulation.toml beside its description (`[arm]` preload_torque_nm
and damping_ratio; one `[[joint]]` per joint with its name, and backlash_rad and stiffness_nm_per_rad, or
for a prismatic joint backlash_m and stiffness_n_per_m, its force in newtons).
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
INERTIA_UPDATE_S = 0.01
PLAY_SLIDE_RATE = 1.0         # rad/s per N m (m/s per N for a prismatic joint): a loaded link's speed in its play


class ArmErrorsError(ValueError):
    """A simulation.toml that cannot be used; the message names the file and the key."""


@dataclass(frozen=True)
class ArmErrorParameters:
    preload_torque_nm: float
    damping_ratio: float
    backlash_rad: np.ndarray
    stiffness_nm_per_rad: np.ndarray

    def truth(self):
        return {"preload_torque_nm": self.preload_torque_nm, "damping_ratio": self.damping_ratio,
                "backlash_rad": self.backlash_rad.tolist(), "stiffness_nm_per_rad": self.stiffness_nm_per_rad.tolist()}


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
        raise ArmErrorsError(f"{where}: arm: expected a table with preload_torque_nm and damping_ratio, got {arm!r}")
    if not isinstance(entries, list) or not all(isinstance(e, dict) for e in entries):
        raise ArmErrorsError(f"{where}: joint: expected an array of tables ([[joint]])")
    preload = _number(where, "arm.preload_torque_nm", arm.get("preload_torque_nm"), positive=False)
    damping = _number(where, "arm.damping_ratio", arm.get("damping_ratio"), positive=True)
    if damping >= 1:
        raise ArmErrorsError(f"{where}: arm.damping_ratio: expected a number below 1 (a link that rings), got {damping!r}")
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
    return ArmErrorParameters(preload, damping, np.array(backlash), np.array(stiffness))


def _number(where, key, value, positive):
    """value as a float, or a one-line error naming the key: finite, and > 0 (positive) or >= 0."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value) \
            or (value <= 0 if positive else value < 0):
        raise ArmErrorsError(f"{where}: {key}: expected a number {'> 0' if positive else '>= 0'}, got {value!r}")
    return float(value)


class ArmErrors:
    """The links' angles from the motors' (true frame) for a world's MuJoCo model, whose joints of the
    description sit at qpos_addresses and dof_addresses, with the motors at `motors` since power-on.
    A link is at motor + offset: offset = o + d, its place in the play and its deflection."""

    def __init__(self, model, parameters, qpos_addresses, dof_addresses, motors):
        self.parameters = parameters
        self._model = model
        self._data = mujoco.MjData(model)
        self._qpos, self._dofs = list(qpos_addresses), list(dof_addresses)
        self._bias = np.zeros(model.nv)
        self._inertia = np.zeros((model.nv, model.nv))
        self._motors = np.array(motors, dtype=np.float64)
        half = 0.5 * parameters.backlash_rad
        tau = self.gravity_torques(self._sagged(self._motors, -half))
        self._play = np.where(np.abs(tau) > parameters.preload_torque_nm, -half * np.sign(tau), -half)
        self._deflection = self._sagged(self._motors, self._play) - self._motors - self._play
        self._deflection_rate = np.zeros_like(self._motors)
        self._gear_speed = np.zeros_like(self._motors)
        self._w2 = parameters.stiffness_nm_per_rad / self._joint_inertias(self._motors + self.offsets)
        self._since_inertia_s = 0.0
        self._transition = None       # (sample time, the oscillators' transition over it)

    @property
    def offsets(self):
        """Each link's angle less its motor's, now."""
        return self._play + self._deflection

    def gravity_torques(self, q):
        """The torque (N m) each joint's motor gives to hold the arm at rest at q."""
        self._data.qpos[self._qpos] = q
        mujoco.mj_kinematics(self._model, self._data)
        mujoco.mj_comPos(self._model, self._data)
        mujoco.mj_rne(self._model, self._data, 0, self._bias)
        return self._bias[self._dofs].copy()

    def follow(self, path, sample_s):
        """Moves the motors along path (rows of motor angles, sample_s seconds apart, the first one
        sample_s after now, monotone between rows): each link in its play pushed by its motor and slid
        by its load, and its deflection driven by its gear."""
        p = self.parameters
        half = 0.5 * p.backlash_rad
        for motors in np.asarray(path, dtype=np.float64):
            self._since_inertia_s += sample_s
            if self._since_inertia_s >= INERTIA_UPDATE_S:
                self._w2 = p.stiffness_nm_per_rad / self._joint_inertias(self._motors + self.offsets)
                self._since_inertia_s = 0.0
                self._transition = None
            if self._transition is None or self._transition[0] != sample_s:
                self._transition = (sample_s, self._oscillator_transition(sample_s))
            pushed = np.clip(self._play + self._motors - motors, -half, half)
            q = motors + pushed + self._deflection
            tau = self.gravity_torques(q)
            slide = np.sign(tau) * np.maximum(np.abs(tau) - p.preload_torque_nm, 0.0) * PLAY_SLIDE_RATE * sample_s
            play = np.clip(pushed - slide, -half, half)
            gear_speed = (motors + play - self._motors - self._play) / sample_s
            gear_acceleration = (gear_speed - self._gear_speed) / sample_s
            self._ring(tau, gear_acceleration)
            self._motors, self._play, self._gear_speed = motors, play, gear_speed

    def _joint_inertias(self, q):
        """Each joint's diagonal term of the joint-space inertia matrix at q (kg m^2, or kg)."""
        self.gravity_torques(q)                      # poses the data at q
        mujoco.mj_makeM(self._model, self._data)
        mujoco.mj_fullM(self._model, self._inertia, self._data.qM)
        return self._inertia[self._dofs, self._dofs]

    def _oscillator_transition(self, dt):
        """The damped oscillators' transition over dt, per joint: (d - d*, d') -> [[a, b], [c, e]] (d - d*, d')."""
        w2, zeta = self._w2, self.parameters.damping_ratio
        w = np.sqrt(w2)
        damped = w * math.sqrt(1.0 - zeta * zeta)
        decay, cosine, sine = np.exp(-zeta * w * dt), np.cos(damped * dt), np.sin(damped * dt)
        return (decay * (cosine + zeta * w / damped * sine), decay * sine / damped,
                -decay * w2 / damped * sine, decay * (cosine - zeta * w / damped * sine))

    def _ring(self, tau, gear_acceleration):
        """Steps every deflection d over a sample exactly, for a drive held constant over it: about the rest
        point d* = -tau / k - g'' / w^2, (d - d*, d') turns by the damped oscillator's own transition."""
        a, b, c, e = self._transition[1]
        rest = -tau / self.parameters.stiffness_nm_per_rad - gear_acceleration / self._w2
        y, rate = self._deflection - rest, self._deflection_rate
        self._deflection = rest + a * y + b * rate
        self._deflection_rate = c * y + e * rate

    def _sagged(self, motors, play):
        """The links at rest: q = m + o - tau(q) / k, by fixed-point iteration from q = m."""
        p = self.parameters
        q = np.array(motors, dtype=np.float64)
        for _ in range(FIXED_POINT_ITERATIONS):
            q, previous = motors + play - self.gravity_torques(q) / p.stiffness_nm_per_rad, q
            if np.max(np.abs(q - previous)) < FIXED_POINT_TOLERANCE_RAD:
                break
        return q
