"""The robot description: BERT loads; a corrupt TOML or MJCF is refused naming the file and the key. The
prismatic description (robots/bert_rail): a slide joint's keys are in metres, its type agrees with the MJCF's,
and a key in the wrong unit or a wrong type is refused naming the file and the key."""
import math

import pytest

from amb_harness.support.paths import ROBOTS
from amb_harness.support.robot_description import (
    PRISMATIC, RobotDescriptionError, exploratory_limits, load_robot_description
)

RAIL = ROBOTS / "bert_rail"


def test_bert_loads_with_its_joints_in_kinematic_order(description):
    assert description.name == "bert"
    assert description.joint_names == [
        "neck_pan", "neck_tilt", "shoulder_flexion", "shoulder_abduction", "shoulder_rotation",
        "elbow_flexion", "wrist_pronation", "wrist_flexion", "wrist_deviation"]
    assert [joint.group for joint in description.joints] == ["neck"] * 2 + ["arm"] * 7
    assert (description.camera.width, description.camera.height) == (640, 480)
    assert description.model_path.name == "bert.xml" and description.model_path.is_file()
    assert len(description.start_positions_rad) == 9


def test_exploratory_limits_follow_section_5_1_1(description):
    by_name = {joint.name: joint for joint in description.joints}
    # shoulder_abduction [-0.3, 1.6] with alpha 0.08 -> [-0.22, 1.52]
    low, high = exploratory_limits(by_name["shoulder_abduction"])
    assert low == pytest.approx(-0.22) and high == pytest.approx(1.52)
    # elbow_flexion [0, 2.3]: lower + alpha > 0, so the lower bound stays at zero
    assert exploratory_limits(by_name["elbow_flexion"]) == (0.0, pytest.approx(2.22))


def test_encoder_count_is_one_motor_count_through_the_gear(description):
    neck = description.joints[0]
    assert neck.encoder_count_rad == pytest.approx(2 * math.pi / (2000 * 100.0))


@pytest.fixture
def robot_copy(robot_files):
    """A copy of bert.toml and bert.xml to corrupt; edit(pattern, replacement, file) rewrites one line."""
    return robot_files("bert")


def refused(path):
    with pytest.raises(RobotDescriptionError) as caught:
        load_robot_description(path)
    return str(caught.value)


def test_missing_key_names_file_and_key(robot_copy):
    path = robot_copy(r"^gear_ratio = 160\.0\n", "")   # the first arm joint's, shoulder_flexion
    assert refused(path) == "bert.toml: joint[2] (shoulder_flexion).gear_ratio: missing"


def test_wrong_type_names_file_and_key(robot_copy):
    path = robot_copy(r"^width = 640$", 'width = "640"')
    assert refused(path) == "bert.toml: camera.width: must be an integer, got a string"


def test_out_of_range_names_file_key_and_value(robot_copy):
    path = robot_copy(r'(name = "shoulder_abduction"[^\[]*?)max_speed_rad_s = 0\.5', r"\1max_speed_rad_s = -1")
    assert refused(path) == "bert.toml: joint[3] (shoulder_abduction).max_speed_rad_s: must be > 0, got -1"


def test_upper_limit_below_lower_is_refused(robot_copy):
    path = robot_copy(r"^upper_rad = 1\.0$", "upper_rad = -0.5")   # neck_pan
    assert refused(path).startswith("bert.toml: joint[0] (neck_pan).upper_rad: must be >= 0")


def test_duplicate_can_node_is_refused(robot_copy):
    path = robot_copy(r"^can_node_id = 2$", "can_node_id = 1")
    assert refused(path) == "bert.toml: joint[1] (neck_tilt).can_node_id: duplicate CAN node ID 1"


def test_an_unknown_key_is_refused_with_the_key_it_most_likely_meant(robot_copy):
    path = robot_copy(r"^fx = 525\.0$", "fxx = 525.0")
    assert refused(path) == "bert.toml: camera.fxx: unknown key (did you mean fx?)"


def test_a_homing_uncertainty_that_leaves_no_exploratory_range_is_refused(robot_copy):
    path = robot_copy(r"^homing_uncertainty_rad = 0\.08$", "homing_uncertainty_rad = 2.0")   # neck_pan, [-1, 1]
    assert refused(path) == ("bert.toml: joint[0] (neck_pan).homing_uncertainty_rad: must be >= 0 and less than "
                             "the farther limit, got 2")


