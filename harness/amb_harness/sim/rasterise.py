"""An independent check of the renderer: a plain z-buffer rasteriser of a triangle mesh with the pinhole
intrinsics of a camera, and the hand mask it predicts from the ground-truth mesh and pose."""
import numpy as np

NEAR_M = 0.05
OCCLUSION_TOLERANCE_M = 0.003


def rasterise_depth(vertices_cam, faces, camera):
    """Depth (metres, inf where no triangle) of a mesh whose vertices are in the camera frame, a pixel
    covered when its centre is inside a triangle; depth interpolated perspective-correctly (1/z is
    linear in the image)."""
    depth = np.full((camera.height, camera.width), np.inf)
    z = vertices_cam[:, 2]
    safe_z = np.where(z > NEAR_M, z, 1.0)
    u = camera.fx * vertices_cam[:, 0] / safe_z + camera.cx
    v = camera.fy * vertices_cam[:, 1] / safe_z + camera.cy
    for a, b, c in faces[np.all(z[faces] > NEAR_M, axis=1)]:
        # The pixel centres (integer coordinates) in the triangle's bounding box.
        u0 = max(int(np.ceil(min(u[a], u[b], u[c]))), 0)
        u1 = min(int(np.floor(max(u[a], u[b], u[c]))), camera.width - 1)
        v0 = max(int(np.ceil(min(v[a], v[b], v[c]))), 0)
        v1 = min(int(np.floor(max(v[a], v[b], v[c]))), camera.height - 1)
        if u0 > u1 or v0 > v1:
            continue
        area = (u[b] - u[a]) * (v[c] - v[a]) - (u[c] - u[a]) * (v[b] - v[a])
        if area == 0:
            continue
        pu, pv = np.meshgrid(np.arange(u0, u1 + 1), np.arange(v0, v1 + 1))
        # Barycentric weights from the edge functions.
        wa = ((u[b] - pu) * (v[c] - pv) - (u[c] - pu) * (v[b] - pv)) / area
        wb = ((u[c] - pu) * (v[a] - pv) - (u[a] - pu) * (v[c] - pv)) / area
        wc = 1.0 - wa - wb
        inside = (wa >= 0) & (wb >= 0) & (wc >= 0)
        if not inside.any():
            continue
        pixel_depth = 1.0 / (wa / z[a] + wb / z[b] + wc / z[c])
        window = depth[v0:v1 + 1, u0:u1 + 1]
        np.minimum(window, np.where(inside, pixel_depth, np.inf), out=window)
    return depth


def predicted_hand_mask(truth, robot_truth, camera):
    """Where the ground-truth hand mesh, posed by truth.T_cam_hand, is the nearest surface: its
    rasterised depth is no further than the rendered, noise-free depth (so occluders hide it)."""
    vertices = robot_truth["hand_vertices"] @ truth.T_cam_hand[:3, :3].T + truth.T_cam_hand[:3, 3]
    mesh_depth = rasterise_depth(vertices, robot_truth["hand_faces"], camera)
    rendered = truth.depth_noise_free_m
    return np.isfinite(mesh_depth) & (mesh_depth <= np.where(rendered > 0, rendered, np.inf) + OCCLUSION_TOLERANCE_M)


def intersection_over_union(a, b):
    union = np.logical_or(a, b).sum()
    return float(np.logical_and(a, b).sum() / union) if union else 1.0
