"""amb bench footprint: what amb asks of a robot's onboard computer, for a robot's configuration (BERT's).

- Memory of libcore (arena): every component's bytes_required as amb-host's chain makes them for the robot,
  at its camera's size (amb-host config memory --json: each layer's behaviours made from the robot's
  [behaviours] settings), and the box model's and box tracker's as the box trial makes them (the box
  chapter runs from the harness, not yet in amb-host's chain). A layer's components live while it runs, so
  arena_bytes_largest_layer is what a chained run holds at once; arena_bytes_total is every component at
  once, the box's included; vision_arena_bytes the vision pipeline's (flow, wave detector, cloud, ICP,
  surfels, box tracker) at once.
- Code: libambcore's text, data and bss (readelf's section sizes) per architecture built here: build/, and
  build-aarch64/ and build-armhf/ once ./amb test --cross ARCH has made them.
- Peak resident memory: amb-host run as its own process on the simulated robot served as devices
  (runs/devices.py), the whole chain; amb-host records its peak resident set with each layer (run.jsonl).
- Instructions per frame (valgrind's callgrind, counting only inside the named function): the stable
  figure a low-power core's frame budget can be judged by, whatever the machine's load. Each runs the
  allocation-counting program of its bench on that bench's frames: the block flow's push on the flow
  bench's frame pair (the first push, which only stores its frame, is counted with the rest and the total
  divided by the flows computed); HandTracker::track (cloud, ICP with colour) on the ICP bench's frames,
  each from the tracker's own estimate of the frame before, with the chain's hand model cut to 20k surfels; the box
  tracker's planar step (amb_box_tracker_track, as a hinge test runs it) and the frame preparation
  (OpenCV's smoothing, Sobel, Canny and hue-saturation) on the box bench's recording.
valgrind is installed from setup/debian-packages-bench.txt when missing.
"""
import json
import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from amb_harness.runs import box_workload, flow_workload, icp_workload
from amb_harness.runs.devices import devices_available, run_chain_on_devices
from amb_harness.support.build import ensure_debian_packages
from amb_harness.support.paths import BUILD, ROOT, amb_host
from amb_harness.support.robot_description import DEFAULT_ROBOT

DESCRIPTION = "libcore's memory per component, code size per architecture, amb-host's peak RSS, instructions per frame"
ARCHITECTURE_BUILDS = {"x86_64": BUILD, "aarch64": ROOT / "build-aarch64", "armhf": ROOT / "build-armhf"}
VISION_COMPONENTS = ("block flow", "wave detector", "depth cloud", "ICP", "surfel model", "box tracker")
ARENA_GOAL_BYTES = 32_000_000  # 32 MB read as 10^6 bytes each, the stricter of MB and MiB


