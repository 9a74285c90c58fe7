"""The room around the robot: a table in front of it, a wall behind the hand, a floor and the lights, and
where a scene asks for one, a flat board (the target of the Kinect's lateral noise).

Every surface carries a procedural texture (multi-scale value noise, the table also a checker) so that
block-matching optical flow finds structure in every 8x8 block of the background. The textures are the
same in every world: they are drawn from a fixed seed of their own.
"""
import functools
import math

import mujoco
import numpy as np

TEXTURE_SEED = 20160
TEXTURE_TEXELS = 512
FLOOR_Z_M = -0.75                  # the floor, below the robot's base origin (its waist)
TABLE_TOP_Z_M = -0.04
TABLE_NEAR_X_M, TABLE_FAR_X_M = 0.32, 1.3
TABLE_HALF_WIDTH_M = 0.8
TABLE_THICKNESS_M = 0.03
WALL_HALF_WIDTH_M, WALL_TOP_Z_M = 3.0, 2.2
BOARD_HALF_WIDTH_M, BOARD_HALF_HEIGHT_M = 0.3, 0.4

# name: (colour at noise 0, colour at noise 1, texture repeats per metre, checker squares per side or 0)
SURFACES = {
    "wall": ((0.80, 0.76, 0.66), (0.38, 0.45, 0.55), 2.0, 0),
    "table": ((0.55, 0.36, 0.20), (0.80, 0.62, 0.40), 2.0, 16),
    "floor": ((0.30, 0.30, 0.32), (0.62, 0.60, 0.56), 1.0, 0),
    "cloth": ((0.10, 0.16, 0.35), (0.45, 0.50, 0.62), 3.0, 0),   # the random box's
}


def add_environment(spec, scene):
    """Adds the floor, the wall, the table (when scene.table) and the lights to a MuJoCo spec."""
    for name, texels in surface_textures().items():
        repeat = SURFACES[name][2]
        # Planes take a 2D texture; a box (the cloth of the random box) a cube one, the same on each face.
        kind = mujoco.mjtTexture.mjTEXTURE_CUBE if name == "cloth" else mujoco.mjtTexture.mjTEXTURE_2D
        texture = spec.add_texture(name=f"{name}_texture", type=kind, width=TEXTURE_TEXELS,
                                   height=TEXTURE_TEXELS, nchannel=3)
        texture.data = texels
        material = spec.add_material(name=f"{name}_surface", texrepeat=[repeat, repeat], texuniform=True,
                                     specular=0.1, shininess=0.1)
        material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = texture.name
    world = spec.worldbody
    wall_x = scene.wall_distance_m
    floor_half_length = 0.5 * (wall_x + 1.0)
    world.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, material="floor_surface",
                   pos=[wall_x - floor_half_length, 0.0, FLOOR_Z_M],
                   size=[floor_half_length, WALL_HALF_WIDTH_M, 0.1], contype=0, conaffinity=0)
    wall_half_height = 0.5 * (WALL_TOP_Z_M - FLOOR_Z_M)
    # A plane faces its local +z; the wall faces the robot (-x).
    world.add_geom(name="wall", type=mujoco.mjtGeom.mjGEOM_PLANE, material="wall_surface",
                   pos=[wall_x, 0.0, FLOOR_Z_M + wall_half_height], quat=_quat_about_y(-math.pi / 2),
                   size=[wall_half_height, WALL_HALF_WIDTH_M, 0.1], contype=0, conaffinity=0)
    far_x = min(TABLE_FAR_X_M, wall_x - 0.02)
    if scene.table and far_x > TABLE_NEAR_X_M:
        _add_table(world, TABLE_NEAR_X_M, far_x)
    if scene.board:
        _add_board(world, *scene.board)
    world.add_light(name="ceiling", pos=[0.6, 0.3, 2.4], dir=[0.1, -0.1, -1.0], diffuse=[0.55, 0.55, 0.52],
                    ambient=[0.15, 0.15, 0.15], specular=[0.1, 0.1, 0.1], castshadow=False)
    world.add_light(name="window", pos=[0.0, 2.0, 1.2], dir=[0.5, -1.0, -0.4], diffuse=[0.25, 0.26, 0.3],
                    specular=[0.0, 0.0, 0.0], castshadow=False)


@functools.lru_cache(maxsize=1)
def surface_textures():
    """{surface name: RGB texels as bytes}, the same in every world (made once per process)."""
    rng = np.random.default_rng(TEXTURE_SEED)
    return {name: surface_texture(rng, low, high, checker).tobytes()
            for name, (low, high, _, checker) in SURFACES.items()}


