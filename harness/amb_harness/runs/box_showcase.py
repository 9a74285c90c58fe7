"""One box's hinge tests recorded for the figures and the demo (Sec. 6.4-6.5, Fig. 6.4-6.7): Box A's baseline, a
real hinge and a line that does not fold, each tested on the simulated box."""
from dataclasses import dataclass

import numpy as np

from amb_harness.runs.box_trial import BoxSession, transform_points
from amb_harness.sim.box import BendMotion, BoxWorld, box_a

SEED = 11
BASELINE_LINE = 2        # Box A's left wall
HINGE_LINE = 3           # its right wall
NOT_HINGE_LINE = 6       # across the panel and both walls


@dataclass
class BoxShowcase:
    """What the figures draw, from one modelled box and its hinge tests."""
    rgb: np.ndarray              # the front camera's first frame of the hinge test
    matches: dict                # tracker.edge_matches there
    interior_uv: np.ndarray      # tracker.colour_samples there
    exterior_uv: np.ndarray
    inspected: np.ndarray        # the outline (world x, y) where the top camera measured it
    placed: np.ndarray           # ... and where the test needs it
    hinge_inspected: np.ndarray  # the potential hinge's ends (world x, y) at either pose
    hinge_placed: np.ndarray
    baseline_n: list             # smoothed efforts (N) at 100 Hz
    hinge_effort_n: list
    no_hinge_effort_n: list
    hinge_kind: str
    no_hinge_kind: str
    edge_points: int
    proposals: int
    hinge_lowest_fit: float      # the lowest smoothed boxfit of the hinge's test
    hinge_angle_err_deg: float   # mean over its tracked frames, against the world's fold angle
    no_hinge_excess_n: float     # the worst smoothed effort over the baseline without a hinge


def record_showcase(seed=SEED):
    """Box A modelled, its baseline recorded, a real hinge and a line that is none tested."""
    design, motion = box_a(), BendMotion()
    with BoxWorld(design, seed=seed) as world:
        session = BoxSession(world, seed=seed + 1)
        baseline = session.trial(session.hinge_of_line(design.lines[BASELINE_LINE]), motion, [1e6]).raw_effort_n
        hinge = session.hinge_of_line(design.lines[HINGE_LINE])
        tested = session.trial(hinge, motion, baseline)
        if tested.start_state is None:
            raise RuntimeError("figure 6.4: the search did not find Box A in the front camera")
        state = tested.start_state["T_cam_box"], tested.start_state["hinge_angles"]
        matches = session.tracker.edge_matches(session.model, tested.first_prepared, *state)
        interior, exterior = session.tracker.colour_samples(session.model, *state)
        _, points, renumbered, T_world_placed = session.placement(hinge)
        not_hinge = session.trial(session.hinge_of_line(design.lines[NOT_HINGE_LINE]), motion, baseline)
    ends = [renumbered[0], renumbered[1]]
    return BoxShowcase(
        rgb=tested.first_frame, matches=matches, interior_uv=np.asarray(interior), exterior_uv=np.asarray(exterior),
        inspected=transform_points(session.T_world_box_inspected, points)[:, :2],
        placed=transform_points(T_world_placed, points)[:, :2],
        hinge_inspected=transform_points(session.T_world_box_inspected, points[ends])[:, :2],
        hinge_placed=transform_points(T_world_placed, points[ends])[:, :2],
        baseline_n=tested.baseline_n, hinge_effort_n=tested.effort_n, no_hinge_effort_n=not_hinge.effort_n,
        hinge_kind=tested.kind, no_hinge_kind=not_hinge.kind, edge_points=len(points), proposals=len(session.proposals),
        hinge_lowest_fit=tested.lowest_fit, hinge_angle_err_deg=_mean_angle_error_deg(tested),
        no_hinge_excess_n=not_hinge.worst_excess_n)


def _mean_angle_error_deg(result):
    errors = [abs(angle - truth) for (_, angle), (_, truth) in zip(result.tracked, result.truth) if truth is not None]
    return float(np.degrees(np.mean(errors))) if errors else float("nan")
