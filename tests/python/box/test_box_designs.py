"""The box scene's designs (Fig. 6.8) and the wrongly placed hinges of Sec. 6.5, checked against their own
construction: outlines clockwise with every line end on them, wrong hinges as far and as turned from the true
ones as they were made."""
import math

import numpy as np
import pytest

from amb_harness.metrics.hinges import WRONG_PLACEMENTS, hinge_errors, wrong_hinge
from amb_harness.sim.box import BoxDesign, Line, box_a, box_b, designs
from amb_harness.sim.box.designs import distance_to_outline


def clockwise(points):
    points = np.asarray(points)
    return np.sum(points[:, 0] * np.roll(points[:, 1], -1) - np.roll(points[:, 0], -1) * points[:, 1]) < 0


def test_box_a_b_and_random_boxes_are_clockwise_with_hinges_and_lines_on_the_outline():
    boxes = designs(20, seed=0)
    assert [b.name for b in boxes[:2]] == ["A", "B"]
    assert len(box_a().hinges) == 6 and len(box_b().hinges) == 3
    for design in boxes:
        points = np.asarray(design.outline)
        assert clockwise(points), design.name
        assert design.hinges, f"{design.name} has no real hinge"
        for line in design.lines:
            assert distance_to_outline(points, np.asarray(line.a)) < 1e-9
            assert distance_to_outline(points, np.asarray(line.b)) < 1e-9


def test_the_same_seed_gives_the_same_random_boxes_and_another_seed_others():
    assert designs(5, seed=3) == designs(5, seed=3)
    assert designs(5, seed=3)[2:] != designs(5, seed=4)[2:]


def test_a_counter_clockwise_outline_or_a_line_off_it_is_refused_by_name():
    square = ((0.0, 0.0), (0.0, 0.1), (0.1, 0.1), (0.1, 0.0))
    with pytest.raises(ValueError, match="clockwise"):
        BoxDesign("ccw", square[::-1], ())
    with pytest.raises(ValueError, match="not on the outline"):
        BoxDesign("off", square, (Line((0.05, 0.05), (0.1, 0.05), True),))


def dense_outline(corners, spacing_m=0.0005):
    """Edge points every spacing_m along a closed polygon."""
    points = []
    for a, b in zip(corners, corners[1:] + corners[:1]):
        a, b = np.asarray(a, float), np.asarray(b, float)
        steps = int(math.ceil(np.linalg.norm(b - a) / spacing_m))
        points += [a + (b - a) * s / steps for s in range(steps)]
    return np.array(points)


@pytest.mark.parametrize("offset_m, turn_rad", WRONG_PLACEMENTS)
def test_a_wrong_hinge_is_as_far_and_as_turned_from_the_true_one_as_it_was_made(offset_m, turn_rad):
    # A 20 x 12 cm panel, clockwise; the true hinge runs across it at x = 0 from its top to its bottom.
    points = dense_outline([(-0.1, 0.06), (0.1, 0.06), (0.1, -0.06), (-0.1, -0.06)])
    a, b = np.array([0.0, 0.06]), np.array([0.0, -0.06])
    wrong = wrong_hinge(points, a, b, True, offset_m, turn_rad)
    assert wrong is not None
    position, orientation = hinge_errors(points, wrong, a, b)
    # The outline's points are 0.5 mm apart: the ends of the wrong hinge are snapped to them.
    assert position == pytest.approx(offset_m * math.cos(turn_rad), abs=0.0006)
    assert orientation == pytest.approx(abs(turn_rad), abs=math.radians(0.5))
    # Towards the flap: the left of a -> b, which runs down, is +x.
    middle = 0.5 * (points[wrong[0]] + points[wrong[1]])
    assert middle[0] > 0


def test_the_true_hinge_has_no_error():
    points = dense_outline([(-0.1, 0.06), (0.1, 0.06), (0.1, -0.06), (-0.1, -0.06)])
    a, b = np.array([0.0, 0.06]), np.array([0.0, -0.06])
    found = (int(np.argmin(np.linalg.norm(points - a, axis=1))), int(np.argmin(np.linalg.norm(points - b, axis=1))))
    assert hinge_errors(points, found, a, b) == pytest.approx((0.0, 0.0), abs=1e-9)
