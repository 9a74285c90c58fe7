"""amb register as a user runs it: bad numbers are refused in one line before anything is read, a start
transform whose first number is negative is a value, and vertices without a position are dropped."""
import json

import numpy as np
import pytest

from amb_harness import cli


def parsed(*argv):
    return cli.build_parser().parse_known_args(cli.lists_as_values(["register", "a.ply", "b.ply", *argv]))[0]


@pytest.mark.parametrize("option, value, why", [("--max-distance", "nan", "a positive number"),
                                                ("--max-distance", "-0.1", "a positive number"),
                                                ("--max-distance", "inf", "a positive number"),
                                                ("--max-iterations", "0", "at least 1"),
                                                ("--depth-scale", "0", "a positive number")])
def test_bad_numbers_are_refused_naming_the_option(option, value, why, capsys):
    with pytest.raises(SystemExit) as stop:
        parsed(f"{option}={value}")
    assert stop.value.code == 2
    error = capsys.readouterr().err
    assert option in error and why in error


def test_a_start_transform_whose_first_number_is_negative_is_a_value():
    init = "-0.9," + ",".join(["0"] * 15)
    assert parsed("--init", init).init == init
    assert parsed("--max-distance", "0.02").max_distance == 0.02


def binary_ply(path, points):
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(points)}\n"
              "property float x\nproperty float y\nproperty float z\nend_header\n")
    path.write_bytes(header.encode() + np.asarray(points, "<f4").tobytes())


def test_vertices_without_a_position_are_dropped_and_the_rest_registered(tmp_path, capfd):
    rng = np.random.default_rng(1)
    xy = rng.uniform(-0.1, 0.1, (3000, 2))
    target = np.c_[xy, 0.8 + 0.02 * np.sin(25 * xy[:, 0]) * np.cos(20 * xy[:, 1])]
    source = target - [0.004, -0.002, 0.003]
    source[::50] = np.nan   # a scanner's "no return"
    source[1::97, 2] = np.inf
    binary_ply(tmp_path / "source.ply", source)
    binary_ply(tmp_path / "target.ply", target)
    code = cli.main(["register", str(tmp_path / "source.ply"), str(tmp_path / "target.ply"), "--json"])
    metrics = json.loads(capfd.readouterr().out.strip().splitlines()[-1])["metrics"]
    assert code == 0 and metrics["converged"]
    assert np.allclose(np.asarray(metrics["transform"])[:3, 3], [0.004, -0.002, 0.003], atol=5e-4)
    assert np.allclose(np.asarray(metrics["transform"])[:3, :3], np.eye(3), atol=5e-3)


@pytest.mark.parametrize("name, content", [("broken.pcd", b"VERSION 0.7\nFIELDS x y z\n"),
                                           ("binary.pcd", b"\xff\xfe\x00garbage\n" * 3),
                                           ("depth.png", b"not a png at all")])
def test_a_malformed_cloud_is_one_line_naming_the_file(tmp_path, name, content):
    (tmp_path / name).write_bytes(content)
    binary_ply(tmp_path / "target.ply", np.zeros((10, 3)))
    with pytest.raises(SystemExit) as stop:
        cli.main(["register", str(tmp_path / name), str(tmp_path / "target.ply"), "--intrinsics", "500,500,320,240",
                  "--depth-scale", "1000"])
    message = str(stop.value.code)
    assert message.startswith(f"amb register: {tmp_path / name}: not a") and "\n" not in message
