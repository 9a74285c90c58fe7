"""The harness's parsers of outside input (amb register's PCD, PLY and depth PNG readers, the robot
description, the simulator's simulation.toml, the kinematic model file, the fixture loader) under Hypothesis: fed the committed inputs of
fuzz/regressions/ (the ones the C++ fuzz targets keep, shared with them where a reader exists on both
sides) and those inputs mutated, each either reads or is refused with its own error, in one line naming
what is wrong; no other exception escapes."""
import argparse
import dataclasses
import shutil
import types

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amb_harness.commands.register import read_cloud
from amb_harness.fixtures.loader import FixtureError, load_fixture
from amb_harness.fixtures.writer import FixtureWriter
from amb_harness.sim.arm_errors import ArmErrorsError, load_arm_error_parameters
from amb_harness.support.model_file import ModelFileError, load_model
from amb_harness.support.paths import ROBOTS, ROOT, robot_files
from amb_harness.support.robot_description import RobotDescriptionError, load_robot_description

REGRESSIONS = ROOT / "fuzz" / "regressions"
# The same examples every run (a gating test); `amb fuzz` is where new inputs are searched for.
EXAMPLES = settings(max_examples=120, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


def committed(*folders, also=()):
    """The committed inputs of folders (and the files also), as bytes; a folder with none fails the test."""
    paths = [p for folder in folders for p in sorted((REGRESSIONS / folder).iterdir())] + list(also)
    assert paths, f"no committed inputs in {folders}"
    return [p.read_bytes() for p in paths]


def mutated(seeds):
    """A seed, some of its bytes replaced, cut at some length, or any bytes at all."""
    edit = st.tuples(st.integers(0, 1 << 20), st.integers(0, 255))

    def apply(seed, edits, cut):
        data = bytearray(seed)
        for at, byte in edits:
            if data:
                data[at % len(data)] = byte
        return bytes(data[:cut]) if cut is not None else bytes(data)
    return st.one_of(st.sampled_from(seeds),
                     st.builds(apply, st.sampled_from(seeds), st.lists(edit, max_size=6),
                               st.one_of(st.none(), st.integers(0, 4096))),
                     st.binary(max_size=512))


def assert_clean_refusal(error):
    message = str(error)
    assert message and "\n" not in message, f"not one line: {message!r}"


def read_or_refuse(read, refusal, *args):
    try:
        read(*args)
    except refusal as error:
        assert_clean_refusal(error)


REGISTER_ARGS = argparse.Namespace(intrinsics="525,525,319.5,239.5", depth_scale=1000.0)


@pytest.fixture(scope="module")
def amb_core():
    import amb_core
    return amb_core


@EXAMPLES
@given(data=mutated(committed("pcd")))
def test_register_reads_a_pcd_or_refuses_it(data, tmp_path, amb_core):
    (tmp_path / "cloud.pcd").write_bytes(data)
    read_or_refuse(read_cloud, SystemExit, amb_core, str(tmp_path / "cloud.pcd"), REGISTER_ARGS)


@EXAMPLES
@given(data=mutated(committed("ply")))
def test_register_reads_a_ply_or_refuses_it(data, tmp_path, amb_core):
    (tmp_path / "cloud.ply").write_bytes(data)
    read_or_refuse(read_cloud, SystemExit, amb_core, str(tmp_path / "cloud.ply"), REGISTER_ARGS)


@EXAMPLES
@given(data=mutated(committed("depth_png")))
def test_register_reads_a_depth_png_or_refuses_it(data, tmp_path, amb_core):
    (tmp_path / "depth.png").write_bytes(data)
    read_or_refuse(read_cloud, SystemExit, amb_core, str(tmp_path / "depth.png"), REGISTER_ARGS)


def robot_texts():
    # The C++ target's inputs hold overrides after a NUL byte: the description is what comes before it.
    return [seed.split(b"\0")[0] for seed in committed("robot_toml", also=robot_files())]


@EXAMPLES
@given(data=mutated(robot_texts()))
def test_a_robot_description_reads_or_is_refused(data, tmp_path):
    # Beside the robots' model files (and their folders, which the models include from), so that a
    # description naming its MJCF finds it.
    work = tmp_path / "work"
    work.mkdir(exist_ok=True)
    path = work / "robot.toml"
    path.write_bytes(data)
    for model in ROBOTS.glob("*/*.xml"):
        for link, target in ((work / model.name, model), (tmp_path / model.parent.name, model.parent)):
            if not link.exists():
                link.symlink_to(target)
    read_or_refuse(load_robot_description, RobotDescriptionError, path)


@EXAMPLES
@given(data=mutated([path.read_bytes() for path in sorted(ROBOTS.glob("*/simulation.toml"))]))
def test_a_simulation_file_reads_or_is_refused(data, tmp_path):
    (tmp_path / "simulation.toml").write_bytes(data)
    bert = load_robot_description()
    read_or_refuse(load_arm_error_parameters, ArmErrorsError, dataclasses.replace(bert, path=tmp_path / "bert.toml"))


@EXAMPLES
@given(data=mutated(committed("model_json")))
def test_a_model_file_reads_or_is_refused(data, tmp_path):
    (tmp_path / "model.json").write_bytes(data)
    read_or_refuse(load_model, ModelFileError, tmp_path / "model.json")


@pytest.fixture(scope="module")
def fixture_files(tmp_path_factory):
    """The text files of a small valid fixture (one frame of 4 x 3 pixels, one joint)."""
    target = tmp_path_factory.mktemp("fixture") / "tiny"
    writer = FixtureWriter(target, ["wrist"])
    writer.add_joint_sample(0.0, [0.0], [0.0])
    frame = types.SimpleNamespace(depth_mm=np.full((3, 4), 700, np.uint16), rgb=np.zeros((3, 4, 3), np.uint8), time_s=0.0)
    truth = types.SimpleNamespace(T_cam_hand=np.eye(4), hand_mask=np.zeros((3, 4), bool), joints_true=[0.0],
                                  joints_measured=[0.0])
    writer.add_frame(frame, truth)
    meta = {"schema_version": 1, "generator_version": 1, "seed": 0, "duration_s": 0.0, "control_rate_hz": 100.0,
            "scenario": {"name": "tiny"}, "robot": {"joints": [{"name": "wrist"}]},
            "camera": {"width": 4, "height": 3, "fx": 5.0, "fy": 5.0, "cx": 1.5, "cy": 1.0, "rate_hz": 30.0}}
    folder = writer.finish(meta, {}, {})
    load_fixture(folder)  # the seed itself reads
    return folder, {name: (folder / name).read_bytes() for name in ("meta.json", "frames.csv", "joints.csv", "truth.json")}


@EXAMPLES
@given(choice=st.data())
def test_a_fixture_loads_or_is_refused(choice, fixture_files, tmp_path):
    folder, texts = fixture_files
    name = choice.draw(st.sampled_from(sorted(texts)))
    data = choice.draw(mutated([texts[name]]))
    copy = tmp_path / "tiny"
    if not copy.exists():
        shutil.copytree(folder, copy)
    for other, text in texts.items():
        (copy / other).write_bytes(data if other == name else text)
    read_or_refuse(load_fixture, FixtureError, copy)
