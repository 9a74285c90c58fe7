"""amb eval centre: CentreHand (Algorithm 1, Sec. 4.2.2) from seeded random start poses with the hand in view.

success: the true hand centre (of the rendered hand mask's bounding box) ends within 10 px of the image
centre within 3 iterations of Algorithm 1. The behaviour itself may take up to 10 iterations, so that the
3-iteration budget of success is the eval's, not the behaviour's own cap. The simulated robot refuses (and counts) every command outside
the exploratory joint limits (Sec. 5.1.1). AMB_CENTRE_SCENES sets the number of start poses (100); the scenes run in parallel
(amb_harness.support.executor). The thesis brought the hand within 20 px in 3 steps from 6 starts (Sec. 4.3.1).
"""
import os

import numpy as np

from amb_harness.sim.hand_scenes import hand_box, make_scene
from amb_harness.sim.robot import SimCamera, SimRobot
from amb_harness.support.core import amb_core
from amb_harness.support.executor import run_all
from amb_harness.support.robot_description import load_robot_description

DESCRIPTION = "CentreHand (Algorithm 1) from random visible start poses: success within 10 px in 3 iterations"
SUCCESS_PX = 10.0
SUCCESS_ITERATIONS = 3     # the budget success is judged by ...
BEHAVIOUR_ITERATIONS = 10  # ... and the behaviour's own cap, which must not decide it


def centre_in(description, scene):
    """CentreHand in one scene: the behaviour's result, the true hand centre's distance from the image
    centre at the end (pixels; inf when the hand left the view), and the commands outside the limits."""
    with scene.world(description) as world:
        robot, camera = SimRobot(world), SimCamera(world, depth=False)
        result = amb_core.centre_hand(robot, camera, str(description.path), f"[centre]\nmax_iterations = {BEHAVIOUR_ITERATIONS}")
        box = hand_box(world.frame_truth().hand_mask)
        c = description.camera
        error = np.hypot(0.5 * (box[0] + box[2]) - c.cx, 0.5 * (box[1] + box[3]) - c.cy) if box else np.inf
        return result, float(error), robot.refused


def scene_outcome(job):
    """One start pose of the eval, job = (robot description path or None, seed, realism level)."""
    robot, seed, realism = job
    description = load_robot_description(robot)
    result, error, outside = centre_in(description, make_scene(description, seed, False, realism))
    return {"error_px": error, "iterations": result["iterations"], "centred": bool(result["centred"]),
            "outside": outside}


def measure(options):
    scenes = int(os.environ.get("AMB_CENTRE_SCENES", "100"))
    jobs = [(options.robot, options.seed * 100003 + 50000 + i, options.realism) for i in range(scenes)]
    outcomes = run_all(scene_outcome, jobs, "eval centre")
    errors = [o["error_px"] for o in outcomes]
    finite = [e for e in errors if np.isfinite(e)]
    metrics = {
        "realism": options.realism,
        "scenes": scenes,
        "success_rate": sum(o["error_px"] <= SUCCESS_PX and o["iterations"] <= SUCCESS_ITERATIONS
                            for o in outcomes) / scenes,
        "median_px_error": float(np.median(finite)) if finite else None,
        "p90_px_error": float(np.percentile(finite, 90)) if finite else None,
        "mean_iterations": float(np.mean([o["iterations"] for o in outcomes])),
        "behaviour_max_iterations": BEHAVIOUR_ITERATIONS,
        "success_max_iterations": SUCCESS_ITERATIONS,
        "centred_by_own_estimate_rate": sum(o["centred"] for o in outcomes) / scenes,
        "commands_outside_limits": sum(o["outside"] for o in outcomes),
    }
    return {"metrics": metrics, "peers": {}}
