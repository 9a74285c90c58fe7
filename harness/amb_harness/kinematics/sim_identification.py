"""IdentifyKinematics (the onboard behaviour, through amb_core) on the simulated robot, frame by frame."""
import amb_core

FRAME_S = 1.0 / 30.0


def joint_table(description):
    """The behaviour's view of the robot's joints, in the robot's order."""
    return [{"name": j.name, "group": j.group, "lower": j.lower_rad, "upper": j.upper_rad,
             "max_speed": j.max_speed_rad_s} for j in description.joints]


def identify(world, hand, settings, max_sim_time_s):
    """Runs the behaviour until it is done or fails; returns it with the simulated seconds it took. The
    joints are back at their initial readings afterwards."""
    start = world.time
    behaviour = amb_core.IdentifyKinematics(world.description.name, joint_table(world.description),
                                            world.measured_positions(), settings)
    while behaviour.progress == "running":
        if world.time - start > max_sim_time_s:
            raise RuntimeError(f"IdentifyKinematics: not done within {max_sim_time_s} s of simulated time")
        world.advance(FRAME_S)
        command = behaviour.observe(world.time, hand.observe(), world.measured_positions(), world.is_settled())
        if command is not None:
            world.command(*command)
    elapsed = world.time - start
    targets, speeds = behaviour.home_command()
    world.command(targets, speeds)
    settle(world)
    return behaviour, elapsed


def settle(world, timeout_s=20.0):
    """Advances the world until every joint has stopped at its target."""
    end = world.time + timeout_s
    while not world.is_settled():
        if world.time > end:
            raise RuntimeError(f"the joints did not settle within {timeout_s} s")
        world.advance(FRAME_S)
