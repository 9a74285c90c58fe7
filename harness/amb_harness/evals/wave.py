"""amb eval wave: LocateHandWithWave (Sec. 4.2.1) on seeded simulated scenes, half with distractors.

success: the hand is found and the detected box has IoU >= 0.5 with the true hand box (the rendered hand
mask's bounding box at rest); false positive: a confident detection (found) whose box has IoU < 0.1 with
it. Ambiguous and not-found answers are neither. AMB_WAVE_SCENES sets the number of scenes (200); the
scenes run in parallel (amb_harness.support.executor).
"""
import os

import numpy as np

from amb_harness.sim.hand_scenes import box_iou, hand_box, make_scene
from amb_harness.sim.robot import SimCamera, SimRobot
from amb_harness.support.core import amb_core
from amb_harness.support.executor import run_all
from amb_harness.support.robot_description import load_robot_description

DESCRIPTION = "LocateHandWithWave on seeded scenes (half with distractors): success, false positives, IoU"
SUCCESS_IOU = 0.5
FALSE_POSITIVE_IOU = 0.1


def locate_in(description, scene):
    """LocateHandWithWave in one scene: the behaviour's result, the true hand box (x0, y0, x1, y1) at the
    end, and how many commands the world refused."""
    with scene.world(description) as world:
        robot, camera = SimRobot(world), SimCamera(world, depth=False)
        result = amb_core.locate_hand_with_wave(robot, camera, str(description.path))
        truth = hand_box(world.frame_truth().hand_mask)
        return result, truth, robot.refused


def scene_outcome(job):
    """One scene of the eval, job = (robot description path or None, seed, with distractors, realism level)."""
    robot, seed, distractors, realism = job
    description = load_robot_description(robot)
    result, truth, refused = locate_in(description, make_scene(description, seed, distractors, realism))
    x, y, w, h = result["box"]
    return {"outcome": result["outcome"], "distractors": distractors, "episodes": len(result["episodes"]),
            "iou": box_iou((x, y, x + w, y + h), truth) if result["outcome"] == "found" else None,
            "refused": refused}


def succeeded(outcome):
    return outcome["outcome"] == "found" and outcome["iou"] >= SUCCESS_IOU


def measure(options):
    scenes = int(os.environ.get("AMB_WAVE_SCENES", "200"))
    jobs = [(options.robot, options.seed * 100003 + i, i % 2 == 1, options.realism) for i in range(scenes)]
    outcomes = run_all(scene_outcome, jobs, "eval wave")
    found = [o for o in outcomes if o["outcome"] == "found"]
    with_distractors = [o for o in outcomes if o["distractors"]]
    metrics = {
        "realism": options.realism,
        "scenes": scenes,
        "success_rate": sum(map(succeeded, outcomes)) / scenes,
        "false_positive_rate": sum(o["iou"] < FALSE_POSITIVE_IOU for o in found) / scenes,
        "mean_iou": float(np.mean([o["iou"] for o in found])) if found else None,
        "ambiguous_rate": sum(o["outcome"] == "ambiguous" for o in outcomes) / scenes,
        "not_found_rate": sum(o["outcome"] == "not_found" for o in outcomes) / scenes,
        "success_rate_with_distractors": (sum(map(succeeded, with_distractors)) / len(with_distractors)
                                          if with_distractors else None),
        "two_episode_rate": sum(o["episodes"] == 2 for o in outcomes) / scenes,
        "refused_commands": sum(o["refused"] for o in outcomes),
    }
    return {"metrics": metrics, "peers": {}}
