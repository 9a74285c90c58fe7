"""Fig. 4.1, 4.2, 4.3 and 4.11 of Sec. 4.2.1-4.3.1, redrawn from runs of the simulated robot.

One LocateHandWithWave on a scene with distractors and flickering light, recorded and replayed through
libcore (runs/wave_recording.py), gives the block flow while the wrist moves fastest (Fig. 4.1), the NCC of
the best hand block against delay (Fig. 4.2) and the NCC map with the matching blocks and the hand's box
(Fig. 4.3). CentreHand from six start poses, as in Sec. 4.3.1, gives the centring paths (Fig. 4.11): the
hand's centre as the robot measured it before each step, and where the true centre ended.
"""
from pathlib import Path

from amb_harness.drawing.hand_finding import draw_centring_paths, draw_flow_field, draw_ncc_against_delay, draw_ncc_map
from amb_harness.runs.hand_finding import centring_path, record_location
from amb_harness.support.behaviour_settings import behaviour_settings
from amb_harness.support.executor import run_all
from amb_harness.support.robot_description import load_robot_description

EPISODE_SEED = 2                        # a scene with a sliding box, a pendulum and flicker
PATH_SEEDS = tuple(range(60000, 60006))  # six start poses for Fig. 4.11, as the thesis had


def draw(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    description = load_robot_description()
    config = behaviour_settings(description)["find_hand"]
    location, replay, truth = record_location(description, config, EPISODE_SEED)
    paths = run_all(centring_path, [(None, seed) for seed in PATH_SEEDS], "figure 4.11")
    written = [out_dir / "fig_4_1_flow_field.png", out_dir / "fig_4_2_ncc_against_delay.png",
               out_dir / "fig_4_3_ncc_map.png", out_dir / "fig_4_11_centring_paths.png"]
    draw_flow_field(replay, location, written[0])
    draw_ncc_against_delay(replay, location, config, written[1])
    draw_ncc_map(replay.grey[-1], location, truth, config["lambda_hand"], written[2])
    draw_centring_paths(paths, description.camera, written[3])
    return written


