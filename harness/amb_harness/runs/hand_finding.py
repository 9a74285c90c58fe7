"""Hand finding runs on the simulated robot for the figures: one recorded LocateHandWithWave, and CentreHand's
centring paths."""
from amb_harness.runs.wave_recording import GreyKeepingCamera, episode_capacity, replay_first_episode
from amb_harness.sim.hand_scenes import hand_box, make_scene
from amb_harness.sim.robot import SimCamera, SimRobot
from amb_harness.support.core import amb_core
from amb_harness.support.robot_description import load_robot_description


def record_location(description, config, seed):
    """LocateHandWithWave on the scene of `seed` (with distractors): its result, the replay of its first
    episode and the true hand box (x0, y0, x1, y1) at the end."""
    scene = make_scene(description, seed, distractors=True)
    with scene.world(description) as world:
        camera = GreyKeepingCamera(world, episode_capacity(config, description.camera.rate_hz))
        location = amb_core.locate_hand_with_wave(SimRobot(world), camera, str(description.path))
        truth = hand_box(world.frame_truth().hand_mask)
    if location["outcome"] != "found":
        raise RuntimeError(f"figure scene {seed}: the hand was not found: {location['reason']}")
    return location, replay_first_episode(config, camera, location), truth


def centring_path(job):
    """CentreHand from the start pose of job = (robot description path or None, seed): the hand's centre
    as measured by each LocateHandWithWave, and the true centre at the end."""
    robot, seed = job
    description = load_robot_description(robot)
    scene = make_scene(description, seed, distractors=False)
    with scene.world(description) as world:
        result = amb_core.centre_hand(SimRobot(world), SimCamera(world, depth=False), str(description.path))
        return path_of(result, world)


def path_of(result, world):
    """A CentreHand result as a centring path of Fig. 4.11: the hand's centre as measured by each
    LocateHandWithWave, and the true centre in `world` (where the result ended; None out of view)."""
    box = hand_box(world.frame_truth().hand_mask)
    return {"measured": [location["centre"] for location in result["locations"] if location["outcome"] == "found"],
            "true_end": (0.5 * (box[0] + box[2]), 0.5 * (box[1] + box[3])) if box else None,
            "iterations": result["iterations"]}
