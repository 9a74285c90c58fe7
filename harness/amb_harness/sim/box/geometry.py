"""The MuJoCo model of the box scene (Fig. 6.1): a table of one plain colour whose edge is the ideal hinge
line, a box of rigid faces (thin prisms of its triangles) joined by slightly stiff hinge joints where it
really folds, a weld per face for the suction gripper that holds it, a pusher (a mocap arm carrying a
sphere on a force sensor) for the other arm, and two calibrated cameras: the front camera that watches the
hinge tests and the top camera (the holding arm's wrist camera) that sees the box from straight above.

World frame: the table top is z = 0 and covers x < 0; the ideal hinge line runs along its edge, x = 0, from
IDEAL_HINGE[0] to IDEAL_HINGE[1] with the flap side (x > 0) on its left.
"""
import math

import mujoco
import numpy as np

from amb_harness.sim.box.faces import face_tree, triangles
from amb_harness.sim.render import camera_field_of_view

THICKNESS_M = 0.002
CARDBOARD_DENSITY = 700.0            # kg/m^3: 1.4 kg/m^2 at 2 mm
HINGE_STIFFNESS_NM_PER_RAD = 0.02    # "slight stiffness"
HINGE_DAMPING_NMS_PER_RAD = 0.002
TIP_RADIUS_M = 0.006
TIMESTEP_S = 0.0005
STIFF = [0.002, 1.0]                 # solref of the weld and the pusher's contact: a firm grip, a hard tip
IDEAL_HINGE = ((0.0, 0.10), (0.0, -0.10))
TABLE_COLOUR = (0.16, 0.32, 0.36, 1.0)   # green-blue felt, far from cardboard in hue
FLOOR_COLOUR = (0.42, 0.42, 0.44, 1.0)
CREASE_WIDTH_M = 0.0025
CREASE_SHADE = 0.7                   # a crease's colour, as a fraction of the cardboard's
# The front camera looks over the held part towards the table's edge: a bent flap (turning up to about 60
# degrees) never stands edge-on to it.
FRONT_CAMERA = ((-0.30, -0.24, 0.36), (-0.04, 0.0, 0.0))   # position, the point it looks at
TOP_CAMERA_HEIGHT_M = 0.55                               # above the box's top
INSPECTION_SPOT = (-0.35, 0.0)                           # under the top camera


def body_name(face):
    return f"face{face}"


def look_at_quat(position, target):
    """MuJoCo camera orientation (looking along its -z, y up) from position towards target, z up."""
    forward = np.asarray(target, float) - np.asarray(position, float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    rotation = np.column_stack([right, up, -forward])
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, rotation.flatten())
    return quat


def _prism_mesh(spec, name, triangle):
    """A closed prism of a clockwise triangle, THICKNESS_M high, as a mesh (vertices in the face's frame)."""
    (ax, ay), (bx, by), (cx, cy) = triangle
    bottom = [[ax, ay, 0.0], [bx, by, 0.0], [cx, cy, 0.0]]
    top = [[x, y, THICKNESS_M] for x, y, _ in bottom]
    mesh = spec.add_mesh(name=name)
    mesh.uservert = np.array(bottom + top, float).flatten().tolist()
    # Counter-clockwise seen from outside: the top is a, c, b (the triangle is clockwise from above).
    faces = [3, 5, 4, 0, 1, 2, 0, 3, 4, 0, 4, 1, 1, 4, 5, 1, 5, 2, 2, 5, 3, 2, 3, 0]
    mesh.userface = faces
    return mesh


def _add_face(spec, body, index, polygon, rgba):
    for t, corners in enumerate(triangles(polygon)):
        name = f"face{index}_part{t}"
        _prism_mesh(spec, name, [polygon[c] for c in corners])
        body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=rgba, material="matte",
                      density=CARDBOARD_DENSITY, contype=1, conaffinity=1, friction=[0.6, 0.005, 0.0001])


def _add_crease(body, fold, rgba):
    """A darker line along a real hinge on its parent face, for the eye and the top camera (no contact)."""
    a, b = np.asarray(fold.a, float), np.asarray(fold.b, float)
    length = float(np.linalg.norm(b - a))
    angle = math.atan2(b[1] - a[1], b[0] - a[0])
    middle = 0.5 * (a + b)
    body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.5 * length, 0.5 * CREASE_WIDTH_M, 0.0001],
                  pos=[middle[0], middle[1], THICKNESS_M + 0.0001], quat=[math.cos(angle / 2), 0, 0, math.sin(angle / 2)],
                  rgba=rgba, material="matte", contype=0, conaffinity=0, mass=0.0)


