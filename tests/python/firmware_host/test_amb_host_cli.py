"""amb-host as a user runs it: --help, --version, config check on good and bad robot descriptions, and
config memory."""
import json
import subprocess

import pytest

from amb_harness.support import paths


@pytest.fixture(scope="module")
def amb_host(build_dir):
    program = paths.amb_host(build_dir)
    if not program.exists():
        pytest.fail(f"{program} was not built")
    return program


def run(program, *args):
    return subprocess.run([str(program), *map(str, args)], capture_output=True, text=True, timeout=30)


def test_help_lists_the_config_command(amb_host):
    result = run(amb_host, "--help")
    assert result.returncode == 0
    assert "config check FILE" in result.stdout


def test_version_names_program_and_libcore(amb_host):
    result = run(amb_host, "--version")
    assert result.returncode == 0
    assert result.stdout.startswith("amb-host ") and "(libcore " in result.stdout


def test_config_check_summarises_the_bert_description(amb_host, repo_root):
    result = run(amb_host, "config", "check", repo_root / "robots" / "bert" / "bert.toml")
    assert result.returncode == 0, result.stderr
    rows = [line.split() for line in result.stdout.splitlines() if line[:1].isdigit()]
    assert [row[1] for row in rows][:3] == ["neck_pan", "neck_tilt", "shoulder_flexion"]
    assert len(rows) == 9
    elbow = rows[5]
    assert elbow[3:5] == ["revolute", "rad"]
    # limits 0..2.3, exploratory [min(0 + 0.08, 0), max(2.3 - 0.08, 0)] (Sec. 5.1.1)
    assert [float(v) for v in elbow[6:10]] == [0.0, 2.3, 0.0, 2.22]


