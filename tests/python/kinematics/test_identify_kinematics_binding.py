"""The onboard IdentifyKinematics behaviour driven frame by frame from Python (as the simulator drives it),
on a two-joint arm whose axes the test knows: it asks for sweeps, and ends with the model it measured."""
import json

import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

AXES = [(np.array([0.0, 1.0, 0.0]), np.array([0.1, 0.0, 0.8])),   # robot joint 0
        (np.array([1.0, 0.0, 0.0]), np.array([0.1, 0.1, 0.8]))]   # robot joint 1, after joint 0
HAND = np.eye(4)
HAND[:3, 3] = [0.1, 0.2, 0.7]


def seen(angles):
    T = np.eye(4)
    for (direction, point), angle in zip(AXES, angles):
        T = T @ amb_core.screw_to_transform(direction, point, angle, 0.0)
    return T @ HAND


def test_the_behaviour_sweeps_each_joint_and_returns_the_model(tmp_path):
    joints = [{"name": f"j{i}", "group": "arm", "lower": -1.0, "upper": 1.0, "max_speed": 0.5} for i in range(2)]
    behaviour = amb_core.IdentifyKinematics("two_joints", joints, np.zeros(2), {"reference_frames": 5})
    angles, targets, speeds = np.zeros(2), np.zeros(2), np.zeros(2)
    commands = 0
    for frame in range(30 * 120):
        if behaviour.progress != "running":
            break
        step = np.clip(targets - angles, -speeds / 30, speeds / 30)
        angles = angles + step
        command = behaviour.observe(frame / 30, seen(angles), angles, bool(np.all(angles == targets)))
        if command is not None:
            targets, speeds = command
            commands += 1
    assert behaviour.progress == "done", behaviour.error
    assert commands == 2 * 3  # up, down, home for each joint
    names = [j["name"] for j in behaviour.joints]
    assert names == ["j0", "j1"]
    for identified, (direction, point) in zip(behaviour.joints, AXES):
        fit = identified["fit"]
        np.testing.assert_allclose(fit.joint.direction, direction, atol=1e-9)
        offset = fit.joint.point - point
        assert np.linalg.norm(offset - (offset @ direction) * direction) < 1e-9
    behaviour.write_model(str(tmp_path / "m.json"), str(tmp_path / "dh.csv"), str(tmp_path / "m.urdf"))
    model = json.loads((tmp_path / "m.json").read_text())
    assert [j["name"] for j in model["joints"]] == ["j0", "j1"]
    assert (tmp_path / "m.urdf").read_text().startswith("<?xml")


def test_unknown_settings_and_an_unfinished_model_are_refused():
    joints = [{"name": "j0", "group": "arm", "lower": -1.0, "upper": 1.0, "max_speed": 0.5}]
    with pytest.raises(ValueError, match="unknown setting 'sweep_speed'"):
        amb_core.IdentifyKinematics("x", joints, np.zeros(1), {"sweep_speed": 1.0})
    with pytest.raises(amb_core.InvalidArgument, match="outside its limits"):
        amb_core.IdentifyKinematics("x", joints, np.array([2.0]))
    behaviour = amb_core.IdentifyKinematics("x", joints, np.zeros(1))
    with pytest.raises(RuntimeError, match="not complete"):
        behaviour.model_json()
