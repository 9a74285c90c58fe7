"""amb bench box: the box tracker's speed on one core, and DIRECT-L against NLopt's DIRECT-L.

A bend of Box B's top arm is recorded in the box scene (640x480 colour frames at 15 Hz). Per frame, as a
hinge test runs it: the onboard frame preparation (Gaussian smoothing, Sobel, Canny, hue-saturation) and
one planar tracking step (Sec. 6.4.4.4, DIRECT-L with at most 300 evaluations, ending sooner once its best
state's rectangle is 3^-4 of the search box); the full 7-dimensional step is timed as well. Each figure is
the median of REPETITIONS runs over the frames after a warm-up, the process pinned to one core. Allocations
per frame are counted by a C++ program that replaces malloc over the same frames (the tracker's, planar and
full, which must be 0, and OpenCV's inside the preparation, reported as they are).

DIRECT-L against NLopt (pinned below, installed into build/peers/ on first use): on the standard test
functions each stops at Gablonsky and Kelley's accuracy (0.01% of the minimum) and the evaluations they
needed are compared; on the tracking objective (boxfit of the step, from the previous frame's state, over
the planar search box) a reference optimum is the best either finds with 3000 evaluations, and both then
count the evaluations to come within 1e-3 of it.
"""
import importlib
import math
import os
import sys
import time

import numpy as np

from amb_harness.runs.box_trial import PLANAR
from amb_harness.runs.box_workload import FULL_STEP, PLANAR_STEP, allocations, record_bend
from amb_harness.support.core import amb_core
from amb_harness.support.peers import install_peer

DESCRIPTION = "box tracker ms/frame on one core (640x480, edges included) and DIRECT-L against NLopt's"
NLOPT_REQUIREMENT = "nlopt==2.11.0"
REPETITIONS = 5
TRACKING_FRAMES = (6, 12, 18, 24, 30)     # of the recording, for the tracking objective
REFERENCE_EVALUATIONS = 3000
TRACKING_TOLERANCE = 1e-3


def import_nlopt():
    """nlopt (pinned), installed into build/peers/nlopt the first time the bench needs it."""
    folder = str(install_peer(NLOPT_REQUIREMENT, "nlopt", "bench box"))
    if folder not in sys.path:
        sys.path.append(folder)  # after .venv, so the project's numpy is the one imported
    return importlib.import_module("nlopt")


def standard_functions():
    """(name, f, lower, upper, minimum) of Dixon and Szego's functions, as Jones et al. report DIRECT on."""
    def branin(x):
        a = x[1] - 5.1 / (4 * math.pi ** 2) * x[0] ** 2 + 5 / math.pi * x[0] - 6
        return a * a + 10 * (1 - 1 / (8 * math.pi)) * math.cos(x[0]) + 10

    a = np.array([[4, 4, 4, 4], [1, 1, 1, 1], [8, 8, 8, 8], [6, 6, 6, 6], [3, 7, 3, 7], [2, 9, 2, 9], [5, 5, 3, 3],
                  [8, 1, 8, 1], [6, 2, 6, 2], [7, 3.6, 7, 3.6]], float)
    c = np.array([0.1, 0.2, 0.2, 0.4, 0.4, 0.6, 0.3, 0.7, 0.5, 0.5])

    def shekel(m):
        return lambda x: -float(np.sum(1.0 / (c[:m] + np.sum((np.asarray(x) - a[:m]) ** 2, axis=1))))

    alpha = np.array([1.0, 1.2, 3.0, 3.2])
    a3 = np.array([[3, 10, 30], [0.1, 10, 35], [3, 10, 30], [0.1, 10, 35]])
    p3 = np.array([[0.3689, 0.1170, 0.2673], [0.4699, 0.4387, 0.7470], [0.1091, 0.8732, 0.5547], [0.03815, 0.5743, 0.8828]])
    a6 = np.array([[10, 3, 17, 3.5, 1.7, 8], [0.05, 10, 17, 0.1, 8, 14], [3, 3.5, 1.7, 10, 17, 8], [17, 8, 0.05, 10, 0.1, 14]])
    p6 = np.array([[0.1312, 0.1696, 0.5569, 0.0124, 0.8283, 0.5886], [0.2329, 0.4135, 0.8307, 0.3736, 0.1004, 0.9991],
                   [0.2348, 0.1451, 0.3522, 0.2883, 0.3047, 0.6650], [0.4047, 0.8828, 0.8732, 0.5743, 0.1091, 0.0381]])

    def hartman(a_, p_):
        return lambda x: -float(np.sum(alpha * np.exp(-np.sum(a_ * (np.asarray(x) - p_) ** 2, axis=1))))

    def goldstein_price(x):
        u, v = x
        return ((1 + (u + v + 1) ** 2 * (19 - 14 * u + 3 * u * u - 14 * v + 6 * u * v + 3 * v * v))
                * (30 + (2 * u - 3 * v) ** 2 * (18 - 32 * u + 12 * u * u + 48 * v - 36 * u * v + 27 * v * v)))

    return [("branin", branin, [-5, 0], [10, 15], 0.397887357729739),
            ("goldstein_price", goldstein_price, [-2, -2], [2, 2], 3.0),
            ("shekel5", shekel(5), [0] * 4, [10] * 4, -10.1531996790582),
            ("shekel7", shekel(7), [0] * 4, [10] * 4, -10.4029405668187),
            ("shekel10", shekel(10), [0] * 4, [10] * 4, -10.5364098166920),
            ("hartman3", hartman(a3, p3), [0] * 3, [1] * 3, -3.86278214782076),
            ("hartman6", hartman(a6, p6), [0] * 6, [1] * 6, -3.32236801141551)]


