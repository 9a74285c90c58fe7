"""Layer 2: the simulated robot finds its hand by waving it (Sec. 4.2.1) among distractors and brings it to
the centre of its view (Algorithm 1, Sec. 4.2.2). Draws the first wave's NCC map (as Fig. 4.3) and the
centring path over the last image (as Fig. 4.11) with the figures' own functions."""
import time

import numpy as np

from amb_harness.demo import Figure
from amb_harness.figures.hand_finding import draw_centring_paths, draw_ncc_map, path_of
from amb_harness.hand_scenes import box_iou, hand_box, make_scene
from amb_harness.robot_description import load_robot_description
from amb_harness.sim import SimWorld
from amb_harness.behaviours import behaviour_settings
from amb_harness.sim_robot import SimRobot
from amb_harness.wave_recording import RecordingCamera, episode_capacity

TITLE = "find and centre the hand"
SCENE_SEED = 2          # a scene with a sliding box, a pendulum and flickering light


def run(context):
    import amb_core
    description = load_robot_description()
    config = behaviour_settings(description)["find_hand"]
    scene = make_scene(description, SCENE_SEED, distractors=True)
    started = time.perf_counter()
    with SimWorld(description, seed=scene.seed, scene=scene.scene, start_positions=scene.start_positions) as world:
        truth_at_start = hand_box(world.frame_truth().hand_mask)
        camera = RecordingCamera(world, episode_capacity(config, description.camera.rate_hz))
        result = amb_core.centre_hand(SimRobot(world), camera, str(description.path))
        path = path_of(result, world)
        last_image = amb_core.grey_from_rgb(camera.last.rgb)
    elapsed = time.perf_counter() - started

    first = result["locations"][0]
    ncc_map = context["out"] / "find_and_centre_ncc_map.png"
    centring = context["out"] / "find_and_centre_path.png"
    draw_ncc_map(camera.grey[first["episodes"][0]["frames"]], first, truth_at_start, config["lambda_hand"], ncc_map)
    draw_centring_paths([path], description.camera, centring, background=last_image)
    context["artifacts"] += [ncc_map, centring]

    c = description.camera
    x, y, w, h = first["box"]
    iou = box_iou((x, y, x + w, y + h), truth_at_start) if first["outcome"] == "found" else None
    error = float(np.hypot(path["true_end"][0] - c.cx, path["true_end"][1] - c.cy)) if path["true_end"] else None
    return [
        Figure(TITLE, "distractors", ", ".join(scene.scene.distractors) + (", flicker" if scene.scene.flicker else "")),
        Figure(TITLE, "first location", f"{first['outcome']} ({first['reason']})"),
        Figure(TITLE, "wave episodes of the first location", len(first["episodes"])),
        Figure(TITLE, "IoU of the hand box with the truth", round(iou, 3) if iou is not None else None),
        Figure(TITLE, "centring iterations (Algorithm 1)", result["iterations"]),
        Figure(TITLE, "true hand centre from the image centre", round(error, 1) if error is not None else None, "px"),
        Figure(TITLE, "centred by its own estimate", result["centred"]),
        Figure(TITLE, "finding and centring took", round(elapsed, 1), "s"),
    ]
