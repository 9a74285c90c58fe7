"""Sec. 4.3.4 and Fig. 4.12: the model predicts where the hand is for joint readings it chose by inverse
kinematics to reach a 3D grid of camera-space targets; the robot moves there and the truth is compared with
the prediction (Fig. 4.14: per-axis errors in translation and rotation)."""
import numpy as np

from amb_harness.runs.arm_motion import settle
from amb_harness.support.core import amb_core
from amb_harness.support.rotations import rotation_vector

IK_OPTIONS = amb_core.IkOptions(damping=0.02, rotation_weight_m=0.1, position_tolerance_m=1e-4,
                                rotation_tolerance_rad=1e-3, max_step=0.1, max_iterations=300)
RESTARTS = 8


def grid_targets(T_cam_hand_reference, spacing_m, steps):
    """Targets on a steps^3 grid centred on the reference hand position, with the reference orientation."""
    offsets = (np.arange(steps) - (steps - 1) / 2) * spacing_m
    targets = []
    for dx in offsets:
        for dy in offsets:
            for dz in offsets:
                target = T_cam_hand_reference.copy()
                target[:3, 3] += [dx, dy, dz]
                targets.append(target)
    return targets


def solve(chain, target, lower, upper, start, rng):
    """IK from the start readings, then from random readings within the limits. Returns (readings,
    converged): the first converged solution, or else the attempt that came nearest the target's position."""
    nearest, nearest_error = None, np.inf
    for attempt in range(RESTARTS):
        initial = start if attempt == 0 else rng.uniform(lower, upper)
        readings, converged, result = chain.inverse(target, lower, upper, initial, IK_OPTIONS)
        if converged:
            return readings, True
        if result.position_error_m < nearest_error:
            nearest, nearest_error = readings, result.position_error_m
    return nearest, False


def joints_at_limits(description, readings, lower, upper, tolerance_rad=1e-6):
    """The joints (not held still) whose readings rest on a limit."""
    return [joint.name for i, joint in enumerate(description.joints)
            if lower[i] < upper[i] and min(readings[i] - lower[i], upper[i] - readings[i]) < tolerance_rad]


def run_grid(world, model, T_hand_tracked, spacing_m=0.08, steps=3, margin_rad=0.1, seed=0):
    """Moves the arm through the grid (the neck held still); returns the per-target errors and, per target
    IK did not reach, its offset from the reference and the joints its nearest attempt left on a limit.
    T_hand_tracked: the model's hand frame (the tracker's) in the simulated hand body's frame, to read the
    truth in it."""
    chain = model.chain()
    lower, upper = model.limits_in_robot_order()
    lower, upper = lower + margin_rad, upper - margin_rad
    start = world.measured_positions()
    neck = [i for i, j in enumerate(world.description.joints) if j.group == "neck"]
    lower[neck] = upper[neck] = start[neck]
    rng = np.random.default_rng(seed)
    results = {"targets": 0, "reached": 0, "translation_m": [], "rotation_rad": [], "unreached": []}
    for target in grid_targets(model.T_cam_hand_reference, spacing_m, steps):
        results["targets"] += 1
        readings, converged = solve(chain, target, lower, upper, start, rng)
        if not converged:
            # Out of reach within the limits when the nearest attempt rests on one; else IK's failure.
            offset = target[:3, 3] - model.T_cam_hand_reference[:3, 3]
            results["unreached"].append({"offset_m": offset.round(4).tolist(),
                                         "at_limits": joints_at_limits(world.description, readings, lower, upper)})
            continue
        results["reached"] += 1
        world.command(readings)
        settle(world)
        predicted = chain.forward(world.measured_positions())
        truth = world.frame_truth().T_cam_hand @ T_hand_tracked
        results["translation_m"].append((predicted[:3, 3] - truth[:3, 3]).tolist())
        results["rotation_rad"].append(rotation_vector(predicted[:3, :3].T @ truth[:3, :3]).tolist())
    world.command(start)
    settle(world)
    return results
