"""IdentifyKinematics (the onboard behaviour, through amb_core) on the simulated robot, frame by frame."""
import numpy as np

import amb_core

FRAME_S = 1.0 / 30.0


def joint_table(joints):
    """The behaviour's view of the given joints (JointSpec, in the robot's order)."""
    return [{"name": j.name, "group": j.group, "lower": j.lower_rad, "upper": j.upper_rad,
             "max_speed": j.max_speed_rad_s} for j in joints]


def identify(world, hand, settings, max_sim_time_s, joint_names=None):
    """Runs the behaviour until it is done or fails; returns it with the simulated seconds it took. The
    joints are back at their initial readings afterwards. joint_names: the joints to identify (default
    all), the others held at their initial readings; the behaviour's joint indices then count these alone."""
    description = world.description
    swept = [i for i, j in enumerate(description.joints) if joint_names is None or j.name in joint_names]
    if joint_names is not None and len(swept) != len(set(joint_names)):
        raise ValueError(f"identify: joint_names {sorted(joint_names)} are not all joints of {description.name}")
    start = world.time
    held = world.measured_positions()
    behaviour = amb_core.IdentifyKinematics(description.name, joint_table([description.joints[i] for i in swept]),
                                            held[swept], settings)

    def send(targets, speeds):
        all_targets = held.copy()
        all_speeds = np.array([j.max_speed_rad_s for j in description.joints])
        all_targets[swept], all_speeds[swept] = targets, speeds
        world.command(all_targets, all_speeds)

    while behaviour.progress == "running":
        if world.time - start > max_sim_time_s:
            raise RuntimeError(f"IdentifyKinematics: not done within {max_sim_time_s} s of simulated time")
        world.advance(FRAME_S)
        pose = hand.observe()
        command = behaviour.observe(world.time, pose, world.measured_positions()[swept], world.is_settled(),
                                    hand.converged)
        if command is not None:
            send(*command)
    elapsed = world.time - start
    send(*behaviour.home_command())
    settle(world)
    return behaviour, elapsed


def settle(world, timeout_s=20.0):
    """Advances the world until every joint has stopped at its target."""
    end = world.time + timeout_s
    while not world.is_settled():
        if world.time > end:
            raise RuntimeError(f"the joints did not settle within {timeout_s} s")
        world.advance(FRAME_S)
