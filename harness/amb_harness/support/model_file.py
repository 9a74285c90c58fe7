"""The kinematic model's JSON (schema 1, written by firmware_host/models) as libcore's chain.

The file holds the zero-reference model in camera space: joints in chain order from the camera to the hand,
each with the reading (robot order) that drives it, and the hand's pose at the reference readings.
"""
import json
from dataclasses import dataclass

import numpy as np

from amb_harness.support.core import amb_core

SCHEMA = 1
KIND = "amb.kinematic_model"


class ModelFileError(ValueError):
    """A model file that cannot be used; the message names the file and the key."""


@dataclass
class KinematicModelFile:
    robot: str
    joints: list            # dicts as in the file, chain order
    T_cam_hand_reference: np.ndarray

    @property
    def joint_count(self):
        return len(self.joints)

    def names_in_robot_order(self):
        return [j["name"] for j in sorted(self.joints, key=lambda j: j["robot_joint"])]

    def limits_in_robot_order(self):
        ordered = sorted(self.joints, key=lambda j: j["robot_joint"])
        return np.array([j["lower"] for j in ordered]), np.array([j["upper"] for j in ordered])

    def reference_readings(self):
        return np.array([j["reference_position"] for j in sorted(self.joints, key=lambda j: j["robot_joint"])])

    def chain(self):
        """libcore's chain of this model (forward and inverse kinematics, DH)."""
        chain = amb_core.Chain(self.joint_count)
        chain.set([amb_core.Joint(j["type"], j["robot_joint"], np.asarray(j["direction"], float),
                                  np.asarray(j["point"], float), j["reference_position"]) for j in self.joints],
                  self.T_cam_hand_reference)
        return chain


def load_model(path):
    name = getattr(path, "name", str(path))
    try:
        with open(path, encoding="utf-8") as file:
            document = json.loads(file.read())
    except (OSError, json.JSONDecodeError) as error:
        raise ModelFileError(f"{name}: {error}") from error
    except UnicodeDecodeError as error:
        raise ModelFileError(f"{name}: not UTF-8 text (byte {error.start})") from error
    except RecursionError as error:
        raise ModelFileError(f"{name}: nested too deeply") from error
    if not isinstance(document, dict) or document.get("schema") != SCHEMA or document.get("kind") != KIND:
        raise ModelFileError(f"{name}: schema/kind: not a schema {SCHEMA} {KIND} file")
    if "joints" not in document:
        raise ModelFileError(f"{name}: joints: missing")
    joints = document["joints"]
    if not isinstance(joints, list) or not all(isinstance(joint, dict) for joint in joints):
        raise ModelFileError(f"{name}: joints: must be a list of objects")
    for i, joint in enumerate(joints):
        for key in ("name", "type", "robot_joint", "direction", "point", "reference_position", "lower", "upper"):
            if key not in joint:
                raise ModelFileError(f"{name}: joints[{i}].{key}: missing")
    try:
        hand = np.asarray(document.get("T_cam_hand_reference"), float)
    except (TypeError, ValueError):
        hand = np.zeros(0)
    if hand.shape != (4, 4):
        raise ModelFileError(f"{name}: T_cam_hand_reference: must be 4x4")
    return KinematicModelFile(robot=document.get("robot", ""), joints=joints, T_cam_hand_reference=hand)