def run_ours(f, lower, upper, budget, stop):
    result = amb_core.DirectL(len(lower), budget).minimise(f, np.array(lower, float), np.array(upper, float), budget,
                                                           stop_value=stop)
    return result["evaluations"], result["value"]


def run_nlopt(nlopt, f, lower, upper, budget, stop):
    count = [0]

    def counted(x, grad):
        count[0] += 1
        return float(f(x))

    opt = nlopt.opt(nlopt.GN_DIRECT_L, len(lower))
    opt.set_lower_bounds(list(map(float, lower)))
    opt.set_upper_bounds(list(map(float, upper)))
    opt.set_min_objective(counted)
    opt.set_maxeval(budget)
    if stop > -math.inf:
        opt.set_stopval(stop)
    opt.optimize([0.5 * (a + b) for a, b in zip(lower, upper)])
    return count[0], opt.last_optimum_value()


def time_frames(session, frames, start, options):
    """Median ms per frame of preparation and of tracking over REPETITIONS runs (after a warm-up), and of the
    CPU time of both (which other processes on a shared machine do not inflate)."""
    prepare_runs, track_runs, cpu_runs, evaluations = [], [], [], []
    for repetition in range(REPETITIONS + 1):
        T, angles = start["T_cam_box"], start["hinge_angles"]
        prepare_s = track_s = 0.0
        cpu_began = time.process_time()
        for rgb in frames:
            began = time.perf_counter()
            prepared = session.preparer.prepare(rgb)
            prepared_at = time.perf_counter()
            step = session.tracker.track(session.model, prepared, T, angles, **options)
            track_s += time.perf_counter() - prepared_at
            prepare_s += prepared_at - began
            T, angles = step["T_cam_box"], step["hinge_angles"]
            if repetition:
                evaluations.append(step["evaluations"])
        if repetition:
            prepare_runs.append(1e3 * prepare_s / len(frames))
            track_runs.append(1e3 * track_s / len(frames))
            cpu_runs.append(1e3 * (time.process_time() - cpu_began) / len(frames))
    return (float(np.median(prepare_runs)), float(np.median(track_runs)), float(np.median(cpu_runs)),
            float(np.mean(evaluations)))


