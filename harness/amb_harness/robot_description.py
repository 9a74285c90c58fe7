"""The robot description: a small TOML (camera, hand and camera bodies, the wrist joint that turns the hand
while its model is built, joints in kinematic order with their limits, encoders and CAN nodes) beside an
MJCF model of the bodies, joints and geoms.

The angles are the robot's own: zero is where the incremental encoder reads zero after homing. Every
key is checked; a missing, mistyped or out-of-range value raises RobotDescriptionError naming the file
and the key, e.g. ``bert.toml: joint[3] (shoulder_abduction).max_speed_rad_s: must be > 0, got -1``.
A joint is revolute unless its table says ``type = "prismatic"``; a prismatic joint's keys are in metres
(lower_m, upper_m, max_speed_m_s, max_accel_m_s2, homing_uncertainty_m) and its encoder turns a lead
screw (lead_m: travel per revolution of the gear's output). The MJCF must hold every joint of the TOML
(a hinge for a revolute joint, a slide for a prismatic one, each further along the chain than the joint
before it in its group), the hand and camera bodies, a camera in the camera body and a keyframe named
``start``: the default start pose, true joint positions where the hand is in view. The [behaviours]
tables (one per layer of the chain) are the onboard chain's to read and check
(firmware_host/chain/behaviour_settings.hpp; amb_harness.behaviours reads them through it); here they are
kept as the file gives them.
"""
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from amb_harness.paths import ROBOTS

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
    """Reads and checks a robot description (default robots/bert/bert.toml) and its MJCF."""
    path = Path(path) if path is not None else DEFAULT_ROBOT
    where = _Where(path.name)
    try:
        with open(path, "rb") as toml_file:
            document = tomllib.load(toml_file)
    except OSError as error:
        raise RobotDescriptionError(f"{path}: cannot read the robot description: {error.strerror}") from None
    except tomllib.TOMLDecodeError as error:
        raise RobotDescriptionError(f"{path.name}: not valid TOML: {error}") from None
    except UnicodeDecodeError as error:
        raise RobotDescriptionError(f"{path.name}: not UTF-8 text (byte {error.start})") from None
    except RecursionError:
        raise RobotDescriptionError(f"{path.name}: arrays or tables nested too deeply") from None

    schema = _integer(document, "schema", where.key("schema"), minimum=1)
    if schema != SCHEMA:
        raise RobotDescriptionError(f"{where.key('schema')}: must be {SCHEMA}, got {schema}")
    robot = _table(document, "robot", where.key("robot"))
    camera_table = _table(document, "camera", where.key("camera"))
    joint_tables = document.get("joint")
    if not isinstance(joint_tables, list) or not joint_tables:
        raise RobotDescriptionError(f"{where.key('joint')}: must be one or more [[joint]] tables")

    model_name = _string(robot, "model", where.key("robot.model"))
    model_path = path.parent / model_name
    if not model_path.is_file():
        raise RobotDescriptionError(f"{where.key('robot.model')}: no such file {model_name} beside {path.name}")
    camera = _camera(camera_table, where)
    joints = tuple(_joint(table, index, where) for index, table in enumerate(joint_tables))
    _check_unique(joints, "name", where)
    _check_unique(joints, "can_node_id", where)
    hand_body = _string(robot, "hand_body", where.key("robot.hand_body"))
    camera_body = _string(robot, "camera_body", where.key("robot.camera_body"))
    wrist_joint = _string(robot, "wrist_joint", where.key("robot.wrist_joint"))
    wrist = next((joint for joint in joints if joint.name == wrist_joint), None)
    if wrist is None:
        raise RobotDescriptionError(f"{where.key('robot.wrist_joint')}: '{wrist_joint}' is not a joint of the file")
    if wrist.type == PRISMATIC:
        raise RobotDescriptionError(f"{where.key('robot.wrist_joint')}: '{wrist_joint}' is prismatic: the wrist "
                                    "joint turns the hand")
    start = _check_model(model_path, joints, hand_body, camera_body, where)
    behaviours = document.get("behaviours", {})
    if not isinstance(behaviours, dict) or not all(isinstance(t, dict) for t in behaviours.values()):
        raise RobotDescriptionError(f"{where.key('behaviours')}: must be tables, one per layer ([behaviours.find_hand], ...)")
    return RobotDescription(
        name=_string(robot, "name", where.key("robot.name")), path=path, model_path=model_path,
        hand_body=hand_body, camera_body=camera_body, wrist_joint=wrist_joint, camera=camera, joints=joints,
        start_positions_rad=start, behaviours=behaviours)


class _Where:
    """Names a key of the description file in an error message."""

    def __init__(self, file_name):
        self.file_name = file_name

    def key(self, dotted):
        return f"{self.file_name}: {dotted}"


def _table(parent, key, where):
    value = parent.get(key)
    if not isinstance(value, dict):
        raise RobotDescriptionError(f"{where}: missing table" if value is None else f"{where}: must be a table")
    return value


def _value(table, key, where):
    if key not in table:
        raise RobotDescriptionError(f"{where}: missing")
    return table[key]


def _string(table, key, where):
    value = _value(table, key, where)
    if not isinstance(value, str) or not value:
        raise RobotDescriptionError(f"{where}: must be a non-empty string, got {value!r}")
    return value


def _integer(table, key, where, minimum=None, maximum=None):
    value = _value(table, key, where)
    if isinstance(value, bool) or not isinstance(value, int):
        raise RobotDescriptionError(f"{where}: must be an integer, got {value!r}")
    if minimum is not None and value < minimum:
        raise RobotDescriptionError(f"{where}: must be >= {minimum}, got {value}")
    if maximum is not None and value > maximum:
        raise RobotDescriptionError(f"{where}: must be <= {maximum}, got {value}")
    return value


