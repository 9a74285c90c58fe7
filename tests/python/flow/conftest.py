"""Fixtures of the flow tests: the real photograph of the exactness tests, as a grey image."""
import numpy as np
import pytest

from amb_harness.support.opencv_samples import SampleUnavailable, sample_paths


@pytest.fixture(scope="session")
def rubberwhale():
    """OpenCV's rubberwhale1.png (a real photograph, 584x388) as BT.601 grey, from Debian's opencv-doc."""
    amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")
    from PIL import Image
    try:
        (path,) = sample_paths("rubberwhale1.png")
    except SampleUnavailable as why:
        pytest.skip(f"the real texture is unavailable: {why}")
    return amb_core.grey_from_rgb(np.asarray(Image.open(path).convert("RGB")))
