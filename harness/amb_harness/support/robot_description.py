"""The robot description: a small TOML (camera, hand and camera bodies, the wrist joint that turns the hand
while its model is built, joints in kinematic order with their limits, encoders and CAN nodes) beside an
MJCF model of the bodies, joints and geoms.

The angles are the robot's own: zero is where the incremental encoder reads zero after homing. Every
key is checked by the onboard reader (amb-host's, one schema for both sides); a missing, mistyped,
out-of-range or unknown key raises RobotDescriptionError naming the file and the key, e.g.
``bert.toml: joint[3] (shoulder_abduction).max_speed_rad_s: must be > 0, got -1`` or
``bert.toml: camera.fxx: unknown key (did you mean fx?)``.
A joint is revolute unless its table says ``type = "prismatic"``; a prismatic joint's keys are in metres
(lower_m, upper_m, max_speed_m_s, max_accel_m_s2, homing_uncertainty_m) and its encoder turns a lead
screw (lead_m: travel per revolution of the gear's output). The MJCF must hold every joint of the TOML
(a hinge for a revolute joint, a slide for a prismatic one, each further along the chain than the joint
before it in its group), the hand and camera bodies, a camera in the camera body and a keyframe named
``start``: the default start pose, true joint positions where the hand is in view. The [behaviours]
tables (one per layer of the chain) are the onboard chain's to read and check
(firmware_host/chain/behaviour_settings.hpp; amb_harness.support.behaviour_settings reads them through it); here they are
kept as the file gives them.
"""
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from amb_harness.support.core import amb_core
from amb_harness.support.paths import ROBOTS

DEFAULT_ROBOT = ROBOTS / "bert" / "bert.toml"
SCHEMA = 1
START_KEYFRAME = "start"


class RobotDescriptionError(ValueError):
    """A robot description file is missing a key or has a wrong or inconsistent value."""


@dataclass(frozen=True)
class CameraSpec:
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    rate_hz: float
    depth_min_m: float
    depth_max_m: float
    projector_baseline_m: float


REVOLUTE, PRISMATIC = "revolute", "prismatic"
JOINT_TYPES = {REVOLUTE: "hinge", PRISMATIC: "slide"}   # the MJCF joint type of each
# The TOML keys of the joint quantities in each type's unit, by JointSpec field.
UNIT_KEYS = {
    REVOLUTE: {"lower_rad": "lower_rad", "upper_rad": "upper_rad", "max_speed_rad_s": "max_speed_rad_s",
               "max_accel_rad_s2": "max_accel_rad_s2", "homing_uncertainty_rad": "homing_uncertainty_rad"},
    PRISMATIC: {"lower_rad": "lower_m", "upper_rad": "upper_m", "max_speed_rad_s": "max_speed_m_s",
                "max_accel_rad_s2": "max_accel_m_s2", "homing_uncertainty_rad": "homing_uncertainty_m"},
}


@dataclass(frozen=True)
class JointSpec:
    """One joint. Its positions, speeds and accelerations are in the joint's unit: radians for a revolute
    joint, metres for a prismatic one (the fields keep the revolute names, as the firmware's do)."""
    name: str
    group: str
    type: str                   # REVOLUTE or PRISMATIC
    lower_rad: float
    upper_rad: float
    max_speed_rad_s: float
    max_accel_rad_s2: float
    homing_uncertainty_rad: float
    encoder_counts_per_rev: int
    gear_ratio: float
    can_node_id: int
    lead_m: float = 0.0         # prismatic: travel per revolution of the gear's output

    @property
    def unit(self):
        return "m" if self.type == PRISMATIC else "rad"

    @property
    def encoder_count_rad(self):
        """The joint motion of one encoder count, in the joint's unit (counts are per motor revolution,
        before the gear; a prismatic joint's gear turns a lead screw)."""
        per_output_revolution = self.lead_m if self.type == PRISMATIC else 2.0 * math.pi
        return per_output_revolution / (self.encoder_counts_per_rev * self.gear_ratio)