def tracking_objective_comparison(nlopt, session, frames, tracked):
    """Evaluations of ours and NLopt's DIRECT-L to come within TRACKING_TOLERANCE of the step's optimum."""
    options = dict(mode="planar", planar_hinge=0, max_translation_m=PLANAR["max_translation_m"],
                   max_rotation_rad=PLANAR["max_rotation_rad"], max_hinge_change_rad=PLANAR["max_hinge_change_rad"],
                   max_evaluations=PLANAR["max_evaluations"])
    upper = [options["max_translation_m"]] * 2 + [options["max_rotation_rad"], options["max_hinge_change_rad"]]
    lower = [-u for u in upper]
    ours_total = theirs_total = 0
    differences = []
    for index in TRACKING_FRAMES:
        prepared = session.preparer.prepare(frames[index])
        T, angle = tracked[index - 1]

        def objective(x):
            return -session.tracker.motion_fitness(session.model, prepared, T, np.array([angle]), np.asarray(x, float),
                                                   options)["box"]

        reference = min(run_ours(objective, lower, upper, REFERENCE_EVALUATIONS, -math.inf)[1],
                        run_nlopt(nlopt, objective, lower, upper, REFERENCE_EVALUATIONS, -math.inf)[1])
        ours, ours_value = run_ours(objective, lower, upper, REFERENCE_EVALUATIONS, reference + TRACKING_TOLERANCE)
        theirs, theirs_value = run_nlopt(nlopt, objective, lower, upper, REFERENCE_EVALUATIONS, reference + TRACKING_TOLERANCE)
        ours_total += ours
        theirs_total += theirs
        differences.append(abs(ours_value - theirs_value))
    return ours_total, theirs_total, max(differences)


def measure(options):
    nlopt = import_nlopt()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})   # one core
    frames, session, result = record_bend()
    start = result.start_state
    planar, full = PLANAR_STEP, FULL_STEP
    prepare_ms, track_ms, cpu_ms, evaluations = time_frames(session, frames, start, planar)
    _, full_track_ms, _, full_evaluations = time_frames(session, frames, start, full)
    prepare_allocations, track_allocations, full_track_allocations = allocations(session, frames, start, planar, full)

    functions, ratios, same = {}, [], True
    for name, f, lower, upper, minimum in standard_functions():
        stop = minimum + 1e-4 * abs(minimum)
        ours, ours_value = run_ours(f, lower, upper, 20000, stop)
        theirs, theirs_value = run_nlopt(nlopt, f, lower, upper, 20000, stop)
        same = same and ours_value <= stop and theirs_value <= stop
        functions[name] = {"evaluations": ours, "nlopt_evaluations": theirs, "value": ours_value, "nlopt_value": theirs_value}
        ratios.append(ours / theirs)
    tracked = [(T, a) for T, a in result.tracked]
    ours_tracking, theirs_tracking, worst_difference = tracking_objective_comparison(nlopt, session, frames, tracked)
    metrics = {
        "ms_per_frame": prepare_ms + track_ms,
        "prepare_ms_per_frame": prepare_ms,
        "track_ms_per_frame": track_ms,
        "cpu_ms_per_frame": cpu_ms,
        "full_track_ms_per_frame": full_track_ms,
        "evals_per_frame": evaluations,
        "full_evals_per_frame": full_evaluations,
        "allocations_per_frame": track_allocations,
        "allocations_per_frame_full": full_track_allocations,
        "prepare_allocations_per_frame": prepare_allocations,
        "direct_l": functions,
        "evals_ratio": float(np.exp(np.mean(np.log(ratios)))),
        "same_optimum": same,
        "tracking_evals_ratio": ours_tracking / theirs_tracking,
        "tracking_value_difference": worst_difference,
        "frames": len(frames),
        "frame_size": f"{session.camera[4]}x{session.camera[5]}",
        "repetitions": REPETITIONS,
    }
    peers = {"nlopt_direct_l": {"version": nlopt.__version__, "threads": 1, "settings": "GN_DIRECT_L, stopval and maxeval as ours",
                                "evaluations": {k: v["nlopt_evaluations"] for k, v in functions.items()},
                                "tracking_evaluations": theirs_tracking}}
    return {"metrics": metrics, "peers": peers}
