"""Bad arguments to the simulated world are refused with a message naming what is wrong."""
import numpy as np
import pytest

from amb_harness.sim import SceneOptions, SimWorld


@pytest.mark.parametrize("options, message", [
    (dict(distractors=("pendulum", "ghost")), "unknown distractor 'ghost'; known: periodic, pendulum, random_box"),
    (dict(distractors="pendulum"), "must be a sequence of names"),
    (dict(distractors=("pendulum", "pendulum")), "names one twice"),
    (dict(wall_distance_m=0.1), r"wall_distance_m: must be in \[0.3, 10\] m, got 0.1"),
    (dict(board=(1.0, 0.0, 0.5)), r"board: must be \(\) or \(x, y, z, angle_rad\)"),
    (dict(board=(1.0, 0.0, 0.5, 2.0)), r"with \|angle\| < pi/2, got \(1.0, 0.0, 0.5, 2.0\)"),
    (dict(board=(1.0, float("nan"), 0.5, 0.0)), r"board: must be"),
    (dict(board=1.0), r"board: must be"),
    (dict(flicker="yes"), "must be true or false"),
])
def test_bad_scene_options_are_refused(options, message):
    with pytest.raises(ValueError, match=message):
        SceneOptions(**options)


def test_a_list_of_distractors_is_taken():
    assert SceneOptions(distractors=["periodic"]).distractors == ("periodic",)


@pytest.mark.parametrize("arguments, message", [
    (dict(homing_offsets=[0.0] * 8), "homing_offsets: expected 9 finite values"),
    (dict(homing_offsets=[0.0] * 8 + [0.2]),
     "homing_offsets: wrist_deviation: 0.2 rad is beyond its homing_uncertainty_rad 0.08"),
    (dict(start_positions=[0.0] * 5 + [-0.1] + [0.0] * 3),
     r"start_positions: elbow_flexion: -0.1 rad is outside its range \[0.0, 2.3\]"),
    (dict(start_positions=[np.nan] * 9), "start_positions: expected 9 finite values"),
])
def test_bad_world_arguments_are_refused(description, arguments, message):
    with pytest.raises(ValueError, match=message):
        SimWorld(description, **arguments)


def test_time_only_goes_forward(make_world):
    world = make_world(seed=0)
    with pytest.raises(ValueError, match="advance: dt must be a finite number of seconds >= 0, got -0.1"):
        world.advance(-0.1)
