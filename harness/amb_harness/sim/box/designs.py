"""Flat-pack boxes as the simulation builds them (Fig. 6.8): an outline, the lines where the cardboard
really folds, and the potential hinges a test looks at (the real hinges and lines that are not hinges).

Coordinates are metres in the design's own plane, the outline clockwise seen from above. A line's ends lie
on the outline. Box A has hinges in several orientations and two internal edges (hinges whose ends lie on
straight stretches of the outline, so that the outline alone cannot show them, Fig. 6.9); Box B is an
irregular cross with three hinges and one arm that does not fold; random boxes are a panel with flaps on
some of its sides, each flap hinged or not.
"""
from dataclasses import dataclass

import numpy as np

CM = 0.01


@dataclass(frozen=True)
class Line:
    """A straight line across the box from a to b, (x, y) metres each; real: the cardboard folds there."""
    a: tuple
    b: tuple
    real: bool


@dataclass(frozen=True)
class BoxDesign:
    name: str
    outline: tuple      # ((x, y), ...) clockwise
    lines: tuple        # Line: every potential hinge of the box, real ones and not
    colour: tuple = (0.72, 0.52, 0.30)   # cardboard

    @property
    def hinges(self):
        return tuple(line for line in self.lines if line.real)

    def __post_init__(self):
        points = np.asarray(self.outline, float)
        twice_area = np.sum(points[:, 0] * np.roll(points[:, 1], -1) - np.roll(points[:, 0], -1) * points[:, 1])
        if twice_area >= 0:
            raise ValueError(f"box design {self.name}: the outline must run clockwise seen from above")
        for line in self.lines:
            for end in (line.a, line.b):
                if distance_to_outline(points, np.asarray(end, float)) > 1e-9:
                    raise ValueError(f"box design {self.name}: line end {end} is not on the outline")


def distance_to_outline(points, q):
    a, b = points, np.roll(points, -1, axis=0)
    t = np.clip(np.einsum("ij,ij->i", q - a, b - a) / np.einsum("ij,ij->i", b - a, b - a), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + t[:, None] * (b - a) - q, axis=1)))


def _cm(*points):
    return tuple((x * CM, y * CM) for x, y in points)


def _line(a, b, real):
    return Line((a[0] * CM, a[1] * CM), (b[0] * CM, b[1] * CM), real)


def box_a():
    """A tray: a panel with walls on four sides, a lid flap on the top wall, a diagonal corner flap."""
    outline = _cm((-9, 13), (9, 13), (9, 6), (14, 6), (14, -2), (9, -2), (11.83, -4.83), (7.83, -8.83), (5, -6),
                  (5, -11), (-9, -11), (-9, -6), (-14, -6), (-14, 6), (-9, 6))
    lines = (
        _line((-9, 6), (9, 6), True),        # the top wall
        _line((-9, 10), (9, 10), True),      # the lid flap: an internal edge
        _line((-9, -6), (-9, 6), True),      # the left wall
        _line((9, -2), (9, 6), True),        # the right wall
        _line((-9, -6), (5, -6), True),      # the bottom wall: its left end is an internal edge's
        _line((9, -2), (5, -6), True),       # the corner flap, diagonal
        _line((-14, 2), (14, 2), False),     # across the panel and both walls
        _line((-4, 13), (-4, -11), False),   # down through the lid, the top wall, the panel and the bottom wall
        _line((-9, 6), (5, -6), False),      # between two concave corners, across the panel
    )
    return BoxDesign("A", outline, lines)


def box_b():
    """An irregular cross: arms of different sizes on a square; the bottom arm does not fold."""
    outline = _cm((-4, 15), (3, 15), (3, 5), (13, 5), (13, -2), (5, -2), (5, -5), (2, -5), (2, -12), (-5, -12),
                  (-5, -5), (-5, -4), (-12, -4), (-12, 3), (-5, 3), (-5, 5), (-4, 5))
    lines = (
        _line((-4, 5), (3, 5), True),        # top arm
        _line((5, 5), (5, -2), True),        # right arm: from the square's corner down its side
        _line((-5, 3), (-5, -4), True),      # left arm
        _line((-5, -5), (2, -5), False),     # bottom arm: cut, not creased
    )
    return BoxDesign("B", outline, lines)


def random_box(rng, name):
    """A panel of 14-20 x 10-14 cm with a 4-7 cm flap on each side with probability 0.75, each flap as wide as
    its side or 50-90% of it, hinged with probability 0.7; at least one flap is hinged and one side is bare,
    so that the holding arm has somewhere to hold."""
    while True:
        half_w, half_h = rng.uniform(7, 10), rng.uniform(5, 7)
        sides = []
        for side in range(4):
            if rng.random() < 0.75:
                length = 2 * (half_h if side % 2 else half_w)
                fraction = 1.0 if rng.random() < 0.3 else rng.uniform(0.5, 0.9)
                start = rng.uniform(0.0, 1.0 - fraction) * length
                sides.append((side, start, start + fraction * length, rng.uniform(4, 7), rng.random() < 0.7))
        if sides and len(sides) < 4 and any(s[4] for s in sides):
            break
    # Walk the panel clockwise from its top-left corner: top (left to right), right (down), bottom (right to
    # left), left (up); a flap on a side is a detour outwards.
    corners = [(-half_w, half_h), (half_w, half_h), (half_w, -half_h), (-half_w, -half_h)]
    outline, lines = [], []
    for side in range(4):
        start, end = np.array(corners[side]), np.array(corners[(side + 1) % 4])
        along = (end - start) / np.linalg.norm(end - start)
        outwards = np.array([-along[1], along[0]])      # clockwise: the outside is on the left
        outline.append(tuple(start))
        for s, begin, finish, depth, real in sides:
            if s != side:
                continue
            a, b = start + begin * along, start + finish * along
            for p in (a, a + depth * outwards, b + depth * outwards, b):
                outline.append(tuple(p))
            lines.append(Line(tuple(a * CM), tuple(b * CM), real))
    points = []
    for p in outline:   # corners a full-width flap shares with the panel appear once
        if not points or np.hypot(p[0] - points[-1][0], p[1] - points[-1][1]) > 1e-9:
            points.append(p)
    if np.hypot(points[0][0] - points[-1][0], points[0][1] - points[-1][1]) < 1e-9:
        points.pop()
    return BoxDesign(name, tuple((x * CM, y * CM) for x, y in points), tuple(lines))


def designs(random_count, seed):
    """Box A, Box B and random_count random boxes drawn from seed."""
    rng = np.random.default_rng(seed)
    return [box_a(), box_b()] + [random_box(rng, f"R{i:02d}") for i in range(random_count)]
