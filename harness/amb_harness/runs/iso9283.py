"""The ISO 9283 accuracy and repeatability procedure of Sec. 3.3.1 on the simulated robot, every move over
the EPOS path (EposRobot, the CANopen master, driving simulated EPOS nodes whose motors are the world's
joints), the hand's position from the world's ground truth.

Repeatability (Eq. 3.1-3.5): the arm is commanded to a mark pose, then N times to another pose and back,
slowly, given time to settle; r = l_bar + 3 sigma of the N hand positions at the mark pose; also of the
positions at the moment the drives report the target reached (statusword bit 10), before the time to
settle. Accuracy: the distance between where the hand is and where the robot's nominal kinematics put it
at the commanded angles, the largest over the mark and the other poses.
"""
import mujoco
import numpy as np

from amb_harness.sim import SimWorld
from amb_harness.sim.epos_robot import start_epos_robot
from amb_harness.support.robot_description import exploratory_limits

SLOW_SPEED_FRACTION = 0.2             # of each joint's max speed: the hand well under 5 cm/s
SETTLE_S = 0.5                        # held still after settling, before the hand is measured
AWAY_RAD = (0.15, 0.35)               # how far each arm joint moves away from the mark pose, either way
SETTLE_TIMEOUT_S = 30.0


def repeatability(points):
    """r = l_bar + 3 sigma (Eq. 3.1) of N >= 2 positions (N x 3): l_j, the distance of each from their mean
    (Eq. 3.3, 3.4), l_bar their mean (Eq. 3.2), sigma their sample standard deviation (Eq. 3.5).
    Returns (r, l_bar, sigma) in the points' unit."""
    points = np.asarray(points, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) < 2:
        raise ValueError(f"repeatability: expected N >= 2 positions (N x 3), got shape {points.shape}")
    distances = np.linalg.norm(points - points.mean(axis=0), axis=1)     # Eq. 3.3, 3.4
    mean_distance = distances.mean()                                    # Eq. 3.2
    sigma = np.sqrt(np.sum((distances - mean_distance) ** 2) / (len(points) - 1))  # Eq. 3.5
    return mean_distance + 3.0 * sigma, mean_distance, sigma             # Eq. 3.1


def true_hand_position(world):
    """Where the hand is (metres, base frame), from the world's ground truth."""
    truth = world.frame_truth()
    return (truth.T_base_cam @ truth.T_cam_hand)[:3, 3]


def nominal_hand_position(world, angles_rad):
    """Where the robot's nominal kinematics put the hand (metres, base frame) at angles_rad, taking its own
    angles for true ones as it must before homing."""
    data = mujoco.MjData(world.model)
    for joint, angle in zip(world.description.joints, angles_rad):
        data.qpos[world.model.joint(joint.name).qposadr[0]] = angle
    mujoco.mj_kinematics(world.model, data)
    return data.xpos[world.model.body(world.description.hand_body).id].copy()


def move_until_target_reached(robot, targets, speeds):
    robot.command_positions(list(targets), speeds)
    robot.wait_until_settled(SETTLE_TIMEOUT_S)


def settle(robot):
    robot.run_until(robot.now_s() + SETTLE_S)


def away_pose(description, mark, rng):
    """The mark pose with every arm joint moved 0.15-0.35 rad either way, within the exploratory space."""
    pose = np.array(mark)
    for i, joint in enumerate(description.joints):
        if joint.group == "arm":
            lower, upper = exploratory_limits(joint)
            pose[i] = np.clip(mark[i] + rng.choice((-1.0, 1.0)) * rng.uniform(*AWAY_RAD), lower, upper)
    return pose


def measure_arm(description, seed, repetitions, realism="ideal"):
    """The repeatability and accuracy procedure on a world drawn from seed, at the realism level given;
    distances in millimetres."""
    if repetitions < 2:
        raise ValueError(f"repeatability: at least 2 repetitions are needed (Eq. 3.5), got {repetitions}")
    rng = np.random.default_rng(seed)
    with SimWorld(description, seed=seed, realism=realism) as world:
        robot = start_epos_robot(world)
        speeds = [SLOW_SPEED_FRACTION * joint.max_speed_rad_s for joint in description.joints]
        start, _ = robot.read_positions()
        limits = [exploratory_limits(joint) for joint in description.joints]
        mark = np.clip(start, [lower for lower, _ in limits], [upper for _, upper in limits])
        nominal_mark = nominal_hand_position(world, mark)
        marks, marks_at_target_reached, aways, accuracy_errors = [], [], [], []
        for _ in range(repetitions):
            away = away_pose(description, mark, rng)
            move_until_target_reached(robot, away, speeds)
            settle(robot)
            aways.append(true_hand_position(world))
            accuracy_errors.append(np.linalg.norm(aways[-1] - nominal_hand_position(world, away)))
            move_until_target_reached(robot, mark, speeds)
            marks_at_target_reached.append(true_hand_position(world))
            settle(robot)
            marks.append(true_hand_position(world))
            accuracy_errors.append(np.linalg.norm(marks[-1] - nominal_mark))
        r, mean_distance, sigma = repeatability(marks)
        return {
            "repetitions": repetitions,
            "repeatability_mm": float(1e3 * r),
            "repeatability_comparable": realism == "real",   # only joints with play (see above)
            "mean_distance_mm": float(1e3 * mean_distance),
            "sigma_mm": float(1e3 * sigma),
            "repeatability_at_target_reached_mm": float(1e3 * repeatability(marks_at_target_reached)[0]),
            "mean_move_away_mm": float(1e3 * np.mean(np.linalg.norm(np.subtract(aways, np.mean(marks, axis=0)),
                                                                   axis=1))),
            "accuracy_mm": float(1e3 * max(accuracy_errors)),
            "halted": robot.halted,
            "bus_syncs": robot.statistics()["syncs"],
            "simulated_s": world.time_s,
        }
