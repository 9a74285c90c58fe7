"""amb bench sim: how fast the simulated Kinect makes frames, against MuJoCo's rendering alone.

frames_per_s is advance(1/30) + capture(): MuJoCo's render of colour and depth plus the Kinect noise
model; frames_with_truth_per_s adds frame_truth() (the segmentation render for the hand mask), which is
what generating a fixture costs. The peer, mujoco_render_only, is the same offscreen MuJoCo render of
colour and depth on the same scene without the noise model. Each figure is the median of RUNS runs of
FRAMES frames after a warm-up, all in one process on one machine.
"""
import statistics
import time

import mujoco

from amb_harness.sim import SceneOptions, SimWorld
from amb_harness.support.robot_description import load_robot_description

DESCRIPTION = "frames per second of the simulated Kinect (render + noise) vs MuJoCo's render alone"
RUNS = 7
FRAMES = 30
WARM_UP_FRAMES = 10
SCENE = SceneOptions(distractors=("periodic", "pendulum"), flicker=True)


def measure(options):
    description = load_robot_description(options.robot)
    with SimWorld(description, seed=options.seed, scene=SCENE) as world:
        world.command(world.measured_positions() + 0.2)     # a move under way, as in a fixture

        def capture():
            world.advance(1 / 30)
            world.capture()

        def capture_with_truth():
            capture()
            world.frame_truth()

        def render_only():
            world.advance(1 / 30)
            world.render_noise_free()

        rates = {name: frames_per_second(step) for name, step in
                 (("capture", capture), ("truth", capture_with_truth), ("render", render_only))}
    return {"metrics": {"frames_per_s": rates["capture"], "frames_with_truth_per_s": rates["truth"],
                        "capture_vs_render_only": rates["capture"] / rates["render"]},
            "peers": {"mujoco_render_only": {"frames_per_s": rates["render"], "version": mujoco.__version__,
                                             "threads": 1, "settings": "offscreen colour and depth render, 640x480"}}}


def frames_per_second(step):
    """The median rate of RUNS runs of FRAMES calls of step, after WARM_UP_FRAMES calls."""
    for _ in range(WARM_UP_FRAMES):
        step()
    rates = []
    for _ in range(RUNS):
        start = time.perf_counter()
        for _ in range(FRAMES):
            step()
        rates.append(FRAMES / (time.perf_counter() - start))
    return statistics.median(rates)
