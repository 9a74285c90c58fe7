"""The block flow's bench workload: two 640x480 grey frames (OpenCV's RubberWhale pair, or seeded noise), and the
C++ program that counts allocations per push, run on them (amb bench flow, amb bench footprint)."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

from amb_harness.support.core import amb_core
from amb_harness.support.opencv_samples import SampleUnavailable, sample_paths
from amb_harness.support.paths import BUILD

WIDTH, HEIGHT, RADIUS = 640, 480, 8
PUSHES_PER_REPETITION = 20
ALLOCATION_COUNTER = BUILD / "tests" / "cpp" / "libcore" / "flow" / "libcore_flow_allocations"


def bench_frames():
    """Two grey 640x480 frames and where they came from."""
    try:
        paths = sample_paths("rubberwhale1.png", "rubberwhale2.png")
    except SampleUnavailable as why:
        print(f"amb bench flow: {why}; using seeded noise frames", file=sys.stderr)
        first = np.random.default_rng(0).integers(0, 256, (HEIGHT, WIDTH), dtype=np.uint8)
        return [first, np.roll(first, (-2, 3), axis=(0, 1))], "seeded noise shifted by (3, -2) px"
    frames = [amb_core.grey_from_rgb(np.asarray(Image.open(p).convert("RGB").resize((WIDTH, HEIGHT), Image.BILINEAR)))
              for p in paths]
    return frames, "opencv-doc rubberwhale1/2 resized to 640x480"


def allocations_per_frame(frames, kernel, subpixel, prefix=()):
    """Allocations per push counted in C++, or None when the counting program was not built; prefix: a
    command the program runs under (amb bench footprint's callgrind)."""
    if not ALLOCATION_COUNTER.exists():
        print(f"amb bench flow: {ALLOCATION_COUNTER} is not built (GoogleTest missing?)", file=sys.stderr)
        return None
    with tempfile.TemporaryDirectory() as scratch:
        raw = Path(scratch) / "frames.raw"
        raw.write_bytes(b"".join(frames[i % 2].tobytes() for i in range(PUSHES_PER_REPETITION)))
        out = subprocess.run([*prefix, str(ALLOCATION_COUNTER), str(raw), str(WIDTH), str(HEIGHT), str(RADIUS), kernel, subpixel],
                             check=True, capture_output=True, text=True).stdout
    counted = json.loads(out)
    return counted["allocations"] / counted["frames"]
