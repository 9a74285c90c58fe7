"""The anthropomorphic hand: a palm and five fingers with long thin phalanges, as closed triangle meshes.

The meshes are generated here (a rounded slab for the palm, a chain of capsules per finger), added to
the hand body of the MuJoCo model, and read back from the compiled model as the ground-truth hand mesh,
so what is rendered and what is called the truth are the same triangles.

The hand is not a plain colour: like a real robot hand (printed parts, joints, screw heads) its surface
has texture at the scale of a few millimetres, mapped by the hand frame's x and z, so that block-matching
optical flow (Sec. 4.2.1) sees the palm move and not only the hand's outline.

Hand frame (the hand body's frame): origin at the wrist centre, z from the wrist towards the fingertips,
y out of the palm, x across the palm towards the thumb. A robot whose MJCF gives its hand body geoms of
its own keeps them; these meshes are added only to a hand body without geoms.
"""
import functools
import math

import mujoco
import numpy as np

from amb_harness.sim.environment import TEXTURE_TEXELS, surface_texture

CAPSULE_SEGMENTS = 12       # around the axis of a phalanx
CAPSULE_CAP_RINGS = 3       # rings of each hemispherical end, pole excluded
PALM_CORNER_SEGMENTS = 6

TEXTURE_SEED = 4221
TEXTURE_SPAN_M = 0.2                # the texture's side on the hand (TEXTURE_TEXELS texels): features of 2-25 mm
TEXTURE_COLOURS = ((0.56, 0.52, 0.47), (0.93, 0.88, 0.80))   # a light printed shell, darker joints
SCREW_COUNT = 60                    # dark screw heads, 2-3 mm across
SCREW_RADIUS_TEXELS = (3, 4)
SCREW_RGB = (0.18, 0.18, 0.2)

PALM_HALF_WIDTH_M = 0.042           # along x
PALM_HALF_THICKNESS_M = 0.013       # along y
PALM_BASE_M, PALM_TOP_M = 0.012, 0.104  # along z
PALM_CORNER_RADIUS_M = 0.014

# name: (knuckle position on the palm, (spread about y, initial flexion) rad, phalanx lengths m, radii m)
FINGERS = {
    "index": ((0.029, 0.0, 0.098), (0.06, 0.10), (0.046, 0.028, 0.022), (0.0072, 0.0068, 0.0062)),
    "middle": ((0.010, 0.0, 0.100), (0.00, 0.10), (0.050, 0.031, 0.024), (0.0074, 0.0070, 0.0064)),
    "ring": ((-0.010, 0.0, 0.099), (-0.05, 0.12), (0.047, 0.029, 0.023), (0.0070, 0.0066, 0.0060)),
    "little": ((-0.029, 0.0, 0.096), (-0.11, 0.14), (0.037, 0.022, 0.019), (0.0064, 0.0060, 0.0055)),
}
FINGER_CURL_RAD = (0.14, 0.20)      # flexion at the two finger joints past the knuckle
THUMB = ((0.036, 0.006, 0.030), (0.040, 0.032, 0.026), (0.0088, 0.0082, 0.0075))
THUMB_DIRECTION = (0.78, 0.30, 0.55)  # out of the palm side, towards the fingers
THUMB_CURL_RAD = (0.15, 0.22)


def hand_parts():
    """The hand as {part name: (vertices (n, 3) m in the hand frame, faces (m, 3) int32)}, each closed
    and wound counter-clockwise seen from outside."""
    parts = {"palm": _palm()}
    for name, (knuckle, (spread, flexion), lengths, radii) in FINGERS.items():
        direction = _rotate_y(_rotate_x(np.array([0.0, 0.0, 1.0]), -flexion), spread)
        parts[name] = _finger(np.array(knuckle), direction, lengths, radii, FINGER_CURL_RAD)
    base, lengths, radii = THUMB
    direction = np.array(THUMB_DIRECTION) / np.linalg.norm(THUMB_DIRECTION)
    parts["thumb"] = _finger(np.array(base), direction, lengths, radii, THUMB_CURL_RAD)
    return parts


