"""Fig. 4.11's drawing takes every centring path CentreHand can give, including one that lost the hand
(no measured centre) or ended with the hand out of view (no true end)."""
from types import SimpleNamespace

import numpy as np
from PIL import Image

from amb_harness.drawing.hand_finding import draw_centring_paths

CAMERA = SimpleNamespace(cx=319.5, cy=239.5, width=640, height=480)


def test_paths_with_and_without_a_found_hand_are_drawn(tmp_path):
    paths = [{"measured": [(100.0, 80.0), (300.0, 230.0), (318.0, 240.0)], "true_end": (321.0, 238.0), "iterations": 2},
             {"measured": [], "true_end": None, "iterations": 0}]
    background = np.random.default_rng(0).integers(0, 256, (480, 640), dtype=np.uint8)
    out = tmp_path / "paths.png"
    draw_centring_paths(paths, CAMERA, out, background=background)
    with Image.open(out) as image:
        assert image.size[0] > 400 and image.size[1] > 300
