"""Test motions of the arm after a chain run, for measuring the hand's tracking: the harness moves the
joints (as an experimenter would) and keeps every frame with the truth of it. The behaviours' own motions
are the chain's (runs/chain.py); these only exercise what they built."""
from dataclasses import dataclass

import numpy as np

ARM_MOVE_RAD = 0.06
ARM_SPEED_RAD_S = 0.15


@dataclass
class RecordedFrame:
    depth_mm: np.ndarray
    rgb: np.ndarray
    time_s: float
    T_cam_hand: np.ndarray   # the truth


def grab_frame(world):
    """The world's next frame with the true hand pose of it."""
    frame = world.capture()
    return RecordedFrame(frame.depth_mm, frame.rgb, frame.time_s, world.frame_truth().T_cam_hand)


def move_and_record(world, target, speeds):
    """Frames at the camera rate while the joints move to target (readings) at speeds, until they settle."""
    dt = 1.0 / world.description.camera.rate_hz
    world.command(target, speeds)
    frames = []
    while not world.is_settled():
        world.advance(dt)
        frames.append(grab_frame(world))
    return frames


def record_arm_motion(world, joint_names):
    """Frames while the named joints each turn by ARM_MOVE_RAD, moving the hand a few centimetres."""
    target = world.measured_positions()
    for name in joint_names:
        target[world.description.joint_names.index(name)] += ARM_MOVE_RAD
    return move_and_record(world, target, np.full(len(target), ARM_SPEED_RAD_S))


def settle(world, timeout_s=20.0):
    """Advances the world by camera periods until every joint has stopped at its target."""
    dt = 1.0 / world.description.camera.rate_hz
    end = world.time_s + timeout_s
    world.advance(dt)
    while not world.is_settled():
        if world.time_s > end:
            raise RuntimeError(f"the joints did not settle within {timeout_s} s")
        world.advance(dt)