def surface_texture(rng, low, high, checker_cells):
    """A TEXTURE_TEXELS square RGB texture: value noise of cells from 4 to 64 texels blended between two
    colours, a fine speckle, and optionally a checker of checker_cells squares per side."""
    n = TEXTURE_TEXELS
    noise = np.zeros((n, n))
    weight_sum = 0.0
    for cell, weight in ((64, 1.0), (32, 0.8), (16, 0.6), (8, 0.5), (4, 0.4)):
        noise += weight * value_noise(rng, n, cell)
        weight_sum += weight
    noise /= weight_sum
    noise = (noise - noise.min()) / (noise.max() - noise.min())
    if checker_cells:
        rows, cols = np.indices((n, n)) * checker_cells // n
        noise = 0.65 * noise + 0.35 * ((rows + cols) % 2)
    colour = np.asarray(low) + noise[..., None] * (np.asarray(high) - np.asarray(low))
    colour *= 1.0 + 0.08 * rng.standard_normal((n, n, 1))
    return np.clip(np.rint(255 * colour), 0, 255).astype(np.uint8)


def value_noise(rng, size, cell):
    """Random values on a grid of `cell`-texel spacing, bilinearly interpolated to size x size, periodic."""
    grid_size = size // cell
    grid = rng.random((grid_size, grid_size))
    position = np.arange(size) / cell
    index = position.astype(int)
    fraction = position - index
    fraction = fraction * fraction * (3 - 2 * fraction)     # smoothstep: no visible grid lines
    i0, i1 = index % grid_size, (index + 1) % grid_size
    top = grid[i0][:, i0] * (1 - fraction) + grid[i0][:, i1] * fraction
    bottom = grid[i1][:, i0] * (1 - fraction) + grid[i1][:, i1] * fraction
    return top * (1 - fraction[:, None]) + bottom * fraction[:, None]


def _add_board(world, x, y, z, angle):
    """A plane (no thickness, so no side shows at its edge) whose face runs from its edge at (x, y)
    along (sin a, cos a) (leftwards, away from the robot as a grows), facing the robot: its local z,
    the face's normal, is -x turned by -a about z; its local x is up."""
    along = [math.sin(angle), math.cos(angle), 0.0]
    normal = [-math.cos(angle), math.sin(angle), 0.0]
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.column_stack([[0.0, 0.0, 1.0], along, normal]).ravel())
    centre = np.array([x, y, z]) + BOARD_HALF_WIDTH_M * np.array(along)
    world.add_geom(name="board", type=mujoco.mjtGeom.mjGEOM_PLANE, material="table_surface", pos=centre.tolist(),
                   quat=quat.tolist(), size=[BOARD_HALF_HEIGHT_M, BOARD_HALF_WIDTH_M, 0.1], contype=0, conaffinity=0)


def _add_table(world, near_x, far_x):
    half_length = 0.5 * (far_x - near_x)
    centre_x = near_x + half_length
    world.add_geom(name="table_top", type=mujoco.mjtGeom.mjGEOM_PLANE, material="table_surface",
                   pos=[centre_x, 0.0, TABLE_TOP_Z_M], size=[half_length, TABLE_HALF_WIDTH_M, 0.1],
                   contype=0, conaffinity=0)
    world.add_geom(name="table_board", type=mujoco.mjtGeom.mjGEOM_BOX, rgba=[0.35, 0.22, 0.12, 1.0],
                   pos=[centre_x, 0.0, TABLE_TOP_Z_M - 0.5 * TABLE_THICKNESS_M - 0.0005],
                   size=[half_length, TABLE_HALF_WIDTH_M, 0.5 * TABLE_THICKNESS_M], contype=0, conaffinity=0)
    leg_half_height = 0.5 * (TABLE_TOP_Z_M - TABLE_THICKNESS_M - FLOOR_Z_M)
    for x in (near_x + 0.05, far_x - 0.05):
        for y in (-TABLE_HALF_WIDTH_M + 0.05, TABLE_HALF_WIDTH_M - 0.05):
            world.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, rgba=[0.25, 0.16, 0.09, 1.0],
                           pos=[x, y, FLOOR_Z_M + leg_half_height], size=[0.025, 0.025, leg_half_height],
                           contype=0, conaffinity=0)


def _quat_about_y(angle):
    return [math.cos(angle / 2), 0.0, math.sin(angle / 2), 0.0]