def add_hand_meshes(spec, body_name):
    """Adds the generated palm and fingers, with their textured material, to the body `body_name` of a
    MuJoCo spec."""
    texture = spec.add_texture(name=f"{body_name}_texture", type=mujoco.mjtTexture.mjTEXTURE_2D,
                               width=TEXTURE_TEXELS, height=TEXTURE_TEXELS, nchannel=3)
    texture.data = hand_texture()
    material = spec.add_material(name=f"{body_name}_surface", specular=0.2, shininess=0.3)
    material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = texture.name
    body = spec.body(body_name)
    for name, (vertices, faces) in hand_parts().items():
        mesh = spec.add_mesh(name=f"{body_name}_{name}")
        mesh.uservert = vertices.astype(np.float64).ravel().tolist()
        mesh.userface = faces.astype(np.int32).ravel().tolist()
        mesh.usertexcoord = (vertices[:, [0, 2]] / TEXTURE_SPAN_M).ravel().tolist()
        body.add_geom(name=f"{body_name}_{name}", type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh.name,
                      material=material.name, contype=0, conaffinity=0)


@functools.lru_cache(maxsize=1)
def hand_texture():
    """The hand's RGB texels as bytes, the same in every world: value noise between the shell's two
    colours with dark screw heads scattered over it."""
    rng = np.random.default_rng(TEXTURE_SEED)
    texels = surface_texture(rng, *TEXTURE_COLOURS, 0)
    rows, cols = np.indices(texels.shape[:2])
    for row, col, radius in zip(rng.integers(0, TEXTURE_TEXELS, SCREW_COUNT), rng.integers(0, TEXTURE_TEXELS, SCREW_COUNT),
                                rng.integers(SCREW_RADIUS_TEXELS[0], SCREW_RADIUS_TEXELS[1] + 1, SCREW_COUNT)):
        texels[(rows - row) ** 2 + (cols - col) ** 2 <= radius ** 2] = np.rint(255 * np.asarray(SCREW_RGB))
    return texels.tobytes()


def hand_mesh_from_model(model, body_id):
    """The triangles MuJoCo renders for a body, in the body's frame: (vertices (n, 3), faces (m, 3)).
    Raises ValueError when the body has a geom that is not a mesh (then there is no exact truth)."""
    all_vertices, all_faces, offset = [], [], 0
    for geom in np.flatnonzero(model.geom_bodyid == body_id):
        if model.geom_type[geom] != mujoco.mjtGeom.mjGEOM_MESH:
            raise ValueError(f"geom {geom} of the hand body is not a mesh; the hand truth needs triangle meshes")
        mesh = model.geom_dataid[geom]
        first, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        vertices = model.mesh_vert[first:first + count].astype(np.float64)
        rotation = np.empty(9)
        mujoco.mju_quat2Mat(rotation, model.geom_quat[geom])
        all_vertices.append(vertices @ rotation.reshape(3, 3).T + model.geom_pos[geom])
        first_face, face_count = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        all_faces.append(model.mesh_face[first_face:first_face + face_count].astype(np.int32) + offset)
        offset += count
    if not all_vertices:
        raise ValueError("the hand body has no geoms")
    return np.concatenate(all_vertices), np.concatenate(all_faces)


def _finger(knuckle, direction, lengths, radii, curls):
    """A chain of capsules from the knuckle, each bent towards the palm (+y) by the next curl angle."""
    bend_axis = np.cross(direction, [0.0, 1.0, 0.0])
    bend_axis /= np.linalg.norm(bend_axis)
    vertices, faces, start = [], [], knuckle
    for index, (length, radius) in enumerate(zip(lengths, radii)):
        if index > 0:
            direction = _rotate(direction, bend_axis, curls[index - 1])
        end = start + length * direction
        capsule_vertices, capsule_faces = _capsule(start, end, radius)
        faces.append(capsule_faces + sum(len(v) for v in vertices))
        vertices.append(capsule_vertices)
        start = end
    return np.concatenate(vertices), np.concatenate(faces)


def _capsule(start, end, radius):
    """A capsule (cylinder with hemispherical ends) from start to end as rings of vertices between two poles."""
    axis = end - start
    length = np.linalg.norm(axis)
    rings = []  # (height along the axis, ring radius)
    for k in range(1, CAPSULE_CAP_RINGS + 1):
        polar = -math.pi / 2 + k * math.pi / (2 * CAPSULE_CAP_RINGS)
        rings.append((radius * math.sin(polar), radius * math.cos(polar)))
    rings += [(length - height, ring_radius) for height, ring_radius in reversed(rings)]
    local_vertices, faces = _ring_stack(rings, -radius, length + radius)
    return _to_frame(local_vertices, start, axis / length), faces


