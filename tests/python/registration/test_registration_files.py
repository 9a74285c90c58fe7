"""Surfel models as PLY read back by a real reader (trimesh), and kd-tree ICP on the real Stanford scans."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")
trimesh = pytest.importorskip("trimesh", reason="trimesh is in setup/requirements.txt")


def test_trimesh_reads_a_surfel_model_with_every_property(tmp_path):
    rng = np.random.default_rng(4)
    n = 300
    positions = rng.uniform(-0.1, 0.1, (n, 3)).astype(np.float32)
    normals = rng.normal(size=(n, 3)).astype(np.float32)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    radii = rng.uniform(0.001, 0.003, n).astype(np.float32)
    colours = rng.integers(0, 256, (n, 3), dtype=np.uint8)
    confirmations = rng.integers(1, 20, n, dtype=np.int32)
    path = tmp_path / "hand.ply"
    amb_core.write_surfel_ply(str(path), positions, normals, radii, colours, confirmations)
    assert not (tmp_path / "hand.ply.tmp").exists()

    cloud = trimesh.load(str(path))
    np.testing.assert_array_equal(np.asarray(cloud.vertices, np.float32), positions)
    vertex = cloud.metadata["_ply_raw"]["vertex"]["data"]
    np.testing.assert_array_equal(np.c_[vertex["nx"], vertex["ny"], vertex["nz"]], normals)
    np.testing.assert_array_equal(vertex["radius"], radii)
    np.testing.assert_array_equal(np.c_[vertex["red"], vertex["green"], vertex["blue"]], colours)
    np.testing.assert_array_equal(vertex["confidence"], confirmations)

    back = amb_core.read_surfel_ply(str(path))
    np.testing.assert_array_equal(back["radii"], radii)
    np.testing.assert_array_equal(back["confirmations"], confirmations)


def test_bad_files_name_themselves(tmp_path):
    with pytest.raises(OSError, match="missing.ply"):
        amb_core.read_point_cloud_ply(str(tmp_path / "missing.ply"))
    (tmp_path / "bad.ply").write_text("ply\nformat ascii 1.0\nelement vertex 1\nproperty float q\nend_header\n1\n")
    with pytest.raises(ValueError, match="bad.ply: the vertices have no x, y and z"):
        amb_core.read_point_cloud_ply(str(tmp_path / "bad.ply"))


def test_point_to_plane_icp_aligns_the_stanford_bunny(shared_data):
    from amb_harness.evals import bunny
    folder = shared_data / "stanford_bunny"
    poses = bunny.read_conf(folder / "bun.conf")
    target, _ = amb_core.read_point_cloud_ply(str(folder / "bun000.ply"))
    source, _ = amb_core.read_point_cloud_ply(str(folder / "bun045.ply"))
    truth = np.linalg.inv(poses["bun000.ply"]) @ poses["bun045.ply"]
    start = bunny.perturbation(np.random.default_rng(1)) @ truth
    T, _, last = bunny.register(source, target, start, "point-to-plane")
    rotation_deg, translation_mm = bunny.errors(T, truth)
    assert bunny.errors(start, truth)[0] == pytest.approx(5.0, abs=1e-6)
    assert rotation_deg < 0.5 and translation_mm < 1.0
    assert last["inlier_fraction"] > 0.9
