"""Layer 1: a wave episode of the simulated robot (Sec. 4.2.1) recorded as a fixture, with a contact sheet
of colour, depth and the ground-truth hand mask."""
import time

import numpy as np
from PIL import Image

from amb_harness import images
from amb_harness.demo import Figure
from amb_harness.fixtures import load_fixture
from amb_harness.fixtures.generate import ensure_fixture
from amb_harness.fixtures.scenario import load_scenario
from amb_harness.paths import SCENARIOS

TITLE = "wave episode"
SHEET_COLUMNS = 6


def run(context):
    started = time.perf_counter()
    path = ensure_fixture(load_scenario(SCENARIOS / "wave.toml"), progress=True)
    elapsed = time.perf_counter() - started
    fixture = load_fixture(path)
    context["wave_fixture"] = fixture
    picks = np.linspace(0, len(fixture) - 1, SHEET_COLUMNS).round().astype(int)
    rows = [[], [], []]
    for index in picks:
        frame = fixture.frame(index)
        mask = fixture.hand_mask(index)
        rows[0].append(images.downsample(frame.rgb, 2))
        rows[1].append(images.downsample(images.colourise_depth(frame.depth_mm), 2))
        rows[2].append(images.downsample(images.overlay_mask(frame.rgb, mask), 2))
    sheet_path = context["out"] / "wave_contact_sheet.png"
    Image.fromarray(images.tile(rows)).save(sheet_path)
    context["artifacts"].append(sheet_path)

    hand_pixels = np.array([fixture.hand_mask(i).sum() for i in range(len(fixture))])
    hand_depths = []
    for i in picks:
        depth = fixture.frame(i).depth_mm
        under = depth[fixture.hand_mask(i) & (depth > 0)]
        if under.size:
            hand_depths.append(np.median(under) / 1000.0)
    valid = np.mean([np.mean(fixture.frame(i).depth_mm > 0) for i in picks])
    return [
        Figure(TITLE, "frames", len(fixture)),
        Figure(TITLE, "duration", round(fixture.meta["duration_s"], 2), "s"),
        Figure(TITLE, "hand visible in", round(100.0 * np.mean(hand_pixels > 0), 1), "% of frames"),
        Figure(TITLE, "hand size (median)", int(np.median(hand_pixels)), "px"),
        Figure(TITLE, "hand depth (median)", round(float(np.median(hand_depths)), 3) if hand_depths else None, "m"),
        Figure(TITLE, "valid depth pixels", round(100.0 * valid, 1), "%"),
        Figure(TITLE, "fixture ready in", round(elapsed, 1), "s (cached after the first run)"),
    ]
