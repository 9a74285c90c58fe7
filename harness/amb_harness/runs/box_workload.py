"""The box tracker's bench workload: a recorded bend of Box B's first line, the planar and full tracking steps as a
hinge test runs them, and the C++ program that counts allocations per frame (amb bench box, amb bench footprint)."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from amb_harness.runs.box_trial import BoxSession
from amb_harness.sim.box import BendMotion, BoxWorld, box_b
from amb_harness.support.paths import BUILD

ALLOCATION_COUNTER = BUILD / "tests" / "cpp" / "firmware_host" / "box" / "box_frame_allocations"


# The steps timed: the planar one a hinge test runs per frame, and the full 7-dimensional one.
PLANAR_STEP = dict(mode="planar", planar_hinge=0, max_translation_m=0.004, max_rotation_rad=0.03,
                   max_hinge_change_rad=0.12, max_evaluations=300)


FULL_STEP = dict(mode="full", max_translation_m=0.004, max_rotation_rad=0.02, max_hinge_change_rad=0.12,
                 max_evaluations=800)


def record_bend():
    """A bend of Box B's top arm: the colour frames, the model as the test tracked it, and its first state."""
    frames = []
    design = box_b()
    with BoxWorld(design, seed=7) as world:
        session = BoxSession(world, seed=8)
        result = session.trial(session.hinge_of_line(design.lines[0]), BendMotion(), [1e6],
                               on_frame=lambda t, rgb: frames.append(rgb.copy()))
    return frames, session, result


def allocations(session, frames, start, planar, full, prefix=()):
    """(prepare, planar track, full track) allocations per frame counted in C++, or Nones without the
    program; planar and full: the steps' options; prefix: a command the program runs under (amb bench
    footprint's callgrind)."""
    if not ALLOCATION_COUNTER.exists():
        print(f"amb bench box: {ALLOCATION_COUNTER} is not built (GoogleTest or OpenCV missing?)", file=sys.stderr)
        return None, None, None
    points, (first, second) = session.model.edge_points, session.model.hinges[0]
    with tempfile.TemporaryDirectory() as scratch:
        raw = Path(scratch) / "frames.rgb"
        raw.write_bytes(b"".join(np.ascontiguousarray(f).tobytes() for f in frames))
        fx, fy, cx, cy, width, height = session.camera
        lines = [f"{width} {height} {fx} {fy} {cx} {cy}", str(len(points))]
        lines += [f"{x:.17g} {y:.17g}" for x, y in points]
        lines += [f"{first} {second}", " ".join(f"{v:.17g}" for v in np.asarray(start["T_cam_box"]).flatten()),
                  f"{float(start['hinge_angles'][0]):.17g}", str(raw), str(len(frames))]
        lines += [" ".join(str(v) for v in track_options_record(step)) for step in (planar, full)]
        scene = Path(scratch) / "scene.txt"
        scene.write_text("\n".join(lines) + "\n")
        run = subprocess.run([*prefix, str(ALLOCATION_COUNTER), str(scene)], capture_output=True, text=True)
        if run.returncode != 0:
            raise SystemExit(f"amb bench box: {ALLOCATION_COUNTER.name} failed: {run.stderr.strip()}")
        counted = json.loads(run.stdout)
    return tuple(counted[key] / counted["frames"] for key in ("prepare_allocations", "track_allocations",
                                                              "full_track_allocations"))


def track_options_record(options):
    """A step's options as amb_box_track_options' fields, in order."""
    modes = {"full": 0, "planar": 1}
    return (modes[options["mode"]], options.get("planar_hinge", -1), options["max_translation_m"],
            options["max_rotation_rad"], options["max_hinge_change_rad"], options["max_evaluations"])