def test_the_onboard_reader_and_this_one_agree_on_what_they_take(robot_copy):
    # Each was refused by one reader and taken by the other: a principal point on the last pixel's half and a
    # UTF-8 byte order mark. Both readers take both now, being one.
    path = robot_copy(r"^cx = 319\.5$", "cx = 639.5")
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes())
    assert load_robot_description(path).camera.cx == 639.5


def test_joint_missing_from_the_mjcf_is_refused(robot_copy):
    path = robot_copy(r'<joint name="elbow_flexion"', '<joint name="elbow"', "bert.xml")
    assert refused(path) == "bert.toml: joint[5] (elbow_flexion).name: no hinge joint named 'elbow_flexion' in bert.xml"


def test_mjcf_joint_missing_from_the_toml_is_refused(robot_copy):
    robot_copy(r'(<joint name="wrist_deviation".*\n)', r'\1<joint name="thumb" axis="1 0 0"/>\n', "bert.xml")
    path = robot_copy(r'(<key name="start" qpos="[^"]*)"', r'\1 0"', "bert.xml")
    assert refused(path) == "bert.xml: joint 'thumb' is not described in bert.toml"


def test_joints_out_of_chain_order_are_refused(robot_copy):
    # Swap the names of shoulder_flexion and elbow_flexion in the TOML: the order no longer follows the arm.
    robot_copy(r'^name = "shoulder_flexion"$', 'name = "TMP"')
    robot_copy(r'^name = "elbow_flexion"$', 'name = "shoulder_flexion"')
    path = robot_copy(r'^name = "TMP"$', 'name = "elbow_flexion"')
    assert refused(path) == ("bert.toml: joint[3] (shoulder_abduction).name: listed after elbow_flexion in "
                             "group 'arm' but not further along the chain in bert.xml")


def test_missing_hand_body_is_refused(robot_copy):
    path = robot_copy(r'^hand_body = "hand"', 'hand_body = "palm"')
    assert refused(path) == "bert.toml: robot.hand_body: no body named 'palm' in bert.xml"


def test_wrist_joint_must_be_a_joint_of_the_file(robot_copy):
    path = robot_copy(r'^wrist_joint = "wrist_pronation"', 'wrist_joint = "wrist_turn"')
    assert refused(path) == "bert.toml: robot.wrist_joint: 'wrist_turn' is not a joint of the file"


def test_start_pose_outside_the_limits_is_refused(robot_copy):
    path = robot_copy(r'<key name="start" qpos="[^"]*"', '<key name="start" qpos="0 0 0 0 0 0 0 0 0"', "bert.xml")
    # elbow_flexion at 0 is inside [0, 2.3] but an encoder offset of -alpha would read below the limit
    assert "keyframe 'start' puts elbow_flexion at 0.0 rad" in refused(path)


def test_mjcf_that_does_not_load_is_refused(robot_copy):
    path = robot_copy(r"</mujoco>", "", "bert.xml")
    assert refused(path).startswith("bert.xml: MuJoCo cannot load it:")


def test_missing_file_is_named(tmp_path):
    assert str(tmp_path / "nothing.toml") in refused(tmp_path / "nothing.toml")


@pytest.fixture
def rail_copy(robot_files):
    """bert_rail.toml and .xml beside a copy of bert/ (whose bert.xml the rail's MJCF attaches the arm from);
    edit(pattern, replacement, file) rewrites the first match."""
    return robot_files("bert_rail", "bert")


def test_bert_rail_loads_with_a_prismatic_rail_before_the_arm():
    description = load_robot_description(RAIL / "bert_rail.toml")
    rail = description.joints[0]
    assert (rail.name, rail.type, rail.unit) == ("shoulder_rail", PRISMATIC, "m")
    assert (rail.lower_rad, rail.upper_rad, rail.max_speed_rad_s) == (-0.2, 0.2, 0.1)
    assert rail.encoder_count_rad == pytest.approx(0.005 / (2000 * 10.0))   # lead / (counts * gear)
    assert [j.type for j in description.joints[1:]] == ["revolute"] * 7
    assert description.start_positions_rad[0] == 0.0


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
    assert refused(path) == ('bert_rail.toml: joint[0] (shoulder_rail).type: must be "revolute" or "prismatic", '
                             'got "linear"')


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


def test_a_prismatic_wrist_joint_is_refused(rail_copy):
    path = rail_copy(r'^wrist_joint = "wrist_pronation"', 'wrist_joint = "shoulder_rail"')
    assert refused(path) == "bert_rail.toml: robot.wrist_joint: 'shoulder_rail' is prismatic: the wrist joint turns the hand"
