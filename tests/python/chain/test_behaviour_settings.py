"""The robot descriptions' [behaviours] tables: what the Python reader keeps of them is what the onboard
chain's reader makes of them, for every robot; a bad key is refused with the chain's one-line message."""
import math

import pytest

from amb_harness.support.behaviour_settings import behaviour_settings
from amb_harness.support.paths import ROBOTS, robot_files
from amb_harness.support.robot_description import exploratory_limits, load_robot_description

ROBOT_FILES = robot_files()


@pytest.mark.parametrize("path", ROBOT_FILES, ids=lambda p: p.stem)
def test_the_python_and_cpp_readers_agree_on_every_key_of_the_file(path):
    description = load_robot_description(path)
    resolved = behaviour_settings(description)
    assert description.behaviours, f"{path.name} has no [behaviours] tables"
    for table, keys in description.behaviours.items():
        for key, value in keys.items():
            assert resolved[table][key] == pytest.approx(value), f"{path.name}: behaviours.{table}.{key}"


@pytest.mark.parametrize("path", ROBOT_FILES, ids=lambda p: p.stem)
def test_every_robots_wave_is_within_its_wave_joints_speed_and_acceleration(path):
    description = load_robot_description(path)
    wave = behaviour_settings(description)["find_hand"]
    joint = description.joints[description.joint_names.index(wave["wave_joint"])]
    lower, upper = exploratory_limits(joint)
    assert lower < 0 < upper
    # Eq. 4.1: gamma = A sin(2 pi f t), peak speed A 2 pi f and acceleration A (2 pi f)^2.
    for frequency in (wave["frequency_hz"], wave["second_frequency_hz"]):
        amplitude = wave["second_amplitude_rad"] or wave["amplitude_rad"] * wave["frequency_hz"] / frequency
        assert amplitude * 2 * math.pi * frequency <= joint.max_speed_rad_s
        assert amplitude * (2 * math.pi * frequency) ** 2 <= joint.max_accel_rad_s2


def test_a_bad_key_is_refused_with_the_chains_message(tmp_path):
    import amb_core
    bert = ROBOTS / "bert" / "bert.toml"
    copy = tmp_path / "bert.toml"
    copy.write_text(bert.read_text().replace("phi_model_deg = 5.0", "phi_model_deg = -5.0"))
    with pytest.raises(ValueError, match=r"bert.toml: behaviours.hand_model.phi_model_deg: must be in \(0.0, 90.0\], got -5.0$"):
        amb_core.behaviour_settings(str(copy))
    with pytest.raises(ValueError, match="behaviours.centre.gain: must be > 0.0, got 0.0"):
        amb_core.behaviour_settings(str(bert), "[centre]\ngain = 0.0\n")