def _number(table, key, where, positive=False, non_negative=False):
    value = _value(table, key, where)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise RobotDescriptionError(f"{where}: must be a finite number, got {value!r}")
    if positive and value <= 0:
        raise RobotDescriptionError(f"{where}: must be > 0, got {value}")
    if non_negative and value < 0:
        raise RobotDescriptionError(f"{where}: must be >= 0, got {value}")
    return float(value)


def _camera(table, where):
    def key(name):
        return where.key(f"camera.{name}")
    width = _integer(table, "width", key("width"), minimum=1)
    height = _integer(table, "height", key("height"), minimum=1)
    camera = CameraSpec(
        width=width, height=height,
        fx=_number(table, "fx", key("fx"), positive=True), fy=_number(table, "fy", key("fy"), positive=True),
        cx=_number(table, "cx", key("cx")), cy=_number(table, "cy", key("cy")),
        rate_hz=_number(table, "rate_hz", key("rate_hz"), positive=True),
        depth_min_m=_number(table, "depth_min_m", key("depth_min_m"), positive=True),
        depth_max_m=_number(table, "depth_max_m", key("depth_max_m"), positive=True),
        projector_baseline_m=_number(table, "projector_baseline_m", key("projector_baseline_m"), positive=True))
    if not 0 <= camera.cx <= width - 1:
        raise RobotDescriptionError(f"{key('cx')}: must be inside the image [0, {width - 1}], got {camera.cx}")
    if not 0 <= camera.cy <= height - 1:
        raise RobotDescriptionError(f"{key('cy')}: must be inside the image [0, {height - 1}], got {camera.cy}")
    if camera.depth_max_m <= camera.depth_min_m:
        raise RobotDescriptionError(
            f"{key('depth_max_m')}: must be > depth_min_m ({camera.depth_min_m}), got {camera.depth_max_m}")
    return camera


def _joint(table, index, where):
    if not isinstance(table, dict):
        raise RobotDescriptionError(f"{where.key(f'joint[{index}]')}: must be a table")
    name = _string(table, "name", where.key(f"joint[{index}].name"))

    def key(field):
        return where.key(f"joint[{index}] ({name}).{field}")
    joint_type = table.get("type", REVOLUTE)
    if not isinstance(joint_type, str) or joint_type not in UNIT_KEYS:
        raise RobotDescriptionError(f"{key('type')}: must be one of {sorted(UNIT_KEYS)}, got {joint_type!r}")
    names = UNIT_KEYS[joint_type]
    _refuse_other_units(table, joint_type, key)
    prismatic = joint_type == PRISMATIC
    joint = JointSpec(
        name=name, group=_string(table, "group", key("group")), type=joint_type,
        lower_rad=_number(table, names["lower_rad"], key(names["lower_rad"])),
        upper_rad=_number(table, names["upper_rad"], key(names["upper_rad"])),
        max_speed_rad_s=_number(table, names["max_speed_rad_s"], key(names["max_speed_rad_s"]), positive=True),
        max_accel_rad_s2=_number(table, names["max_accel_rad_s2"], key(names["max_accel_rad_s2"]), positive=True),
        homing_uncertainty_rad=_number(table, names["homing_uncertainty_rad"], key(names["homing_uncertainty_rad"]),
                                       non_negative=True),
        encoder_counts_per_rev=_integer(table, "encoder_counts_per_rev", key("encoder_counts_per_rev"), minimum=1),
        gear_ratio=_number(table, "gear_ratio", key("gear_ratio"), positive=True),
        can_node_id=_integer(table, "can_node_id", key("can_node_id"), minimum=1, maximum=127),
        lead_m=_number(table, "lead_m", key("lead_m"), positive=True) if prismatic else 0.0)
    if not prismatic and "lead_m" in table:
        raise RobotDescriptionError(f"{key('lead_m')}: only a prismatic joint has a lead screw")
    lower, upper = names["lower_rad"], names["upper_rad"]
    # Sec. 5.1.1 takes, without loss of generality, lower <= 0 <= upper: zero is inside the range.
    if joint.lower_rad > 0:
        raise RobotDescriptionError(
            f"{key(lower)}: must be <= 0 (zero is inside the range), got {joint.lower_rad}")
    if joint.upper_rad < 0:
        raise RobotDescriptionError(
            f"{key(upper)}: must be >= 0 (zero is inside the range), got {joint.upper_rad}")
    if joint.upper_rad <= joint.lower_rad:
        raise RobotDescriptionError(
            f"{key(upper)}: must be > {lower} ({joint.lower_rad}), got {joint.upper_rad}")
    return joint


def _refuse_other_units(table, joint_type, key):
    """A key in another joint type's unit (e.g. lower_rad on a prismatic joint) is an error naming it."""
    for other_type, other_names in UNIT_KEYS.items():
        if other_type == joint_type:
            continue
        for field, other in other_names.items():
            if other in table and other != UNIT_KEYS[joint_type][field]:
                unit = "metres" if joint_type == PRISMATIC else "radians"
                raise RobotDescriptionError(
                    f"{key(other)}: a {joint_type} joint's values are in {unit}: use {UNIT_KEYS[joint_type][field]}")


def _check_unique(joints, field, where):
    seen = {}
    for index, joint in enumerate(joints):
        value = getattr(joint, field)
        if value in seen:
            raise RobotDescriptionError(
                f"{where.key(f'joint[{index}] ({joint.name}).{field}')}: {value!r} is already used by "
                f"joint[{seen[value]}]")
        seen[value] = index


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