def host_memory(robot_file):
    """amb-host config memory's report for the robot."""
    run = subprocess.run([str(amb_host()), "config", "memory", str(robot_file), "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(f"amb bench footprint: amb-host config memory failed: {run.stderr.strip()}")
    return json.loads(run.stdout)


def section_sizes(library):
    """text (executable), rodata (read-only), data (written) and bss (zeroed) bytes of an ELF file's allocated
    sections, from readelf's section table."""
    table = subprocess.run(["readelf", "--section-headers", "--wide", str(library)], capture_output=True, text=True,
                           check=True).stdout
    sizes = {"text_bytes": 0, "rodata_bytes": 0, "data_bytes": 0, "bss_bytes": 0}
    # [Nr] Name Type Address Off Size ES Flg Lk Inf Al
    for match in re.finditer(r"^\s*\[\s*\d+\]\s+\S+\s+(\S+)\s+\S+\s+\S+\s+([0-9a-f]+)\s+\S+\s+([A-Z]*)\s", table, re.M):
        kind, size, flags = match.group(1), int(match.group(2), 16), match.group(3)
        if "A" not in flags:
            continue
        key = ("text_bytes" if "X" in flags else "bss_bytes" if kind == "NOBITS" else
               "data_bytes" if "W" in flags else "rodata_bytes")
        sizes[key] += size
    return sizes


def code_sizes():
    """libambcore's sections per architecture whose build exists."""
    found = {}
    for architecture, build in ARCHITECTURE_BUILDS.items():
        library = build / "libcore" / "libambcore.so"
        if library.exists():
            found[architecture] = section_sizes(library)
        else:
            found[architecture] = {"missing": f"{library.relative_to(ROOT)} is not built (./amb test --cross {architecture})"
                                   if architecture != "x86_64" else f"{library.relative_to(ROOT)} is not built"}
    return found


def chained_run_memory(robot_file, seed):
    """The peak resident set amb-host recorded at each layer's end of a whole chained run on devices."""
    if devices_available():
        return {"unavailable": devices_available()}
    with tempfile.TemporaryDirectory() as scratch:
        run = run_chain_on_devices(robot_file, seed, False, Path(scratch) / "models")
    layers = {r["layer"]: r.get("peak_rss_bytes", 0) for r in run.result["records"]}
    return {"ok": run.result["ok"], "failed_layer": run.result["failed_layer"], "peak_rss_bytes_by_layer": layers,
            "peak_rss_bytes": max(layers.values(), default=0)}


def instructions(run_program, functions):
    """Instructions callgrind counts inside each of functions (demangled names, * a wildcard) while
    run_program(prefix) runs the program under it, one run per function."""
    counted = {}
    for function in functions:
        with tempfile.TemporaryDirectory() as scratch:
            out = Path(scratch) / "callgrind.out"
            run_program(["valgrind", "--tool=callgrind", "--quiet", f"--callgrind-out-file={out}",
                         f"--toggle-collect={function}"])
            summary = re.search(r"^(?:summary|totals):\s*(\d+)", out.read_text(), re.M)
            counted[function] = int(summary.group(1)) if summary else 0
    return counted


def flow_instructions():
    frames, _ = flow_workload.bench_frames()
    counted = instructions(lambda prefix: flow_workload.allocations_per_frame(frames, "auto", "none", prefix),
                           ["amb_block_flow_push"])
    return {"block_flow_push": counted["amb_block_flow_push"] / (flow_workload.PUSHES_PER_REPETITION - 1)}


def hand_tracker_instructions(robot_file, seed):
    """Per frame of the arm move after the chain's hand model, each frame from the tracker's own estimate of
    the frame before (the first from the pose the hand_model layer left): nothing from the truth."""
    with tempfile.TemporaryDirectory() as scratch:
        models = Path(scratch) / "models"
        tracker, frames, _ = icp_workload.chain_model_and_arm_motion(robot_file, seed, models)
        saved = icp_workload.cut_model(tracker, icp_workload.MODEL_SURFELS, seed)
        ours, pose, guesses = icp_workload.Ours(tracker, saved), np.array(tracker.T_cam_model), []
        for frame in frames:
            guesses.append(pose)
            pose = np.array(ours.track(frame, pose)[1])
        counted = instructions(lambda prefix: icp_workload.allocations(robot_file, models, saved, frames, guesses, scratch,
                                                                    prefix), ["amb::host::HandTracker::track*", "amb_icp_align*"])
    return {"hand_tracker_track": counted["amb::host::HandTracker::track*"] / len(frames),
            "icp_align": counted["amb_icp_align*"] / len(frames), "hand_tracker_frames": len(frames)}


def box_instructions():
    frames, session, result = box_workload.record_bend()
    planar = box_workload.PLANAR_STEP
    # Both of the program's passes run the planar step, so it tracks every frame twice and prepares each
    # frame twice, once more for the first frame's colours.
    counted = instructions(lambda prefix: box_workload.allocations(session, frames, result.start_state, planar, planar, prefix),
                           ["amb_box_tracker_track", "amb::host::BoxFramePreparer::prepare*"])
    memory = {"box model": session.model.memory_bytes, "box tracker": session.tracker.memory_bytes}
    return ({"box_track_planar": counted["amb_box_tracker_track"] / (2 * len(frames)),
             "box_frame_preparation": counted["amb::host::BoxFramePreparer::prepare*"] / (2 * len(frames) + 1),
             "box_frames": len(frames)}, memory)


def measure(options):
    robot_file = str(options.robot or DEFAULT_ROBOT)
    ensure_debian_packages(ROOT / "setup" / "debian-packages-bench.txt")
    host = host_memory(robot_file)
    per_frame = flow_instructions()
    per_frame.update(hand_tracker_instructions(robot_file, options.seed))
    box_per_frame, box_memory = box_instructions()
    per_frame.update(box_per_frame)
    components = {c["component"]: c["bytes_required"] for layer in host["layers"] for c in layer["components"]}
    components.update(box_memory)
    vision = sum(components[name] for name in VISION_COMPONENTS)
    total = host["arena_bytes_total"] + sum(box_memory.values())
    metrics = {
        "bytes_required": components,
        "bytes_by_layer": {layer["layer"]: layer["bytes"] for layer in host["layers"]},
        "arena_bytes_total": total,
        "arena_bytes_largest_layer": max(host["arena_bytes_largest_layer"], sum(box_memory.values())),
        "vision_arena_bytes": vision,
        "vision_arena_goal_bytes": ARENA_GOAL_BYTES,
        "vision_arena_within_goal": vision <= ARENA_GOAL_BYTES,
        "frame_size": f"{host['width']}x{host['height']}",
        "libambcore": code_sizes(),
        "amb_host": chained_run_memory(robot_file, options.seed),
        "instructions_per_frame": per_frame,
    }
    return {"metrics": metrics, "peers": {}}