def _ring_stack(rings, bottom, top):
    """Vertices and faces of a closed surface of revolution about z: a pole at z=bottom, the rings
    (z, radius) in increasing z, a pole at z=top."""
    n = CAPSULE_SEGMENTS
    angles = 2 * math.pi * np.arange(n) / n
    vertices = [np.array([[0.0, 0.0, bottom]])]
    for height, ring_radius in rings:
        vertices.append(np.column_stack([ring_radius * np.cos(angles), ring_radius * np.sin(angles),
                                         np.full(n, height)]))
    vertices.append(np.array([[0.0, 0.0, top]]))
    vertices = np.concatenate(vertices)
    j = np.arange(n)
    ring = lambda i: 1 + i * n  # index of the first vertex of ring i
    faces = [np.column_stack([np.zeros(n, int), ring(0) + (j + 1) % n, ring(0) + j])]
    for i in range(len(rings) - 1):
        a, b = ring(i) + j, ring(i) + (j + 1) % n
        c, d = ring(i + 1) + (j + 1) % n, ring(i + 1) + j
        faces += [np.column_stack([a, b, c]), np.column_stack([a, c, d])]
    top_index = len(vertices) - 1
    last = ring(len(rings) - 1)
    faces.append(np.column_stack([np.full(n, top_index), last + j, last + (j + 1) % n]))
    return vertices, np.concatenate(faces).astype(np.int32)


def _palm():
    """A slab: a rounded rectangle in the x-z plane extruded through the palm's thickness along y."""
    outline = []
    corners = [(PALM_HALF_WIDTH_M, PALM_TOP_M, 0.0), (-PALM_HALF_WIDTH_M, PALM_TOP_M, 0.5 * math.pi),
               (-PALM_HALF_WIDTH_M, PALM_BASE_M, math.pi), (PALM_HALF_WIDTH_M, PALM_BASE_M, 1.5 * math.pi)]
    r = PALM_CORNER_RADIUS_M
    for x, z, start_angle in corners:
        centre = (x - math.copysign(r, x), z - r if z == PALM_TOP_M else z + r)
        for k in range(PALM_CORNER_SEGMENTS + 1):
            angle = start_angle + 0.5 * math.pi * k / PALM_CORNER_SEGMENTS
            outline.append((centre[0] + r * math.cos(angle), centre[1] + r * math.sin(angle)))
    outline = np.array(outline)  # counter-clockwise seen from -y (x right, z up)
    n = len(outline)
    centre_z = 0.5 * (PALM_BASE_M + PALM_TOP_M)
    h = PALM_HALF_THICKNESS_M
    back = np.column_stack([outline[:, 0], np.full(n, -h), outline[:, 1]])
    front = np.column_stack([outline[:, 0], np.full(n, h), outline[:, 1]])
    vertices = np.concatenate([back, front, [[0.0, -h, centre_z], [0.0, h, centre_z]]])
    j = np.arange(n)
    nxt = (j + 1) % n
    back_centre, front_centre = 2 * n, 2 * n + 1
    faces = [np.column_stack([np.full(n, back_centre), j, nxt]),            # faces -y
             np.column_stack([np.full(n, front_centre), n + nxt, n + j]),   # faces +y
             np.column_stack([j, n + j, n + nxt]), np.column_stack([j, n + nxt, nxt])]
    return vertices, np.concatenate(faces).astype(np.int32)


def _to_frame(local_vertices, origin, z_axis):
    """Maps vertices of a frame whose z is z_axis (unit) and whose origin is origin."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(z_axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x_axis = np.cross(helper, z_axis)
    x_axis /= np.linalg.norm(x_axis)
    y_axis = np.cross(z_axis, x_axis)
    return local_vertices @ np.array([x_axis, y_axis, z_axis]) + origin


def _rotate(vector, axis, angle):
    """Rodrigues' rotation of vector about the unit axis."""
    axis = np.asarray(axis, float)
    return (vector * math.cos(angle) + np.cross(axis, vector) * math.sin(angle)
            + axis * np.dot(axis, vector) * (1 - math.cos(angle)))


def _rotate_x(vector, angle):
    return _rotate(vector, [1.0, 0.0, 0.0], angle)


def _rotate_y(vector, angle):
    return _rotate(vector, [0.0, 1.0, 0.0], angle)
