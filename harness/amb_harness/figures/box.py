"""Fig. 6.4, 6.5, 6.6 and 6.7 of Sec. 6.4.2-6.4.4, redrawn from hinge tests of Box A in the box scene.

Box A is modelled from the top camera, the effort baseline is recorded on its left wall (as `amb eval box`
does), then its right wall (a real hinge) and a line across the panel (no hinge) are tested. The test of the
right wall gives the matching of edge points with edge pixels (Fig. 6.4) and the colour sample points
(Fig. 6.5) in its first front-camera frame at the state the search found, and the poses of the box before and
for the test (Fig. 6.6); both tests give the effort against the baseline (Fig. 6.7).
"""
from pathlib import Path

from amb_harness.drawing.box import draw_showcase
from amb_harness.runs.box_showcase import record_showcase


def draw(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    return draw_showcase(record_showcase(), out_dir)