@dataclass(frozen=True)
class RobotDescription:
    name: str
    path: Path                  # the TOML
    model_path: Path            # the MJCF
    hand_body: str
    camera_body: str
    wrist_joint: str            # the joint that turns the hand in front of the camera for its model
    camera: CameraSpec
    joints: tuple               # JointSpec, in kinematic order
    start_positions_rad: tuple  # true joint positions of the MJCF keyframe "start", in joint order
    behaviours: dict = field(default_factory=dict)  # the [behaviours] tables as the file gives them

    @property
    def joint_names(self):
        return [joint.name for joint in self.joints]


def exploratory_limits(joint):
    """Sec. 5.1.1: with the power-on zero within alpha of the true zero, commands in the robot's own frame
    stay inside [min(lower + alpha, 0), max(upper - alpha, 0)] until the joint is homed."""
    alpha = joint.homing_uncertainty_rad
    return min(joint.lower_rad + alpha, 0.0), max(joint.upper_rad - alpha, 0.0)


def load_robot_description(path=None):
    """Reads and checks a robot description (default robots/bert/bert.toml) and its MJCF. The file's schema
    and its checks are the onboard reader's (firmware_host/config/robot_config.cpp, through amb_core):
    one set of rules, one message for each fault, on both sides; here the MJCF is checked against it."""
    path = Path(path) if path is not None else DEFAULT_ROBOT
    where = _Where(path.name)
    _check_onboard(path)
    document = _read_toml(path)
    robot, camera = document["robot"], document["camera"]
    model_path = path.parent / robot["model"]
    if not model_path.is_file():
        raise RobotDescriptionError(f"{where.key('robot.model')}: no such file {robot['model']} beside {path.name}")
    joints = tuple(_joint(table) for table in document["joint"])
    start = _check_model(model_path, joints, robot["hand_body"], robot["camera_body"], where)
    behaviours = document.get("behaviours", {})
    if not all(isinstance(t, dict) for t in behaviours.values()):
        raise RobotDescriptionError(f"{where.key('behaviours')}: must be tables, one per layer ([behaviours.find_hand], ...)")
    return RobotDescription(
        name=robot["name"], path=path, model_path=model_path, hand_body=robot["hand_body"],
        camera_body=robot["camera_body"], wrist_joint=robot["wrist_joint"],
        camera=CameraSpec(**{name: camera[name] for name in CameraSpec.__dataclass_fields__}), joints=joints,
        start_positions_rad=start, behaviours=behaviours)


def _check_onboard(path):
    try:
        text = path.read_bytes()
    except OSError as error:
        raise RobotDescriptionError(f"{path}: cannot read the robot description: {error.strerror}") from None
    try:
        amb_core.check_robot_description(text, path.name)
    except ValueError as error:
        raise RobotDescriptionError(str(error)) from None