def build_box_scene(design, camera, render_margin_px=0):
    """The compiled model of the scene with the box of `design` (faces as face_tree gives them) and the
    cameras of intrinsics `camera` (a symmetric pinhole: fx == fy, principal point at the centre),
    rendering render_margin_px beyond the image on every side (render.py)."""
    tree = face_tree(design)
    spec = mujoco.MjSpec()
    spec.option.timestep = TIMESTEP_S
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.visual.quality.shadowsize = 0
    spec.visual.quality.offsamples = 0
    spec.stat.extent = 2.0
    spec.visual.map.znear = 0.02 / 2.0
    spec.visual.map.zfar = 6.0 / 2.0
    world = spec.worldbody
    # Matte surfaces under directional light: the table is one even colour, each face one shade.
    spec.add_material(name="matte", specular=0.0, shininess=0.0)
    world.add_geom(name="table", type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.4, 0.5, 0.02], pos=[-0.4, 0.0, -0.02],
                   rgba=TABLE_COLOUR, material="matte", contype=1, conaffinity=1)
    world.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[2.0, 2.0, 0.1], pos=[0.0, 0.0, -0.75],
                   rgba=FLOOR_COLOUR, material="matte", contype=0, conaffinity=0)
    world.add_light(name="overhead", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, pos=[0.0, 0.0, 2.0],
                    dir=[0.2, 0.3, -1.0], diffuse=[0.55, 0.55, 0.55], ambient=[0.35, 0.35, 0.35],
                    specular=[0.0, 0.0, 0.0], castshadow=False)
    world.add_light(name="side", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, pos=[0.0, 0.0, 2.0],
                    dir=[-0.6, 0.8, -0.5], diffuse=[0.25, 0.25, 0.25], specular=[0.0, 0.0, 0.0], castshadow=False)
    fovy = camera_field_of_view(spec, camera, render_margin_px)
    front_position, front_target = FRONT_CAMERA
    world.add_camera(name="front", pos=list(front_position), quat=look_at_quat(front_position, front_target).tolist(),
                     fovy=fovy)
    world.add_camera(name="top", pos=[INSPECTION_SPOT[0], INSPECTION_SPOT[1], THICKNESS_M + TOP_CAMERA_HEIGHT_M],
                     quat=[1.0, 0.0, 0.0, 0.0], fovy=fovy)

    # The box: every face's frame is the design frame while the box lies flat.
    rgba = list(design.colour) + [1.0]
    crease = [CREASE_SHADE * c for c in design.colour] + [1.0]
    bodies = {}
    root = world.add_body(name=body_name(tree.root))
    root.add_freejoint(name="box")
    _add_face(spec, root, tree.root, tree.faces[tree.root], rgba)
    bodies[tree.root] = root
    for fold in tree.folds:
        body = bodies[fold.parent].add_body(name=body_name(fold.child))
        a, b = np.asarray(fold.a, float), np.asarray(fold.b, float)
        axis = (b - a) / np.linalg.norm(b - a)
        body.add_joint(name=f"hinge{fold.child}", type=mujoco.mjtJoint.mjJNT_HINGE, pos=[a[0], a[1], THICKNESS_M],
                       axis=[axis[0], axis[1], 0.0], stiffness=HINGE_STIFFNESS_NM_PER_RAD, damping=HINGE_DAMPING_NMS_PER_RAD)
        _add_face(spec, body, fold.child, tree.faces[fold.child], rgba)
        _add_crease(bodies[fold.parent], fold, crease)
        bodies[fold.child] = body
    for face in range(len(tree.faces)):
        spec.add_equality(name=f"hold{face}", type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_BODY,
                          name1=body_name(face), active=False, solref=STIFF)

    # The pusher: an arm moved along the recorded test motion, a sphere on a force sensor at its end.
    arm = world.add_body(name="pusher", mocap=True, pos=[0.1, 0.0, -0.05])
    tip = arm.add_body(name="pusher_tip")
    tip.add_geom(name="tip", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[TIP_RADIUS_M, 0, 0], mass=0.001,
                 rgba=[0.25, 0.25, 0.28, 1.0], contype=2, conaffinity=1, solref=STIFF, friction=[0.3, 0.005, 0.0001])
    tip.add_site(name="tip_sensor", size=[0.002, 0, 0])
    spec.add_sensor(name="tip_force", type=mujoco.mjtSensor.mjSENS_FORCE, objtype=mujoco.mjtObj.mjOBJ_SITE,
                    objname="tip_sensor")
    return spec.compile(), tree
