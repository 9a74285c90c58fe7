"""A surfel model of the hand against the true hand mesh, both ways.

Mesh to model, as in Sec. 4.3.3 (where MeshLab sampled a 3dMD scan): points sampled on the mesh that some
view saw, and each one's distance to the model's nearest disc. Mesh points no view could have seen (the
mesh's inside, the wrist's cut) are not measured. Model to mesh: each surfel's distance to the true surface,
which shows what is in the model but not on the hand (a wrist housing, the background); the mesh is taken
as MESH_DISCS overlapping discs on its faces, so the distance is the surface's to within a fraction of a
millimetre (beyond an open edge, such as the wrist's cut, to within a disc's radius, half a millimetre)."""
import numpy as np
from scipy.spatial import cKDTree

MESH_SAMPLES = 20000
VISIBLE_TOLERANCE_M = 0.003
COVERED_WITHIN_M = 0.003
MESH_DISCS = 200000
OFF_MESH_M = 0.003          # a surfel farther from the true surface is not on the hand


def sample_triangles(vertices, faces, count, rng):
    """Points uniformly distributed over the triangles' area, the index of each one's triangle, and the
    triangles' total area."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    areas = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    chosen = rng.choice(len(faces), size=count, p=areas / areas.sum())
    r1, r2 = rng.random(count), rng.random(count)
    s = np.sqrt(r1)
    points = (1 - s)[:, None] * a[chosen] + (s * (1 - r2))[:, None] * b[chosen] + (s * r2)[:, None] * c[chosen]
    return points, chosen, float(areas.sum())


def sample_mesh(vertices, faces, count, rng):
    """Points uniformly distributed over the triangles' area."""
    return sample_triangles(vertices, faces, count, rng)[0]


def mesh_as_discs(vertices, faces, rng, count=MESH_DISCS):
    """The mesh as count discs (centres, unit normals, radii) on its faces, each twice the radius of the
    area it stands for, so that together they cover the surface."""
    centres, chosen, area = sample_triangles(vertices, faces, count, rng)
    a, b, c = (vertices[faces[chosen, k]] for k in range(3))
    normals = np.cross(b - a, c - a)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return centres, normals, np.full(count, 2.0 * np.sqrt(area / (np.pi * count)))


def seen_mask(samples_hand, views, camera):
    """Which samples (hand frame) some view saw: in the image and not behind the noise-free depth there.
    views: (T_cam_hand, noise-free depth in metres) pairs."""
    seen = np.zeros(len(samples_hand), bool)
    homogeneous = np.c_[samples_hand, np.ones(len(samples_hand))]
    for T_cam_hand, depth_m in views:
        p = homogeneous @ T_cam_hand.T
        z = p[:, 2]
        u = np.rint(camera.fx * p[:, 0] / z + camera.cx).astype(int)
        v = np.rint(camera.fy * p[:, 1] / z + camera.cy).astype(int)
        inside = (z > 0) & (u >= 0) & (v >= 0) & (u < camera.width) & (v < camera.height)
        depth = np.zeros(len(z))
        depth[inside] = depth_m[v[inside], u[inside]]
        seen |= inside & (depth > 0) & (np.abs(depth - z) < VISIBLE_TOLERANCE_M)
    return seen


def distances_to_discs(points, centres, normals, radii, neighbours=4):
    """Distance from each point to the nearest of the discs (centre, normal, radius) among its nearest centres."""
    _, index = cKDTree(centres).query(points, k=neighbours)
    offset = points[:, None, :] - centres[index]
    along = np.einsum("ijk,ijk->ij", offset, normals[index])
    across = np.linalg.norm(offset - along[..., None] * normals[index], axis=2)
    beyond = np.maximum(across - radii[index], 0.0)
    return np.sqrt(along ** 2 + beyond ** 2).min(axis=1)


def model_against_mesh(positions, normals, radii, T_hand_model, seen_samples_hand):
    """rms_mm (of the seen samples' distances to the model) and coverage (the fraction within
    COVERED_WITHIN_M) of a model whose frame sits at T_hand_model in the hand's."""
    centres = positions @ T_hand_model[:3, :3].T + T_hand_model[:3, 3]
    turned = normals @ T_hand_model[:3, :3].T
    d = distances_to_discs(seen_samples_hand, centres, turned, radii)
    return {"rms_mm": float(1000 * np.sqrt(np.mean(d ** 2))), "coverage": float(np.mean(d < COVERED_WITHIN_M))}


def model_to_mesh(positions, T_hand_model, mesh_discs):
    """model_to_mesh_rms_mm (each surfel centre's distance to the true surface) and off_mesh_surfel_fraction
    (the share farther than OFF_MESH_M) of a model whose frame sits at T_hand_model in the hand's."""
    centres = positions @ T_hand_model[:3, :3].T + T_hand_model[:3, 3]
    d = distances_to_discs(centres, *mesh_discs)
    return {"model_to_mesh_rms_mm": float(1000 * np.sqrt(np.mean(d ** 2))),
            "off_mesh_surfel_fraction": float(np.mean(d > OFF_MESH_M))}
