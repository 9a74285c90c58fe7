"""amb bench flow: block-matching flow (Sec. 4.2.1) per kernel against OpenCV's DIS optical flow.

The two do different work: our block flow finds one displacement per 8x8 block by SAD full search within
R = 8 px (integer, or refined to sub-pixel), DIS a dense flow, one vector per pixel. The time ratio is kept
and labelled so (work); endpoint_error_px says what each gets for its time, on the same frames.

Timing: a real optical-flow pair (OpenCV's rubberwhale1/2 from Debian's opencv-doc, resized to 640x480 and
made grey) pushed alternately, so every push computes the flow of a real motion; without the download,
seeded noise and its shift by (3, -2) pixels stand in (noted in the metrics). Every kernel and DIS
(ULTRAFAST preset, one thread) run in turn within each repetition, so that a busy machine slows all of them
alike; each figure is the median over the repetitions after a warm-up.

Accuracy: the first frame and its warp by a known motion (ACCURACY_MOTION: a turn about the image centre and
a sub-pixel shift, bicubic), whose true flow is known at every pixel; endpoint_error_px is the median, over
the blocks at least a search radius from the border, of the distance between each method's flow at the
block's centre (DIS: the mean of the four pixels there) and the true flow there.

Allocations per frame are counted by a C++ program that replaces malloc (tests/support/allocation_counter.cpp)
over the same frames, for the integer and the sub-pixel block flow.
"""
import importlib
import subprocess
import sys
import time

import numpy as np

from amb_harness.runs.flow_workload import (
    HEIGHT, PUSHES_PER_REPETITION, RADIUS, WIDTH, allocations_per_frame, bench_frames
)
from amb_harness.support.core import amb_core

DESCRIPTION = "block-matching flow ms/frame per kernel (640x480, R = 8) against OpenCV DIS ULTRAFAST"

OPENCV_REQUIREMENT = "opencv-python-headless==4.14.0.94"

KERNELS = ("scalar", "sse2", "avx2", "neon")
REPETITIONS = 7
ACCURACY_MOTION = {"turn_deg": 1.0, "shift_px": (2.4, -1.3)}
BLOCK = 8


def ensure_opencv():
    """cv2, installed into the running environment (pinned) the first time a bench needs it."""
    try:
        return importlib.import_module("cv2")
    except ImportError:
        print(f"amb bench flow: installing the peer {OPENCV_REQUIREMENT}", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", OPENCV_REQUIREMENT], check=True,
                       stdout=sys.stderr)
        importlib.invalidate_caches()
        return importlib.import_module("cv2")


def time_block_flow(flow, frames):
    start = time.perf_counter()
    for i in range(PUSHES_PER_REPETITION):
        flow.push(frames[i % 2])
    return (time.perf_counter() - start) / PUSHES_PER_REPETITION * 1e3


def time_dis(dis, frames):
    start = time.perf_counter()
    for i in range(PUSHES_PER_REPETITION):
        dis.calc(frames[i % 2], frames[(i + 1) % 2], None)
    return (time.perf_counter() - start) / PUSHES_PER_REPETITION * 1e3


def endpoint_errors(cv2, first):
    """The median endpoint error (px) of the integer and sub-pixel block flow and of DIS against the true
    flow of first warped by ACCURACY_MOTION."""
    motion = cv2.getRotationMatrix2D((WIDTH / 2, HEIGHT / 2), ACCURACY_MOTION["turn_deg"], 1.0)
    motion[:, 2] += ACCURACY_MOTION["shift_px"]
    second = cv2.warpAffine(first, motion, (WIDTH, HEIGHT), flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT)
    by, bx = np.mgrid[0:HEIGHT // BLOCK, 0:WIDTH // BLOCK]
    cx, cy = BLOCK * bx + (BLOCK - 1) / 2, BLOCK * by + (BLOCK - 1) / 2
    true = np.stack([motion[0, 0] * cx + motion[0, 1] * cy + motion[0, 2] - cx,
                     motion[1, 0] * cx + motion[1, 1] * cy + motion[1, 2] - cy], axis=-1)
    margin = RADIUS + BLOCK
    inner = (cx > margin) & (cx < WIDTH - margin) & (cy > margin) & (cy < HEIGHT - margin)
    found = {}
    for name, subpixel in (("block_flow", "none"), ("block_flow_subpixel", "equiangular")):
        flow = amb_core.BlockFlow(WIDTH, HEIGHT, RADIUS, subpixel=subpixel)
        flow.push(first)
        flow.push(second)
        found[name] = np.stack([flow.motions["dx"], flow.motions["dy"]], axis=-1)
    dense = cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_ULTRAFAST).calc(first, second, None)
    centre = BLOCK // 2 - 1
    found["dis_ultrafast"] = dense.reshape(HEIGHT // BLOCK, BLOCK, WIDTH // BLOCK, BLOCK, 2)[
        :, centre:centre + 2, :, centre:centre + 2].mean(axis=(1, 3))
    return {name: float(np.median(np.linalg.norm(flow - true, axis=-1)[inner])) for name, flow in found.items()}


def measure(options):
    cv2 = ensure_opencv()
    cv2.setNumThreads(1)
    frames, source = bench_frames()
    kernels = [k for k in KERNELS if amb_core.flow_kernel_available(k)]
    flows = {k: amb_core.BlockFlow(WIDTH, HEIGHT, RADIUS, kernel=k) for k in kernels}
    refined = amb_core.BlockFlow(WIDTH, HEIGHT, RADIUS, kernel="auto", subpixel="equiangular")
    dis = cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_ULTRAFAST)

    runs = {name: [] for name in [*kernels, "refined", "dis"]}
    for repetition in range(REPETITIONS + 1):  # the first is the warm-up
        times = {k: time_block_flow(flows[k], frames) for k in kernels}
        times["refined"] = time_block_flow(refined, frames)
        times["dis"] = time_dis(dis, frames)
        if repetition:
            for name, value in times.items():
                runs[name].append(value)
    median = {name: float(np.median(values)) for name, values in runs.items()}
    fastest = "avx2" if "avx2" in kernels else kernels[-1]
    metrics = {
        "ms_per_frame": {k: (median[k] if k in kernels else None) for k in KERNELS},
        "ms_per_frame_subpixel": median["refined"],
        "dis_ultrafast_ms": median["dis"],
        f"dis_ultrafast_over_{fastest}": median["dis"] / median[fastest],
        "allocations_per_frame": allocations_per_frame(frames, "auto", "none"),
        "allocations_per_frame_subpixel": allocations_per_frame(frames, "auto", "equiangular"),
        "endpoint_error_px": endpoint_errors(cv2, frames[0]),
        "accuracy_motion": ACCURACY_MOTION,
        "work": {"block_flow": f"one displacement per {BLOCK}x{BLOCK} block, SAD full search within {RADIUS} px",
                 "dis_ultrafast": "dense: one flow vector per pixel"},
        "frame_size": f"{WIDTH}x{HEIGHT}",
        "radius_px": RADIUS,
        "repetitions": REPETITIONS,
        "frames": source,
    }
    peers = {"opencv_dis_ultrafast": {"ms_per_frame": median["dis"], "version": cv2.__version__, "threads": 1,
                                      "settings": "DISOPTICAL_FLOW_PRESET_ULTRAFAST", "work": "dense per-pixel flow"}}
    return {"metrics": metrics, "peers": peers}
