"""amb_core's one exception hierarchy: a bad configuration of each binding raises amb_core.Error (the class of
its kind, and the built-in class it also is), with a message naming what is wrong and a .code."""
import numpy as np
import pytest

from amb_harness.support.core import amb_core
from amb_harness.support.paths import ROBOTS

KINECT = amb_core.Intrinsics(fx=525.0, fy=525.0, cx=319.5, cy=239.5, width=640, height=480)
BERT = str(ROBOTS / "bert" / "bert.toml")

BAD_CONFIGURATIONS = {
    "DepthCloud": lambda: amb_core.DepthCloud(max_points=0, camera=KINECT),
    "ProjectiveIcp": lambda: amb_core.ProjectiveIcp(0, KINECT, 30, 0.02, 0.7, 1e-4, 2e-5, 100, 0.2, True, True, 4, 0.005),
    "SurfelModel": lambda: amb_core.SurfelModel(capacity=0, max_points=10, camera=KINECT),
    "HandTracker": lambda: amb_core.HandTracker(KINECT, 0.4, 4.0, phi_model_deg=5.0),
    "BlockFlow": lambda: amb_core.BlockFlow(640, 480, kernel="mmx"),
    "WaveDetector": lambda: amb_core.WaveDetector(80, 60, max_frames=0),
    "TemplateTracker": lambda: amb_core.TemplateTracker(640, 480, max_template_pixels=0, search_radius=8),
    "BoxModel": lambda: amb_core.BoxModel(max_edge_points=0),
    "BoxTracker": lambda: amb_core.BoxTracker([525.0, 525.0, 319.5, 239.5, 640]),
    "AxisFit": lambda: amb_core.AxisFit(max_poses=0, min_rotation_rad=0.1),
    "Chain": lambda: amb_core.Chain(max_joints=0),
    "DirectL": lambda: amb_core.DirectL(max_dimensions=0, max_rectangles=10),
    "Joint": lambda: amb_core.Joint("helical", 0, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
    "IdentifyKinematics": lambda: amb_core.IdentifyKinematics(
        "x", [{"name": "j0", "group": "arm", "lower": -1.0, "upper": 1.0, "max_speed": 0.5}], np.zeros(1),
        {"sweep_speed": 1.0}),
    "behaviour_settings": lambda: amb_core.behaviour_settings(BERT, "[hand_model]\nd_max_m = -1.0\n"),
    "check_robot_description": lambda: amb_core.check_robot_description(b"[robot]\nname = 3\n", "bad.toml"),
    "register_clouds": lambda: amb_core.register_clouds(np.zeros((10, 3), np.float32), np.zeros((10, 3), np.float32),
                                                        np.eye(4), method="point-to-line"),
}


@pytest.mark.parametrize("binding", sorted(BAD_CONFIGURATIONS))
def test_a_bad_configuration_raises_amb_core_error(binding):
    with pytest.raises(amb_core.Error) as raised:
        BAD_CONFIGURATIONS[binding]()
    error = raised.value
    assert isinstance(error, (ValueError, RuntimeError, OSError)), type(error).__mro__
    assert str(error) and "\n" not in str(error), str(error)
    assert isinstance(error.code, str) and error.code, error.code


def test_each_kind_is_its_own_class_and_also_the_built_in_one():
    assert issubclass(amb_core.InvalidArgument, ValueError) and issubclass(amb_core.OutOfLimits, ValueError)
    assert issubclass(amb_core.IoError, OSError) and issubclass(amb_core.CoreError, RuntimeError)
    for name in ("InvalidArgument", "OutOfLimits", "IoError", "NotFound", "Timeout", "DeviceError", "Fault", "CoreError"):
        assert issubclass(getattr(amb_core, name), amb_core.Error), name


def test_a_libcore_failure_keeps_its_status_name():
    with pytest.raises(amb_core.CoreError) as raised:
        amb_core.DepthCloud(max_points=0, camera=KINECT)
    assert raised.value.status == raised.value.code == "AMB_E_INVALID_ARGUMENT"


def test_a_missing_file_is_an_io_error_naming_it(tmp_path):
    with pytest.raises(amb_core.IoError, match="missing.ply") as raised:
        amb_core.read_point_cloud_ply(str(tmp_path / "missing.ply"))
    assert raised.value.code == "io_error"
