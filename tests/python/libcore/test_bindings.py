"""The pybind11 module: numpy in and out, views without copies, libcore errors as exceptions."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

KINECT = amb_core.Intrinsics(fx=525.0, fy=525.0, cx=319.5, cy=239.5, width=640, height=480)


def test_points_are_a_view_of_the_components_memory():
    cloud = amb_core.DepthCloud(max_points=640 * 480, camera=KINECT)
    depth = np.zeros((480, 640), np.uint16)
    depth[10, 20] = 2000
    assert cloud.from_depth(depth) == 1
    points = cloud.points
    assert points.shape == (1, 3) and points.dtype == np.float32
    assert not points.flags.owndata
    np.testing.assert_allclose(points[0], [(20 - 319.5) * 2 / 525, (10 - 239.5) * 2 / 525, 2.0], atol=1e-6)
    assert cloud.pixels[0] == 10 * 640 + 20


def test_capacity_is_an_exception_naming_the_status():
    cloud = amb_core.DepthCloud(max_points=5, camera=KINECT)
    with pytest.raises(amb_core.CoreError, match="AMB_E_CAPACITY.*max_points 5") as caught:
        cloud.from_depth(np.full((480, 640), 900, np.uint16))
    assert caught.value.status == "AMB_E_CAPACITY"


def test_bad_config_is_refused_with_the_reason():
    with pytest.raises(amb_core.CoreError, match="max_points"):
        amb_core.DepthCloud(max_points=0, camera=KINECT)
