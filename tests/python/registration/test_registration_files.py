"""Surfel models as PLY read back by a real reader (trimesh), and kd-tree ICP with its defaults on the real
Stanford scans."""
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


@pytest.mark.parametrize("source_name, target_name", [("bun045.ply", "bun000.ply"), ("bun090.ply", "bun000.ply"),
                                                       ("bun090.ply", "bun045.ply")])
def test_the_default_icp_aligns_the_real_stanford_scans_from_5_degrees_and_1_cm_off(shared_data, source_name,
                                                                                    target_name):
    from amb_harness.fixtures import stanford_scans
    from amb_harness.support.rotations import rotation_angle_deg
    folder = shared_data / "stanford_bunny"
    truth = stanford_scans.true_transform(stanford_scans.read_conf(folder / "bun.conf"), source_name, target_name)
    source, target = stanford_scans.read_scan(folder, source_name), stanford_scans.read_scan(folder, target_name)
    start = stanford_scans.perturbation(np.random.default_rng(1), 5.0, 0.01) @ truth
    assert rotation_angle_deg(truth[:3, :3].T @ start[:3, :3]) == pytest.approx(5.0, abs=1e-6)
    result = amb_core.register_clouds(source, target, start)   # the defaults of amb register
    T = result["transform"]
    assert rotation_angle_deg(truth[:3, :3].T @ T[:3, :3]) < 0.5
    assert 1000 * np.linalg.norm(T[:3, 3] - truth[:3, 3]) < 1.0
    assert result["converged"]
    spacing = result["point_spacing_m"]
    assert 0.0004 < spacing < 0.0007   # the scans' own resolution, about half a millimetre
    assert result["gates_m"][0] == pytest.approx(32 * spacing) and result["gates_m"][-1] == pytest.approx(2 * spacing)
