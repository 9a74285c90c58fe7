"""The ground truth against the rendering: the hand mesh posed by T_cam_hand and projected with the
intrinsics gives the rendered hand mask; the joint axes are the axes the bodies turn about."""
import numpy as np
import pytest

from amb_harness.sim import SceneOptions, SimWorld
from amb_harness.sim.rasterise import intersection_over_union, predicted_hand_mask, rasterise_depth

# Joint moves from the start pose (index: radians): the wrist turned both ways, bent, the neck moved.
POSES = [{}, {6: 1.2}, {6: -1.2}, {7: -0.9}, {7: 0.6, 8: 0.4}, {0: -0.3, 1: 0.2}]


@pytest.fixture(scope="module")
def posed_truths(description):
    with SimWorld(description, seed=1, scene=SceneOptions(distractors=("pendulum", "random_box"))) as world:
        robot = world.robot_truth()
        start = world.measured_positions()
        truths = []
        for moves in POSES:
            targets = start.copy()
            for joint, delta in moves.items():
                targets[joint] += delta
            world.command(targets)
            while not world.is_settled():
                world.advance(0.1)
            truths.append(world.frame_truth())
        return robot, truths


def test_projected_hand_mesh_reproduces_the_rendered_mask(posed_truths, description):
    robot, truths = posed_truths
    occluded_somewhere = False
    for truth in truths:
        assert truth.hand_mask.sum() > 2000
        predicted = predicted_hand_mask(truth, robot, description.camera)
        # 0.95 is the floor the project asks for; pixel-exact rasterising reaches 0.999 and more.
        assert intersection_over_union(predicted, truth.hand_mask) >= 0.99
        vertices = robot["hand_vertices"] @ truth.T_cam_hand[:3, :3].T + truth.T_cam_hand[:3, 3]
        unoccluded = np.isfinite(rasterise_depth(vertices, robot["hand_faces"], description.camera))
        occluded_somewhere |= unoccluded.sum() > truth.hand_mask.sum() + 200
    assert occluded_somewhere      # the z-test against the rendered depth was needed somewhere


def test_the_poses_differ(posed_truths):
    robot, truths = posed_truths
    centroid = robot["hand_vertices"].mean(axis=0)    # the wrist turns about the hand frame's origin
    positions = np.array([truth.T_cam_hand[:3, :3] @ centroid + truth.T_cam_hand[:3, 3] for truth in truths])
    assert np.linalg.norm(positions - positions[0], axis=1)[1:].min() > 0.01
    assert all(0.4 < truth.T_cam_hand[2, 3] < 1.0 for truth in truths)


def test_start_pose_shows_the_hand_roughly_centred_0_6_to_0_9_m_away(posed_truths, description):
    robot, truths = posed_truths
    centroid = robot["hand_vertices"].mean(axis=0)
    x, y, z = truths[0].T_cam_hand[:3, :3] @ centroid + truths[0].T_cam_hand[:3, 3]
    camera = description.camera
    assert abs(camera.fx * x / z) < 80 and abs(camera.fy * y / z) < 80
    assert 0.6 <= z <= 0.9


def test_hand_mesh_is_closed_and_outward(posed_truths):
    robot, _ = posed_truths
    vertices, faces = robot["hand_vertices"], robot["hand_faces"]
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    edges = {tuple(edge) for edge in directed}
    assert len(edges) == len(directed)                         # no edge used twice in one direction...
    assert all((b, a) in edges for a, b in edges)              # ...and each also in the other: closed
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
    assert 5e-5 < volume < 5e-4                                 # a hand's volume, positive: faces outward


def rotation_about(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def settle(world, targets):
    """Moves to targets and waits until the lag has died away completely (e^-50)."""
    world.command(targets)
    while not world.is_settled():
        world.advance(0.1)
    world.advance(1.0)


def test_joint_axes_are_what_the_bodies_turn_about(make_world, description):
    zero = np.zeros(len(description.joints))
    world = make_world(seed=2, start_positions=zero, homing_offsets=zero)
    robot = world.robot_truth()
    T_base_cam0 = robot["T_base_cam_zero"]
    before = world.frame_truth()
    for index, joint in enumerate(description.joints):
        targets = zero.copy()
        targets[index] = 0.3
        settle(world, targets)
        after = world.frame_truth()
        angle = after.joints_true[index]
        # The body the joint moves: the camera for the neck, the hand for the arm; its motion seen from
        # the camera at the zero pose is a rotation by the joint angle about the joint's axis.
        moved = "camera" if joint.group == "neck" else "hand"
        pose = {"camera": lambda t: t.T_base_cam, "hand": lambda t: t.T_base_cam @ t.T_cam_hand}[moved]
        motion = np.linalg.inv(T_base_cam0) @ pose(after) @ np.linalg.inv(pose(before)) @ T_base_cam0
        direction = robot["joint_axis_directions"][index]
        point = robot["joint_axis_points"][index]
        np.testing.assert_allclose(motion[:3, :3], rotation_about(direction, angle), atol=1e-9)
        np.testing.assert_allclose(motion[:3, :3] @ point + motion[:3, 3], point, atol=1e-9)
        settle(world, zero)
        before = world.frame_truth()
