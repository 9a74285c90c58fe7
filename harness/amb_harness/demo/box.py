"""Layer: a flat-pack box (Ch. 6) in the box scene: Box A modelled from the top camera, its effort baseline
recorded, one real hinge and one line that is none tested by bending, and Fig. 6.4-6.7 drawn from the tests."""
import time

from amb_harness.demo import Figure
from amb_harness.drawing.box import draw_showcase
from amb_harness.runs.box_showcase import record_showcase

TITLE = "box"


def run(context):
    started = time.perf_counter()
    showcase = record_showcase()
    context["artifacts"] += draw_showcase(showcase, context["out"])
    return [
        Figure(TITLE, "edge points of Box A", showcase.edge_points),
        Figure(TITLE, "hinge proposals", showcase.proposals),
        Figure(TITLE, "right wall (a hinge)", showcase.hinge_kind),
        Figure(TITLE, "its lowest boxfit", round(showcase.hinge_lowest_fit, 3), "(zeta_v 0.45)"),
        Figure(TITLE, "its hinge angle error (mean)", round(showcase.hinge_angle_err_deg, 2), "deg"),
        Figure(TITLE, "line across the panel (none)", showcase.no_hinge_kind),
        Figure(TITLE, "its effort over the baseline", round(showcase.no_hinge_excess_n, 2), "N (zeta_h 4)"),
        Figure(TITLE, "box layer ran in", round(time.perf_counter() - started, 1), "s"),
    ]
