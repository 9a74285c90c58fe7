"""The arithmetic behind amb eval hand-model and tracking, on cases with known answers."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from amb_harness.metrics import surfel_model
from amb_harness.metrics.tracking import precision_and_accuracy, tracking_errors


def test_distance_to_a_disc_is_along_its_normal_inside_and_to_its_rim_outside():
    centres = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    normals = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    radii = np.array([0.1, 0.1])
    points = np.array([[0.05, 0.0, 0.02],    # above the disc: its height
                       [0.3, 0.0, 0.0],      # in its plane, 0.2 beyond the rim
                       [0.3, 0.0, 0.4]])     # beyond the rim and above: Pythagoras
    d = surfel_model.distances_to_discs(points, centres, normals, radii, neighbours=2)
    np.testing.assert_allclose(d, [0.02, 0.2, np.hypot(0.2, 0.4)], atol=1e-12)


def test_mesh_samples_are_uniform_over_the_area():
    # Two triangles of unequal area: (0,0)-(1,0)-(1,1) and (0,0)-(1,1)-(0,3).
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 3, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    samples = surfel_model.sample_mesh(vertices, faces, 200000, np.random.default_rng(0))
    in_first = np.mean(samples[:, 1] <= samples[:, 0])  # below the diagonal y = x
    assert in_first == pytest.approx(0.5 / 2.0, abs=0.005)  # areas 0.5 and 1.5
    assert np.all(samples[:, 2] == 0)


def about_z(angle):
    return np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])


def test_precision_is_the_spread_of_repeats_and_accuracy_the_error_of_distances():
    # The hand rings along x by 0.5 mm (rms) and about z by 0.1 degrees (rms) while it is measured: the
    # precision holds that motion, the error spread only the tracker's noise.
    rng = np.random.default_rng(2)
    poses = []
    for k in range(8):
        true = np.array([0.01 * k, 0.02 * (k % 2), 0.7])
        phase = rng.uniform(0, 2 * np.pi, 2000)
        ringing = np.outer(np.sqrt(2) * 0.0005 * np.sin(phase), [1, 0, 0])
        true_angles = np.sqrt(2) * np.radians(0.1) * np.sin(phase)
        points = true + ringing + rng.normal(0, [0.0002, 0.0004, 0.0001], (2000, 3))
        angles = true_angles + rng.normal(0, np.radians(0.05), 2000)
        poses.append({"points": points, "rotations": [about_z(a) for a in angles],
                      "true_points": true + ringing, "true_rotations": [about_z(a) for a in true_angles]})
    figures = precision_and_accuracy(poses)
    assert figures["precision_mm_xyz"] == pytest.approx([np.hypot(0.2, 0.5), 0.4, 0.1], rel=0.05)
    assert figures["precision_mm"] == pytest.approx(np.hypot(0.2, 0.5), rel=0.05)
    assert figures["precision_deg_xyz"][2] == pytest.approx(np.hypot(0.05, 0.1), rel=0.05)
    assert figures["error_spread_mm_xyz"] == pytest.approx([0.2, 0.4, 0.1], rel=0.05)
    assert figures["error_spread_mm"] == pytest.approx(0.4, rel=0.05)
    assert figures["error_spread_deg_xyz"][2] == pytest.approx(0.05, rel=0.05)
    assert figures["error_spread_deg"] == pytest.approx(0.05, rel=0.05)
    assert figures["accuracy_mm"] < 0.05  # the means of 2000 repeats fall within 10 um of the truth


def test_tracking_errors_are_the_model_points_offset_and_the_rotation_left_over():
    rng = np.random.default_rng(3)

    def pose(rotvec, translation):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = Rotation.from_rotvec(rotvec).as_matrix(), translation
        return T

    truths = [pose(rng.normal(0, 0.3, 3), rng.normal(0, 0.1, 3) + [0, 0, 0.8]) for _ in range(4)]
    T_hand0_model = np.linalg.inv(truths[0])
    turn, shift = np.array([0.0, 0.0, np.radians(0.5)]), np.array([0.001, -0.002, 0.003])
    model_point = np.array([0.02, 0.01, 0.75])
    # Each tracked pose rotates the model by `turn` about model_point, then shifts it by `shift` in the camera.
    about_point = pose(np.zeros(3), model_point) @ pose(turn, np.zeros(3)) @ pose(np.zeros(3), -model_point)
    tracked = [pose(np.zeros(3), shift) @ T @ T_hand0_model @ about_point for T in truths]
    tracked[2] = None  # a lost frame
    translation, rotation = tracking_errors(tracked, truths, T_hand0_model, model_point)
    assert translation.shape == rotation.shape == (3, 3)
    np.testing.assert_allclose(translation, np.tile(shift, (3, 1)), atol=1e-12)
    np.testing.assert_allclose(rotation, np.tile(turn, (3, 1)), atol=1e-12)


def test_the_model_to_mesh_distance_is_each_surfels_to_the_true_surface():
    # A 10 cm square in z = 0; surfels on it, 1 mm and 5 mm above it, and 2 cm beyond its edge.
    vertices = np.array([[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0], [0, 0.1, 0]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    discs = surfel_model.mesh_as_discs(vertices, faces, np.random.default_rng(4), count=20000)
    rng = np.random.default_rng(5)
    on = np.c_[rng.uniform(0.01, 0.09, (300, 2)), np.zeros(300)]
    positions = np.r_[on, [[0.05, 0.05, 0.001], [0.05, 0.05, 0.005], [0.12, 0.05, 0.0]]]
    shift = np.eye(4)
    figures = surfel_model.model_to_mesh(positions, shift, discs)
    # Of the 303, two are farther than 3 mm (5 mm above, 2 cm beyond); 1 mm above is on the hand.
    assert figures["off_mesh_surfel_fraction"] == pytest.approx(2 / 303)
    # Beyond an edge the discs reach out by up to their radius.
    radius = discs[2][0]
    rms = [1000 * np.sqrt((0.001 ** 2 + 0.005 ** 2 + beyond ** 2) / 303) for beyond in (0.02 - radius, 0.02)]
    assert rms[0] - 0.01 <= figures["model_to_mesh_rms_mm"] <= rms[1] + 0.01
    # The model's frame placed 1 cm above the hand's: every surfel 1 cm off.
    shift[:3, 3] = [0.0, 0.0, 0.01]
    assert surfel_model.model_to_mesh(on, shift, discs)["off_mesh_surfel_fraction"] == 1.0
