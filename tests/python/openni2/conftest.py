"""Fixtures of the OpenNI2 tests: the built tools and small fixture folders written here with Pillow."""
import json

import numpy as np
import pytest
from PIL import Image

from amb_harness.runs.openni import find_tools

WIDTH, HEIGHT = 640, 480


@pytest.fixture(scope="session")
def tools(build_dir):
    found = find_tools(build_dir)
    if found is None:
        pytest.skip("the build has no OpenNI2 fixture driver or openni2_probe (needs libopenni2-dev, GoogleTest)")
    return found


def synthetic_frame(rng, i):
    """A depth ramp that moves with i, with holes and noise below the Kinect's 10 m, and a colour pattern."""
    v, u = np.mgrid[0:HEIGHT, 0:WIDTH]
    depth = (800 + 3 * u + 2 * v + 17 * i + rng.integers(0, 40, (HEIGHT, WIDTH))).astype(np.uint16)
    depth[(u + 3 * v + i) % 97 == 0] = 0
    rgb = np.stack([(u + 5 * i) % 256, (v * 2 + i) % 256, rng.integers(0, 256, (HEIGHT, WIDTH))], axis=-1)
    return depth, rgb.astype(np.uint8)


@pytest.fixture
def make_fixture(tmp_path):
    """make_fixture(frames, times=None, edit=None) -> (folder, [(depth, rgb)], times): a fixture in the
    harness's format; edit(i, depth) may change frame i's depth in place before it is written."""
    def make(frames=8, times=None, name="fixture", edit=None):
        folder = tmp_path / name
        (folder / "frames").mkdir(parents=True)
        rng = np.random.default_rng(frames)
        times = list(times) if times is not None else [0.25 + i / 30 for i in range(frames)]
        pictures = []
        for i in range(frames):
            depth, rgb = synthetic_frame(rng, i)
            if edit is not None:
                edit(i, depth)
            Image.fromarray(depth).save(folder / "frames" / f"{i:06d}.depth.png", compress_level=1)
            Image.fromarray(rgb).save(folder / "frames" / f"{i:06d}.rgb.png", compress_level=1)
            pictures.append((depth, rgb))
        (folder / "frames.csv").write_text("index,time_s\n" + "".join(f"{i},{t:.6f}\n" for i, t in enumerate(times)))
        meta = {"schema_version": 1, "frame_count": frames,
                "camera": {"width": WIDTH, "height": HEIGHT, "fx": 525.0, "fy": 520.0, "cx": 319.5, "cy": 239.5,
                           "rate_hz": 30.0}}
        (folder / "meta.json").write_text(json.dumps(meta))
        return folder, pictures, times
    return make