def memory_report(amb_host, path):
    result = run(amb_host, "config", "memory", path, "--json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def test_config_memory_lists_each_layers_libcore_components(amb_host, repo_root):
    report = memory_report(amb_host, repo_root / "robots" / "bert" / "bert.toml")
    layers = {layer["layer"]: layer for layer in report["layers"]}
    assert list(layers) == ["find_hand", "centre", "hand_model", "kinematics"]
    assert [c["component"] for c in layers["hand_model"]["components"]] == ["depth cloud", "ICP", "surfel model"]
    assert [c["component"] for c in layers["centre"]["components"]] == ["block flow", "wave detector", "template tracker"]
    for layer in report["layers"]:
        assert layer["bytes"] == sum(c["bytes_required"] for c in layer["components"]) > 0
    assert report["arena_bytes_total"] == sum(layer["bytes"] for layer in report["layers"])
    assert report["arena_bytes_largest_layer"] == max(layer["bytes"] for layer in report["layers"])


def test_config_memory_holds_each_block_motion_in_four_bytes(amb_host, repo_root, tmp_path):
    """The wave detector's episode (12 s) holds every block's x and y motion per frame in int16: halving the
    camera's rate takes 180 frames of 80 x 60 blocks x 4 bytes from it, and each frame's time (8 bytes),
    delayed signals (64 delays x 4 bytes) and smoothed series (4 bytes), to within the arrays' alignment."""
    bert = repo_root / "robots" / "bert" / "bert.toml"
    text = bert.read_text()
    assert "rate_hz = 30.0" in text
    slower = tmp_path / "bert.toml"
    slower.write_text(text.replace("rate_hz = 30.0", "rate_hz = 15.0").replace('model = "', f'model = "{bert.parent}/'))
    wave = [{c["component"]: c["bytes_required"] for c in memory_report(amb_host, path)["layers"][0]["components"]}
            for path in (bert, slower)]
    assert wave[0]["block flow"] == wave[1]["block flow"]
    expected = 180 * (80 * 60 * 4 + 8 + 64 * 4 + 4)
    assert abs(wave[0]["wave detector"] - wave[1]["wave detector"] - expected) <= 16 * 64


def test_config_memory_refuses_a_description_without_behaviours(amb_host, repo_root, tmp_path):
    text = (repo_root / "robots" / "bert" / "bert.toml").read_text()
    bare = tmp_path / "bare.toml"
    bare.write_text(text[:text.index("[behaviours")])
    result = run(amb_host, "config", "memory", bare)
    assert result.returncode == 1
    assert "no [behaviours] tables" in result.stderr


@pytest.mark.parametrize("robot", ["bert", "bert_rail", "ur5", "iiwa14"])
def test_config_check_agrees_with_the_harness_reader(amb_host, repo_root, robot):
    """Both readers of the same file: types, units, limits and encoder resolution joint by joint."""
    pytest.importorskip("mujoco")
    from amb_harness.support.robot_description import load_robot_description

    path = repo_root / "robots" / robot / f"{robot}.toml"
    description = load_robot_description(path)
    result = run(amb_host, "config", "check", path)
    assert result.returncode == 0, result.stderr
    rows = [line.split() for line in result.stdout.splitlines() if line[:1].isdigit()]
    assert [row[1] for row in rows] == description.joint_names
    for row, joint in zip(rows, description.joints):
        assert row[3:5] == [joint.type, joint.unit], joint.name
        assert [float(v) for v in row[6:8]] == pytest.approx([joint.lower_rad, joint.upper_rad], abs=5e-4)
        assert float(row[12]) == pytest.approx(1.0 / joint.encoder_count_rad, rel=1e-6, abs=0.05), joint.name


def test_config_check_prints_the_rail_in_metres_and_the_wrist_joint(amb_host, repo_root):
    result = run(amb_host, "config", "check", repo_root / "robots" / "bert_rail" / "bert_rail.toml")
    assert result.returncode == 0, result.stderr
    assert "wrist joint 5 (wrist_pronation)" in result.stdout
    rail = next(line.split() for line in result.stdout.splitlines() if line.startswith("0 "))
    assert rail[1:5] == ["shoulder_rail", "arm", "prismatic", "m"]
    # 2000 counts x 10 motor revolutions per 5 mm lead.
    assert float(rail[12]) == pytest.approx(2000 * 10 / 0.005)


def test_config_check_rejects_a_bad_value_naming_file_and_key(amb_host, repo_root, tmp_path):
    text = (repo_root / "robots" / "bert" / "bert.toml").read_text()
    marker = 'name = "shoulder_abduction"'
    head, tail = text.split(marker)
    tail = tail.replace("max_speed_rad_s = 0.5", "max_speed_rad_s = -1", 1)
    bad = tmp_path / "bert.toml"
    bad.write_text(head + marker + tail)
    result = run(amb_host, "config", "check", bad)
    assert result.returncode == 1
    assert f"{bad}: joint[3] (shoulder_abduction).max_speed_rad_s: must be > 0, got -1" in result.stderr


def test_config_check_rejects_a_missing_file(amb_host, tmp_path):
    result = run(amb_host, "config", "check", tmp_path / "absent.toml")
    assert result.returncode == 1
    assert "absent.toml: cannot be read" in result.stderr


@pytest.mark.parametrize("args", [[], ["config"], ["config", "verify", "x.toml"], ["fly"]])
def test_usage_errors_exit_with_2(amb_host, args):
    result = run(amb_host, *args)
    assert result.returncode == 2
    assert result.stderr


@pytest.mark.parametrize("args", [["can"], ["can", "probe", "--fd", "3"], ["can", "sim-epos"], ["can", "decode"]])
def test_can_usage_errors_exit_with_2(amb_host, args):
    result = run(amb_host, *args)
    assert result.returncode == 2
    assert "usage: amb-host can" in result.stderr


@pytest.mark.parametrize("fd", ["99", "0", "4294967299", "-1", "3x"])
def test_can_sim_epos_refuses_what_is_not_an_inherited_socket(amb_host, fd):
    # A closed descriptor, a terminal or file, a number beyond an int: one line at once, not a spinning loop.
    result = run(amb_host, "can", "sim-epos", "--fd", fd)
    assert result.returncode == 2
    reason = "not a file descriptor number" if not fd.isdigit() or int(fd) > 65535 else "not an open SOCK_SEQPACKET socket"
    assert result.stderr.strip() == f"amb-host can sim-epos: --fd {fd}: {reason}"


def test_can_decode_names_a_missing_file(amb_host, tmp_path):
    result = run(amb_host, "can", "decode", tmp_path / "absent.pcapng")
    assert result.returncode == 1
    assert "absent.pcapng: cannot be read" in result.stderr


def test_config_check_reads_the_behaviours_as_the_chain_does(amb_host, repo_root, tmp_path):
    bert = repo_root / "robots" / "bert" / "bert.toml"
    result = run(amb_host, "config", "check", bert)
    assert result.returncode == 0, result.stderr
    assert "behaviours: find_hand waves wrist_flexion; centre moves shoulder_flexion, " in result.stdout
    bad = tmp_path / "bert.toml"
    bad.write_text(bert.read_text().replace('wave_joint = "wrist_flexion"', 'wave_joint = "tail"'))
    result = run(amb_host, "config", "check", bad)
    assert result.returncode == 1
    assert result.stderr.strip() == f"amb-host: {bad}: behaviours.find_hand.wave_joint: 'tail' is not a joint of the file"


def test_run_lists_its_options_and_refuses_an_incomplete_command_line(amb_host):
    result = run(amb_host, "run", "--help")
    assert result.returncode == 0
    for option in ("--robot", "--can", "--camera", "--out", "--layers", "--resume", "--set", "--lockstep"):
        assert option in result.stdout
    result = run(amb_host, "run", "--robot", "robots/bert/bert.toml")
    assert result.returncode == 2
    assert "--robot, --can, --camera and --out are needed" in result.stderr
    result = run(amb_host, "run", "--set", "turn_rad")
    assert result.returncode == 2 and "bad option '--set turn_rad'" in result.stderr


def test_run_checks_settings_and_devices_before_moving_anything(amb_host, repo_root, tmp_path):
    bert = repo_root / "robots" / "bert" / "bert.toml"
    common = ["run", "--robot", bert, "--camera", "", "--out", tmp_path / "models"]
    result = run(amb_host, *common, "--can", "fd:0", "--set", "hand_model.turn_rad=-1")
    assert result.returncode == 1
    assert result.stderr.strip() == (f"amb-host run: {bert}: behaviours.hand_model.turn_rad: must be in "
                                      "(0.0, 3.1415926535897931], got -1.0")
    result = run(amb_host, *common, "--can", "fd:0")
    assert result.returncode == 1
    assert result.stderr.strip() == "amb-host run: --can fd:0: not an open SOCK_SEQPACKET socket"
    result = run(amb_host, *common, "--can", "fd:zero")
    assert result.stderr.strip() == "amb-host run: --can fd:zero: not a file descriptor number"
    assert not (tmp_path / "models").exists()
