"""The prismatic robot description (robots/bert_rail): a slide joint's keys are in metres, its type agrees
with the MJCF's, and a key in the wrong unit or a wrong type is refused naming the file and the key."""

import pytest

from amb_harness.paths import ROBOTS
from amb_harness.robot_description import PRISMATIC, RobotDescriptionError, load_robot_description

RAIL = ROBOTS / "bert_rail"


def test_bert_rail_loads_with_a_prismatic_rail_before_the_arm():
    description = load_robot_description(RAIL / "bert_rail.toml")
    rail = description.joints[0]
    assert (rail.name, rail.type, rail.unit) == ("shoulder_rail", PRISMATIC, "m")
    assert (rail.lower_rad, rail.upper_rad, rail.max_speed_rad_s) == (-0.2, 0.2, 0.1)
    assert rail.encoder_count_rad == pytest.approx(0.005 / (2000 * 10.0))   # lead / (counts * gear)
    assert [j.type for j in description.joints[1:]] == ["revolute"] * 7
    assert description.start_positions_rad[0] == 0.0


@pytest.fixture
def rail_copy(robot_files):
    """bert_rail.toml and .xml beside a copy of bert/ (whose bert.xml the rail's MJCF attaches the arm from);
    edit(pattern, replacement, file) rewrites the first match."""
    return robot_files("bert_rail", "bert")


def refused(path):
    with pytest.raises(RobotDescriptionError) as caught:
        load_robot_description(path)
    return str(caught.value)


def test_a_limit_in_radians_on_the_rail_is_refused_naming_the_metre_key(rail_copy):
    path = rail_copy(r"^lower_m = -0\.2$", "lower_rad = -0.2")
    assert refused(path) == ("bert_rail.toml: joint[0] (shoulder_rail).lower_rad: a prismatic joint's values "
                             "are in metres: use lower_m")


def test_a_speed_in_metres_on_a_hinge_is_refused(rail_copy):
    path = rail_copy(r"^max_speed_rad_s = 0\.5$", "max_speed_m_s = 0.5")   # shoulder_flexion
    assert refused(path) == ("bert_rail.toml: joint[1] (shoulder_flexion).max_speed_m_s: a revolute joint's "
                             "values are in radians: use max_speed_rad_s")


def test_the_rail_needs_its_lead(rail_copy):
    path = rail_copy(r"^lead_m = 0\.005\n", "")
    assert refused(path) == "bert_rail.toml: joint[0] (shoulder_rail).lead_m: missing"


def test_an_unknown_type_is_refused(rail_copy):
    path = rail_copy(r'^type = "prismatic"$', 'type = "linear"')
    assert refused(path) == ("bert_rail.toml: joint[0] (shoulder_rail).type: must be one of ['prismatic', "
                             "'revolute'], got 'linear'")


def test_a_slide_described_as_revolute_is_refused_saying_its_type(rail_copy):
    rail_copy(r'^type = "prismatic"\n', "")
    rail_copy(r"^lower_m = -0\.2$", "lower_rad = -0.2")
    rail_copy(r"^upper_m = 0\.2$", "upper_rad = 0.2")
    rail_copy(r"^max_speed_m_s = 0\.1$", "max_speed_rad_s = 0.1")
    rail_copy(r"^max_accel_m_s2 = 0\.5$", "max_accel_rad_s2 = 0.5")
    rail_copy(r"^homing_uncertainty_m = 0\.005$", "homing_uncertainty_rad = 0.005")
    path = rail_copy(r"^lead_m = 0\.005\n", "")
    assert refused(path) == ("bert_rail.toml: joint[0] (shoulder_rail).name: no hinge joint named 'shoulder_rail' "
                             "in bert_rail.xml (it is a slide: type = \"prismatic\")")


def test_a_hinge_described_as_prismatic_is_refused(rail_copy):
    path = rail_copy(r'<joint name="shoulder_rail" type="slide"', '<joint name="shoulder_rail" type="hinge"',
                     "bert_rail.xml")
    assert refused(path) == ("bert_rail.toml: joint[0] (shoulder_rail).name: no slide joint named 'shoulder_rail' "
                             "in bert_rail.xml (it is a hinge: type = \"revolute\")")


def test_a_start_position_outside_the_rail_is_refused_in_metres(rail_copy):
    # The keyframe "start" comes from bert.xml, which has no rail: it holds the rail at its reference position.
    path = rail_copy(r'(<joint name="shoulder_rail" type="slide" axis="0 0 1")', r'\1 ref="0.3"', "bert_rail.xml")
    assert "keyframe 'start' puts shoulder_rail at 0.3 m, outside the limits" in refused(path)
