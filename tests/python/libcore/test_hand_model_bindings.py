"""The cloud, icp and surfel modules through amb_core: numpy views, results, errors (Sec. 4.2.3)."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

KINECT = amb_core.Intrinsics(fx=525.0, fy=525.0, cx=319.5, cy=239.5, width=640, height=480)


def render_spheres(spheres, rotation=np.eye(3), translation=np.zeros(3)):
    """uint16 depth (mm) of spheres (centre in the object frame, radius) seen at the given pose."""
    v, u = np.mgrid[0:480, 0:640]
    rays = np.stack([(u - KINECT.cx) / KINECT.fx, (v - KINECT.cy) / KINECT.fy, np.ones(u.shape)], -1)
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    depth = np.full(u.shape, np.inf)
    for centre, radius in spheres:
        c = rotation @ np.asarray(centre) + translation
        b = rays @ c
        disc = b * b - (c @ c - radius * radius)
        t = np.where(disc > 0, b - np.sqrt(np.maximum(disc, 0)), np.inf)
        depth = np.minimum(depth, t * rays[..., 2])
    return np.where(np.isfinite(depth), np.round(depth * 1000), 0).astype(np.uint16)


SPHERES = [((0.0, 0.0, 0.0), 0.06), ((0.07, 0.03, 0.02), 0.025), ((-0.05, 0.06, 0.01), 0.02)]


def make_cloud():
    return amb_core.DepthCloud(640 * 480, KINECT, max_depth_step_m=0.02, erosion_radius_px=2, normal_smoothing_px=2)


def test_icp_recovers_a_known_motion_of_a_surfel_model():
    cloud = make_cloud()
    start = np.array([0.0, 0.0, 0.7])
    cloud.from_frame(render_spheres(SPHERES, translation=start))
    model = amb_core.SurfelModel(capacity=100000, max_points=640 * 480, camera=KINECT)
    T_cam_model = np.eye(4)
    T_cam_model[:3, 3] = start
    stats = model.start(cloud, T_cam_model)
    assert stats["added"] == model.count == cloud.size
    assert not model.positions.flags.owndata and model.positions.shape == (model.count, 3)

    angle = np.radians(2.0)
    rotation = np.array([[np.cos(angle), 0, np.sin(angle)], [0, 1, 0], [-np.sin(angle), 0, np.cos(angle)]])
    moved = start + np.array([0.004, -0.002, 0.003])
    cloud.from_frame(render_spheres(SPHERES, rotation, moved))
    icp = amb_core.ProjectiveIcp(640 * 480, KINECT)
    result = icp.align(model.positions, model.normals, cloud, T_cam_model)
    assert result.status == "AMB_OK" and result.converged and not result.lost
    assert np.abs(result.T_cam_model[:3, 3] - moved).max() < 3e-4
    assert np.degrees(np.arccos((np.trace(result.T_cam_model[:3, :3].T @ rotation) - 1) / 2)) < 0.1


def test_lost_is_a_result_and_bad_arguments_raise():
    cloud = make_cloud()
    cloud.from_frame(render_spheres(SPHERES, translation=np.array([0.0, 0.0, 0.7])))
    icp = amb_core.ProjectiveIcp(640 * 480, KINECT)
    far = np.eye(4)
    far[:3, 3] = [0.5, 0.0, 0.7]  # the model where the frame shows nothing
    result = icp.align(cloud.points.copy(), cloud.normals.copy(), cloud, far)
    assert result.lost and result.status == "AMB_E_LOST"
    np.testing.assert_array_equal(result.T_cam_model, far)
    with pytest.raises(ValueError, match="positions and normals must have the same number of rows"):
        icp.align(cloud.points[:10], cloud.normals[:9], cloud, np.eye(4))
    skewed = np.eye(4)
    skewed[0, 1] = 0.3
    with pytest.raises(amb_core.CoreError, match="T_guess is not a rigid transform"):
        icp.align(cloud.points, cloud.normals, cloud, skewed)
    with pytest.raises(amb_core.CoreError, match="min_inliers"):
        amb_core.ProjectiveIcp(640 * 480, KINECT, min_inliers=2)


def test_step_solvers_recover_motions():
    rng = np.random.default_rng(1)
    source = rng.uniform(-0.1, 0.1, (300, 3)).astype(np.float32) + np.float32([0, 0, 0.7])
    angle = 0.3
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    target = (source @ rotation.T + [0.01, 0.02, -0.03]).astype(np.float32)
    step = amb_core.point_to_point_step(source, target)
    np.testing.assert_allclose(step[:3, :3], rotation, atol=1e-5)
    np.testing.assert_allclose(step[:3, 3], [0.01, 0.02, -0.03], atol=1e-5)
    with pytest.raises(amb_core.CoreError, match="collinear"):
        amb_core.point_to_point_step(source[:2], target[:2])


def test_cloud_box_and_quantile_place_the_hand():
    depth = render_spheres(SPHERES, translation=np.array([0.0, 0.0, 0.7]))
    cloud = make_cloud()
    rect = amb_core.PixelRect(200, 130, 440, 350)
    near = cloud.depth_quantile(depth, rect, 0.0)
    assert near == pytest.approx(depth[depth > 0].min() / 1000)
    box = amb_core.CloudBox.from_rect(KINECT, rect, near)
    assert box.half_size_m[2] * 2 == pytest.approx(near * np.hypot(241 / 525, 221 / 525))
    kept = cloud.from_frame(depth, box=box)
    shifted = box.moved(np.array([[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, box.T_cam_box[2, 3]], [0, 0, 0, 1.0]]))
    assert kept > 5000 and cloud.from_frame(depth, box=shifted) == 0


def test_surfel_model_set_round_trips_and_explains_refusals():
    model = amb_core.SurfelModel(capacity=3, max_points=100, camera=KINECT)
    positions = np.array([[0, 0, 1], [0.1, 0, 1]], np.float32)
    normals = np.array([[0, 0, -1], [0, 0.6, -0.8]], np.float32)
    model.set(positions, normals, np.array([1e-3, 2e-3], np.float32), colours=np.array([[1, 2, 3], [4, 5, 6]], np.uint8),
              confirmations=[2, 5])
    np.testing.assert_array_equal(model.positions, positions)
    np.testing.assert_array_equal(model.radii, np.float32([1e-3, 2e-3]))
    np.testing.assert_array_equal(model.colours[1], [4, 5, 6])
    np.testing.assert_array_equal(model.confirmations, [2, 5])
    model.set(positions, normals, np.array([1e-3, 2e-3], np.float32))
    np.testing.assert_array_equal(model.confirmations, [1, 1])
    with pytest.raises(amb_core.CoreError, match="AMB_E_CAPACITY"):
        model.set(np.zeros((4, 3)), np.tile([0, 0, -1.0], (4, 1)), np.ones(4))
    with pytest.raises(amb_core.CoreError, match="normal of length"):
        model.set(positions, normals * 2, np.ones(2))