def _read_toml(path):
    """The description as tomllib reads it (a leading UTF-8 byte order mark skipped, as the onboard reader
    skips it); its keys and values are those the onboard reader checked."""
    try:
        text = path.read_bytes().decode("utf-8")
        return tomllib.loads(text.removeprefix("\ufeff"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, RecursionError) as error:
        raise RobotDescriptionError(f"{path.name}: the onboard reader took it, tomllib does not: {error}") from None


class _Where:
    """Names a key of the description file in an error message."""

    def __init__(self, file_name):
        self.file_name = file_name

    def key(self, dotted):
        return f"{self.file_name}: {dotted}"


def _joint(table):
    """A [[joint]] table as a JointSpec (its keys in its type's unit, UNIT_KEYS)."""
    joint_type = table.get("type", REVOLUTE)
    names = UNIT_KEYS[joint_type]
    return JointSpec(
        name=table["name"], group=table["group"], type=joint_type,
        **{field: float(table[key]) for field, key in names.items()},
        encoder_counts_per_rev=table["encoder_counts_per_rev"], gear_ratio=float(table["gear_ratio"]),
        can_node_id=table["can_node_id"], lead_m=float(table.get("lead_m", 0.0)))


def _check_model(model_path, joints, hand_body, camera_body, where):
    """Checks the MJCF against the TOML; returns the start pose (true angles in joint order)."""
    import mujoco  # the MJCF is only read here; rendering chooses its own OpenGL backend (sim/render.py)

    mjcf = model_path.name
    try:
        model = mujoco.MjModel.from_xml_path(str(model_path))
    except ValueError as error:
        # MuJoCo's message runs over several lines; the error is one.
        raise RobotDescriptionError(f"{mjcf}: MuJoCo cannot load it: {' '.join(str(error).split())}") from None
    bodies = {}
    for key, name in (("robot.hand_body", hand_body), ("robot.camera_body", camera_body)):
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if body < 0:
            raise RobotDescriptionError(f"{where.key(key)}: no body named '{name}' in {mjcf}")
        bodies[name] = body
    if not any(model.cam_bodyid[camera] == bodies[camera_body] for camera in range(model.ncam)):
        raise RobotDescriptionError(f"{mjcf}: body '{camera_body}' (robot.camera_body) holds no camera")

    previous_in_group = {}
    for index, joint in enumerate(joints):
        key = where.key(f"joint[{index}] ({joint.name}).name")
        joint_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)
        if joint_id < 0 or _mjcf_joint_type(model, mujoco, joint_id) != joint.type:
            raise RobotDescriptionError(f"{key}: no {JOINT_TYPES[joint.type]} joint named '{joint.name}' in "
                                        f"{mjcf}{_type_hint(model, mujoco, joint_id)}")
        body = model.jnt_bodyid[joint_id]
        if not any(_is_ancestor(model, body, moved) for moved in bodies.values()):
            raise RobotDescriptionError(f"{key}: moves neither '{hand_body}' nor '{camera_body}' in {mjcf}")
        before = previous_in_group.get(joint.group)
        if before is not None and not _is_ancestor(model, before[1], body):
            raise RobotDescriptionError(
                f"{key}: listed after {before[0]} in group '{joint.group}' but not further along the chain in {mjcf}")
        previous_in_group[joint.group] = (joint.name, body)
    described = {joint.name for joint in joints}
    for joint_id in range(model.njnt):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, joint_id)
        if name not in described:
            raise RobotDescriptionError(f"{mjcf}: joint '{name}' is not described in {where.file_name}")
    return _start_pose(model, mujoco, joints, where, mjcf)


def _mjcf_joint_type(model, mujoco, joint_id):
    """REVOLUTE or PRISMATIC for an MJCF hinge or slide; None for another type (ball, free)."""
    for joint_type, mjcf_type in JOINT_TYPES.items():
        if model.jnt_type[joint_id] == getattr(mujoco.mjtJoint, f"mjJNT_{mjcf_type.upper()}"):
            return joint_type
    return None


def _type_hint(model, mujoco, joint_id):
    """Says what the TOML should say of a joint the MJCF has with another type it can describe."""
    found = _mjcf_joint_type(model, mujoco, joint_id) if joint_id >= 0 else None
    return f" (it is a {JOINT_TYPES[found]}: type = \"{found}\")" if found else ""


def _is_ancestor(model, ancestor, body):
    """True when body is the ancestor or lies below it in the MJCF tree."""
    while True:
        if body == ancestor:
            return True
        if body == 0:
            return False
        body = model.body_parentid[body]


def _start_pose(model, mujoco, joints, where, mjcf):
    key_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, START_KEYFRAME)
    if key_id < 0:
        raise RobotDescriptionError(f"{mjcf}: no keyframe named '{START_KEYFRAME}' (the default start pose)")
    qpos = model.key_qpos[key_id]
    start = []
    for joint in joints:
        position = float(qpos[model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)]])
        # The encoder then reads inside the limits whatever the power-on offset (within alpha).
        low = joint.lower_rad + joint.homing_uncertainty_rad
        high = joint.upper_rad - joint.homing_uncertainty_rad
        if not low <= position <= high:
            raise RobotDescriptionError(
                f"{mjcf}: keyframe '{START_KEYFRAME}' puts {joint.name} at {position} {joint.unit}, outside the "
                f"limits less the homing uncertainty [{low:.4f}, {high:.4f}] of {where.file_name}")
        start.append(position)
    return tuple(start)
