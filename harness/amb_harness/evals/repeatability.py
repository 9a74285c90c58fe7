"""amb eval repeatability: the accuracy and repeatability tests of Sec. 3.3.1 on the simulated robot
(runs/iso9283.py: ISO 9283 over the EPOS path, N = 10 repetitions as in the thesis; AMB_REPEATABILITY_N
sets it). Before homing, the hidden power-on offsets (Sec. 5.1.1) make most of the accuracy's error.

At the `ideal` level the simulated arm is rigid and has no play, and every return is to the same whole
encoder count, so after settling r is at the floor of floating point; at target reached it shows the
drives' settling window (one encoder count of each joint), and r is not comparable with the thesis's
2.91 mm, which came from play in BERT's printed joints. At `real` the joints have that play, bend
under gravity and ring (sim/arm_errors.py, the robot's simulation.toml), and r is set beside the thesis's
figure (thesis_repeatability_ratio, r / 2.91 mm).
"""
import os

from amb_harness.metrics.thesis_figures import BERT_ACCURACY_MM, BERT_REPEATABILITY_MM
from amb_harness.runs.iso9283 import measure_arm
from amb_harness.support.robot_description import load_robot_description

DESCRIPTION = "ISO 9283 repeatability (Eq. 3.1-3.5) and accuracy of the simulated arm over the EPOS path (Sec. 3.3)"
REPETITIONS = 10                      # as in the thesis


def measure(options):
    description = load_robot_description(options.robot)
    repetitions = int(os.environ.get("AMB_REPEATABILITY_N", str(REPETITIONS)))
    metrics = {"realism": options.realism, **measure_arm(description, options.seed, repetitions, options.realism)}
    metrics["thesis_bert_accuracy_mm"] = BERT_ACCURACY_MM
    if metrics["repeatability_comparable"]:
        metrics["thesis_repeatability_ratio"] = metrics["repeatability_mm"] / BERT_REPEATABILITY_MM
    return {"metrics": metrics, "peers": {}}
