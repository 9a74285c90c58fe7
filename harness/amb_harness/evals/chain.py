"""amb eval chain: the whole chain, find_hand -> centre -> hand_model -> kinematics, on seeded simulated
worlds, each layer fed only by the ones before it (firmware_host/chain through amb_core; runs/chain.py).

AMB_CHAIN_WORLDS sets the number of worlds (20; 3 with --devices), half with the wave eval's distractors;
they run in parallel (amb_harness.support.executor). With --devices, amb-host runs the chain as its own process
over the simulated robot served as devices (runs/devices.py: EPOS drives on a CAN socketpair, a live
OpenNI2 camera, the lock-step clock), and commands_outside_limits counts the moves that reached a drive
outside the exploratory limits. Each world's models folder is kept in build/results/chain/ROBOT/. Metrics
(medians over the worlds whose chain finished, unless said otherwise):
  chain_success_rate          the worlds whose chain finished every layer
  failures_by_layer           {layer: {reason: worlds}}
  truth_reads_during_chain    reads of the world's truth while any chain ran (all worlds): must be 0
  commands_outside_limits     commands the robot refused as outside the exploratory limits (all worlds)
  rms_mm_median               the hand model against the true mesh (metrics/surfel_model.py)
  model_to_mesh_rms_mm_median, off_mesh_surfel_fraction_median   the other way round: the surfels' distance
                              to the true mesh, and the share farther than 3 mm (what is not on the hand)
  axis_dir_err_deg_max_median, axis_pos_err_mm_max_median   each world's worst axis (metrics/chain.py)
  pred_err_mm_p95_median      the 95th percentile of each world's grid prediction errors
  robot_time_s_median         robot time of the whole chain (all worlds that finished)
  largest_cloud_points        the most points one frame's hand cloud held in any world (of the tracker's
                              max_points, the memory it was given)
  urdf_accepted_by_check_urdf every finished world's URDF (None where check_urdf is missing)
"""
import os
import shutil
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

from amb_harness.metrics.chain import score_chain
from amb_harness.runs.chain import run_chain
from amb_harness.runs.devices import devices_available, run_chain_on_devices
from amb_harness.support.executor import run_all
from amb_harness.support.paths import RESULTS
from amb_harness.support.robot_description import DEFAULT_ROBOT

DESCRIPTION = "the chain wave -> centre -> hand model -> kinematics on seeded worlds: success, model errors"
WORLDS = 20
DEVICE_WORLDS = 3


def world_outcome(job):
    """One world of the eval, job = (robot description path, seed, with distractors, on devices, realism)."""
    robot_file, seed, distractors, devices, realism = job
    folder = RESULTS / "chain" / realism / Path(robot_file).stem / (f"devices-{seed}" if devices else f"world-{seed}")
    if devices:
        shutil.rmtree(folder, ignore_errors=True)
        run = run_chain_on_devices(robot_file, seed, distractors, folder, score=score_chain, realism=realism)
    else:
        run = run_chain(robot_file, seed, distractors, folder, fresh=True, score=score_chain, realism=realism)
    return {"seed": seed, "distractors": distractors, "ok": run.result["ok"],
            "failed_layer": run.result["failed_layer"], "reason": run.result["reason"],
            "truth_reads": run.truth_reads_during_chain, "refused": run.refused_commands,
            "robot_time_s": run.robot_time_s, "wall_time_s": run.wall_time_s,
            "largest_cloud_points": max((run.records.get(layer, {}).get("figures", {}).get("largest_cloud_points", 0)
                                         for layer in ("hand_model", "kinematics")), default=0),
            **run.scores}


def median(outcomes, key):
    values = [o[key] for o in outcomes if o.get(key) is not None]
    return float(np.median(values)) if values else None


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    if options.devices and devices_available():
        raise SystemExit(f"amb eval chain --devices: {devices_available()}")
    worlds = int(os.environ.get("AMB_CHAIN_WORLDS", str(DEVICE_WORLDS if options.devices else WORLDS)))
    jobs = [(robot_file, options.seed * 100003 + 70000 + i, i % 2 == 1, options.devices, options.realism)
            for i in range(worlds)]
    outcomes = run_all(world_outcome, jobs, "eval chain")
    finished = [o for o in outcomes if o["ok"]]
    failures = defaultdict(Counter)
    for o in outcomes:
        if not o["ok"]:
            failures[o["failed_layer"]][o["reason"]] += 1
    urdf = [o.get("urdf_accepted_by_check_urdf") for o in finished]
    metrics = {
        "robot": robot_file,
        "realism": options.realism,
        "devices": bool(options.devices),
        "worlds": worlds,
        "worlds_with_distractors": sum(o["distractors"] for o in outcomes),
        "chain_success_rate": len(finished) / worlds,
        "failures_by_layer": {layer: dict(reasons) for layer, reasons in failures.items()},
        "truth_reads_during_chain": sum(o["truth_reads"] for o in outcomes),
        "commands_outside_limits": sum(o["refused"] for o in outcomes),
        "rms_mm_median": median(finished, "rms_mm"),
        "coverage_median": median(finished, "coverage"),
        "model_to_mesh_rms_mm_median": median(finished, "model_to_mesh_rms_mm"),
        "off_mesh_surfel_fraction_median": median(finished, "off_mesh_surfel_fraction"),
        "axis_dir_err_deg_max_median": median(finished, "axis_dir_err_deg_max"),
        "axis_pos_err_mm_max_median": median(finished, "axis_pos_err_mm_max"),
        "pred_err_mm_p95_median": median(finished, "pred_err_mm_p95"),
        "robot_time_s_median": median(finished, "robot_time_s"),
        "wall_time_s_median": median(outcomes, "wall_time_s"),
        "largest_cloud_points": max((o["largest_cloud_points"] for o in outcomes), default=0),
        "urdf_accepted_by_check_urdf": all(urdf) if urdf and None not in urdf else None,
        "worst_world": max(finished, key=lambda o: o.get("axis_pos_err_mm_max") or 0.0)["seed"] if finished else None,
    }
    return {"metrics": metrics, "peers": {}}
