"""amb eval box: articulated models of flat-pack boxes (Ch. 6) in the simulated box scene.

Box A, Box B and 20 random boxes (seeded) are each laid under the top camera and modelled from their
outline by the onboard code; the automatic hinge proposals are counted against the real hinges. Then every
potential hinge of every box (the real ones and the lines that do not fold) is tested as Sec. 6.4.4 does:
placed on the ideal hinge line, held, found in the front camera, bent by the pusher while the haptic and
visual tests run. The effort baseline is recorded first, once, on a known hinge of Box A (the left wall).
Ten hinges placed wrongly on purpose near real ones of Box A and B are tested and refined by Eq. 6.15
(Sec. 6.5). Tracking is measured against the world's truth along every bend of a real, rightly placed
hinge: the box frame's position and rotation in the camera and the hinge angle.
"""
import math
import time

import numpy as np

from amb_harness.metrics.hinges import WRONG_PLACEMENTS, hinge_errors, wrong_hinge
from amb_harness.runs.box_trial import BoxSession
from amb_harness.sim.box import BendMotion, BoxWorld, designs
from amb_harness.support.core import amb_core
from amb_harness.support.rotations import line_angle_rad, rotation_angle_deg

DESCRIPTION = "box models (Ch. 6): hinge classification, refinement, tracking and proposals in the box scene"
RANDOM_BOXES = 20
PROPOSAL_MATCH_M = 0.01          # a proposal finds a hinge when both its ends are this near the hinge's
PROPOSAL_MATCH_RAD = math.radians(5)
BASELINE_LINE = 2                # Box A's left wall
ZETA_V = 0.45
WRONG_PER_BOX = {"A": 6, "B": 4}  # the ten wrong hinges (Sec. 6.5)


def measure(options):
    started = time.perf_counter()
    motion = BendMotion()
    boxes = designs(RANDOM_BOXES, options.seed)
    baseline = _record_baseline(boxes[0], motion, options.seed, options.realism)
    tested, correct, misclassified = 0, 0, []
    proposals_found, real_hinges = 0, 0
    position_errors, rotation_errors, hinge_errors_deg = [], [], []
    lost = 0
    refinements = []
    for index, design in enumerate(boxes):
        with BoxWorld(design, seed=options.seed + 1000 + index, realism=options.realism) as world:
            session = BoxSession(world, seed=options.seed + 2000 + index)
            for line in design.lines:
                hinge = session.hinge_of_line(line)
                if line.real:
                    real_hinges += 1
                    proposals_found += _proposed(session, line)
                result = session.trial(hinge, motion, baseline)
                tested += 1
                lost += result.lost
                right = (result.kind in ("present", "moved")) == line.real and not result.lost
                correct += right
                if not right:
                    misclassified.append(f"{design.name}:{line.a}-{line.b}:{result.kind}")
                if line.real and not result.lost:
                    _tracking_errors(result, position_errors, rotation_errors, hinge_errors_deg)
            if design.name in ("A", "B"):
                _refine_wrong_hinges(session, design, motion, baseline, refinements)
    metrics = {
        "realism": options.realism,
        "hinge_classification_acc": correct / tested,
        "potential_hinges": tested,
        "misclassified": misclassified,
        "searches_lost": lost,
        "refine_pos_err_mm": 1e3 * float(np.mean([r["after"][0] for r in refinements])),
        "refine_ori_err_deg": math.degrees(float(np.mean([r["after"][1] for r in refinements]))),
        "refine_pos_err_before_mm": 1e3 * float(np.mean([r["before"][0] for r in refinements])),
        "refine_ori_err_before_deg": math.degrees(float(np.mean([r["before"][1] for r in refinements]))),
        "refined_hinges": len(refinements),
        "refine_hinges_tracked_mean": float(np.mean([r["scored"] for r in refinements])),
        "wrong_hinges_below_zeta_v": sum(r["lowest_fit"] < ZETA_V for r in refinements),
        "track_pos_err_mm": 1e3 * float(np.mean(position_errors)),
        "track_rot_err_deg": float(np.mean(rotation_errors)),
        "track_hinge_err_deg": float(np.mean(hinge_errors_deg)),
        "track_pos_err_p95_mm": 1e3 * float(np.percentile(position_errors, 95)),
        "track_rot_err_p95_deg": float(np.percentile(rotation_errors, 95)),
        "track_hinge_err_p95_deg": float(np.percentile(hinge_errors_deg, 95)),
        "tracked_frames": len(position_errors),
        "hinge_proposal_recall": proposals_found / real_hinges,
        "real_hinges": real_hinges,
        "boxes": len(boxes),
        "seconds": time.perf_counter() - started,
    }
    return {"metrics": metrics, "peers": {}}


def _refine_wrong_hinges(session, design, motion, baseline, refinements):
    """WRONG_PER_BOX[design] wrong hinges near the design's real ones, each tested and refined."""
    wanted = len(refinements) + WRONG_PER_BOX[design.name]
    placements = iter(WRONG_PLACEMENTS * 3)
    hinges = list(design.hinges) * 3
    while len(refinements) < wanted and hinges:
        line = hinges.pop(0)
        offset, turn = next(placements)
        a, b = session.design_to_box([line.a, line.b])
        wrong = _wrong(session, a, b, offset, turn)
        if wrong is None or not session.is_valid_hinge(wrong):
            continue
        result = session.trial(wrong, motion, baseline, always_refine=True)
        refinements.append({"box": design.name, "before": hinge_errors(session.points, wrong, a, b),
                            "after": hinge_errors(session.points, result.found, a, b), "kind": result.kind,
                            "lowest_fit": result.lowest_fit, "scored": result.hinges_scored})


def _record_baseline(design, motion, seed, realism):
    """Sec. 6.4.4.3: the effort of the test motion over a known hinge, recorded once (never aborted)."""
    with BoxWorld(design, seed=seed + 999, realism=realism) as world:
        session = BoxSession(world, seed=seed + 998)
        result = session.trial(session.hinge_of_line(design.lines[BASELINE_LINE]), motion, [1e6])
    return result.raw_effort_n


def _proposed(session, line):
    a, b = session.design_to_box([line.a, line.b])
    true_direction = (b - a) / np.linalg.norm(b - a)
    for first, second, _ in session.proposals:
        p, q = session.points[first], session.points[second]
        ends_match = min(np.linalg.norm(p - a) + np.linalg.norm(q - b), np.linalg.norm(p - b) + np.linalg.norm(q - a))
        direction = (q - p) / np.linalg.norm(q - p)
        angle = line_angle_rad(direction, true_direction)
        if ends_match <= 2 * PROPOSAL_MATCH_M and angle <= PROPOSAL_MATCH_RAD:
            return 1
    return 0


def _wrong(session, a, b, offset, turn):
    """A wrong hinge near the true one a-b, moved towards the smaller side (the flap that will be bent)."""
    first, second = sorted((session.edge_point_of(a), session.edge_point_of(b)))
    # The part cut off (first .. second, left of e_first -> e_second) is the flap when it is the smaller.
    towards_left = amb_core.start_for_held_larger_side(session.points, first, second) == 0
    return wrong_hinge(session.points, session.points[first], session.points[second], towards_left, offset, turn)


def _tracking_errors(result, positions, rotations, hinges):
    for (T, angle), (T_true, angle_true) in zip(result.tracked, result.truth):
        positions.append(float(np.linalg.norm(T[:3, 3] - T_true[:3, 3])))
        rotations.append(rotation_angle_deg(T[:3, :3].T @ T_true[:3, :3]))
        if angle_true is not None:
            hinges.append(abs(math.degrees(angle - angle_true)))
