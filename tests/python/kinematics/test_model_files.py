"""The model's files from the onboard code (amb-host model export): the URDF is accepted by check_urdf
(urdfdom) and loaded by Pinocchio with forward kinematics equal to libcore's within 0.1 mm; the DH table
gives the same poses; a bad model file is refused naming the key."""
import json
import shutil
import subprocess

import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

from amb_harness.support import paths  # noqa: E402
from amb_harness.support.model_file import load_model  # noqa: E402


def random_model(rng, n=9):
    """An arm of n joints (every fourth prismatic) through a box in front of the camera, robot order shuffled."""
    order = rng.permutation(n)
    joints = []
    for i in range(n):
        direction = rng.normal(size=3)
        joints.append({"name": f"joint_{i}", "type": "prismatic" if i % 4 == 3 else "revolute",
                       "robot_joint": int(order[i]), "direction": list(direction / np.linalg.norm(direction)),
                       "point": list(rng.uniform(-0.3, 0.3, 3) + [0, 0, 0.8]),
                       "reference_position": float(rng.uniform(-0.3, 0.3)), "lower": -1.5, "upper": 1.5,
                       "max_speed": 0.5,
                       "measurement": {"poses": 100, "direction_sigma_rad": 1e-3, "point_sigma_m": 1e-4,
                                       "motion_per_reading": 1.0}})
    angle = rng.uniform(0, np.pi)
    axis = rng.normal(size=3)
    hand = amb_core.screw_to_transform(axis / np.linalg.norm(axis), np.zeros(3), angle, 0.0)
    hand[:3, 3] = [0.1, 0.2, 0.7]
    return {"schema": 1, "kind": "amb.kinematic_model", "robot": "random_arm",
            "T_cam_hand_reference": hand.tolist(), "joints": joints}


@pytest.fixture(scope="module")
def amb_host(build_dir):
    program = paths.amb_host(build_dir)
    if not program.exists():
        pytest.fail(f"{program} is not built")
    return program


@pytest.fixture(scope="module")
def exported(amb_host, tmp_path_factory):
    folder = tmp_path_factory.mktemp("model")
    model_path = folder / "model.json"
    model_path.write_text(json.dumps(random_model(np.random.default_rng(1))))
    subprocess.run([amb_host, "model", "export", model_path, "--urdf", folder / "model.urdf",
                    "--dh", folder / "dh.csv"], check=True, capture_output=True, text=True)
    return folder


def test_check_urdf_accepts_the_urdf(exported):
    if shutil.which("check_urdf") is None:
        pytest.fail("check_urdf (Debian liburdfdom-tools) is missing; ./amb installs it")
    result = subprocess.run(["check_urdf", exported / "model.urdf"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "root Link: camera" in result.stdout
    assert "Successfully Parsed XML" in result.stdout


def test_pinocchio_forward_kinematics_equals_libcores(exported):
    pinocchio = pytest.importorskip("pinocchio", reason="pin is in setup/requirements.txt")
    model = load_model(exported / "model.json")
    chain = model.chain()
    robot = pinocchio.buildModelFromUrdf(str(exported / "model.urdf"))
    data = robot.createData()
    hand = robot.getFrameId("hand")
    # Pinocchio orders its configuration by the tree; map each joint to the robot reading that drives it.
    reading_of = {j["name"]: j["robot_joint"] for j in model.joints}
    lower, upper = model.limits_in_robot_order()
    rng = np.random.default_rng(2)
    worst = 0.0
    for _ in range(50):
        readings = rng.uniform(lower, upper)
        q = np.zeros(robot.nq)
        for joint_id in range(1, robot.njoints):
            q[robot.joints[joint_id].idx_q] = readings[reading_of[robot.names[joint_id]]]
        pinocchio.framesForwardKinematics(robot, data, q)
        theirs = data.oMf[hand].homogeneous
        ours = chain.forward(readings)
        worst = max(worst, np.linalg.norm(theirs[:3, 3] - ours[:3, 3]))
        np.testing.assert_allclose(theirs[:3, :3], ours[:3, :3], atol=1e-9)
    assert worst < 1e-4, f"{worst * 1e3:.6f} mm"
    # Limits travel with the joints.
    for joint_id in range(1, robot.njoints):
        idx = robot.joints[joint_id].idx_q
        assert robot.lowerPositionLimit[idx] == pytest.approx(-1.5)
        assert robot.upperPositionLimit[idx] == pytest.approx(1.5)


def test_dh_table_gives_the_same_poses(exported):
    model = load_model(exported / "model.json")
    chain = model.chain()
    lines = (exported / "dh.csv").read_text().splitlines()
    base = np.array(lines[0].split(":")[1].split(), float).reshape(4, 4)
    tool = np.array(lines[1].split(":")[1].split(), float).reshape(4, 4)
    assert lines[2] == "name,type,robot_joint,theta_rad,d_m,a_m,alpha_rad"
    rows = [line.split(",") for line in lines[3:]]
    rng = np.random.default_rng(3)
    for _ in range(20):
        readings = rng.uniform(-1.5, 1.5, model.joint_count)
        T = base.copy()
        for name, kind, robot_joint, theta, d, a, alpha in rows:
            theta, d, a, alpha = float(theta), float(d), float(a), float(alpha)
            reading = readings[int(robot_joint)]
            theta, d = (theta + reading, d) if kind == "revolute" else (theta, d + reading)
            ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
            T = T @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                              [0, sa, ca, d], [0, 0, 0, 1]])
        np.testing.assert_allclose(T @ tool, chain.forward(readings), atol=1e-9)


def test_a_bad_model_is_refused_naming_the_key(amb_host, tmp_path):
    document = random_model(np.random.default_rng(4))
    document["joints"][2]["direction"] = [0.0, 2.0, 0.0]
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    result = subprocess.run([amb_host, "model", "check", path], capture_output=True, text=True)
    assert result.returncode == 1
    assert "joint 2 direction has length 2" in result.stderr
    result = subprocess.run([amb_host, "model", "export", path], capture_output=True, text=True)
    assert result.returncode == 2  # nothing to export: a usage error


def test_export_replaces_both_files_or_neither_and_never_the_model(amb_host, tmp_path):
    model = tmp_path / "model.json"
    model.write_text(json.dumps(random_model(np.random.default_rng(5))))
    urdf, dh = tmp_path / "model.urdf", tmp_path / "dh.csv"
    urdf.write_text("old urdf")
    urdf.chmod(0o600)

    def export(*args):
        return subprocess.run([amb_host, "model", "export", model, *args], capture_output=True, text=True)
    # A DH table that cannot be written (its folder is missing): the URDF is not replaced either.
    result = export("--urdf", urdf, "--dh", tmp_path / "missing" / "dh.csv")
    assert result.returncode == 1 and "dh.csv: cannot create its temporary file" in result.stderr
    assert urdf.read_text() == "old urdf"
    # Both outputs one file, or an output that is the model itself: refused, nothing written.
    result = export("--urdf", urdf, "--dh", urdf)
    assert result.returncode == 1 and "--urdf and --dh name the same file" in result.stderr
    result = export("--urdf", model)
    assert result.returncode == 1 and "is the model itself" in result.stderr
    assert json.loads(model.read_text())["kind"] == "amb.kinematic_model"
    assert urdf.read_text() == "old urdf"
    # A good export replaces both and keeps the URDF's owner-only permissions.
    assert export("--urdf", urdf, "--dh", dh).returncode == 0
    assert urdf.read_text().startswith("<?xml") and dh.read_text()
    assert urdf.stat().st_mode & 0o777 == 0o600
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dh.csv", "model.json", "model.urdf"]
