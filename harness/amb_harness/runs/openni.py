"""The OpenNI2 tools of the build (the fixture driver's wrapper, amb-host record, the probe) run on fixture folders
and .oni files: the camera path a Kinect takes, exercised on recorded frames."""
import json
import subprocess
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image

from amb_harness.support.paths import BUILD, WITH_FIXTURE_DRIVER, amb_host, fixture_driver


@dataclass(frozen=True)
class OpenNI2Tools:
    driver: Path
    probe: Path
    host: Path
    runner: Path


def find_tools(build=BUILD):
    """The built driver, probe and amb-host, or None when the build has no OpenNI2 (or no tests)."""
    tools = OpenNI2Tools(driver=fixture_driver(build), probe=build / "tests/cpp/firmware_host/openni2/openni2_probe",
                         host=amb_host(build), runner=WITH_FIXTURE_DRIVER)
    return tools if all(p.exists() for p in (tools.driver, tools.probe, tools.host)) else None


def run_with_driver(tools, args):
    return subprocess.run([str(tools.runner), str(tools.driver), *map(str, args)], capture_output=True, text=True,
                          timeout=TIMEOUT_S)


def fixture_uri(folder):
    return f"amb-fixture:{Path(folder).resolve()}"


def probe(tools, uri, speed=-1.0, dump=None, bare=False, frames=None):
    """Reads uri through OpenNI2Camera (or OpenNI2 alone with bare) and returns the probe's JSON report."""
    args = [tools.probe, uri, "--speed", speed]
    if dump is not None:
        args += ["--dump", dump]
    if bare:
        args.append("--bare")
    if frames is not None:
        args += ["--frames", frames]
    result = run_with_driver(tools, args)
    if result.returncode != 0:
        raise RuntimeError(f"openni2_probe {uri} failed ({result.returncode}): {result.stderr.strip()}")
    return json.loads(result.stdout)


def record(tools, uri, out, *extra):
    """amb-host record uri out; returns the finished process (its output says what happened)."""
    return run_with_driver(tools, [tools.host, "record", uri, out, *extra])


def fixture_frames(folder):
    """(depth_mm, rgb) of every frame of a fixture folder, decoded with Pillow."""
    paths = sorted(Path(folder, "frames").glob("*.depth.png"))
    for depth_path in paths:
        rgb_path = depth_path.with_name(depth_path.name.replace(".depth.png", ".rgb.png"))
        yield np.asarray(Image.open(depth_path), dtype=np.uint16), np.asarray(Image.open(rgb_path).convert("RGB"))


def fixture_times(folder):
    rows = Path(folder, "frames.csv").read_text().split("\n")[1:]
    return [float(row.split(",")[1]) for row in rows if row]


def crc_of(depth_mm, rgb):
    return zlib.crc32(np.ascontiguousarray(depth_mm, "<u2").tobytes()), zlib.crc32(np.ascontiguousarray(rgb).tobytes())


def matches_fixture(report, truth_crcs, truth_times):
    """Whether a probe report holds exactly the fixture's frames, in order, at its times (shifted to 0)."""
    frames = report["frames"]
    if len(frames) != len(truth_crcs) or report["dropped"] != 0:
        return False
    start = truth_times[0]
    return all((f["depth_crc"], f["rgb_crc"]) == crc and abs(f["time_s"] - (t - start)) <= 1e-6
               and f["index"] == i + 1
               for i, (f, crc, t) in enumerate(zip(frames, truth_crcs, truth_times)))


TIMEOUT_S = 600
