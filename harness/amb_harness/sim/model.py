"""The MuJoCo model of a simulated world: the robot of a description, its hand meshes, the room and the
distractors, with rendering set up for the description's camera."""
import mujoco

from amb_harness.sim.environment import add_environment
from amb_harness.sim.hand_mesh import add_hand_meshes
from amb_harness.sim.render import camera_field_of_view

NEAR_M, FAR_M, EXTENT_M = 0.05, 12.0, 4.0


def build_model(description, scene, distractors, render_margin_px=0):
    """Compiles the robot MJCF with the generated hand (when its hand body has no geoms), the environment
    of scene and the given Distractors, its camera rendering render_margin_px beyond the image on every
    side (render.py). Returns (model, name of the MuJoCo camera)."""
    spec = mujoco.MjSpec.from_file(str(description.model_path))
    for key in list(spec.keys):     # keyframes describe the robot alone; the world sets its joints itself
        spec.delete(key)
    if not spec.body(description.hand_body).geoms:
        add_hand_meshes(spec, description.hand_body)
    camera = _camera_of(spec, description)
    intrinsics = description.camera
    _check_intrinsics(intrinsics)
    camera.fovy = camera_field_of_view(spec, intrinsics, render_margin_px)
    spec.visual.quality.shadowsize = 0      # software rendering: no shadows, no multisampling
    spec.visual.quality.offsamples = 0
    spec.stat.extent = EXTENT_M
    spec.visual.map.znear = NEAR_M / EXTENT_M
    spec.visual.map.zfar = FAR_M / EXTENT_M
    add_environment(spec, scene)
    distractors.add_to(spec)
    return spec.compile(), camera.name


def _camera_of(spec, description):
    cameras = spec.body(description.camera_body).cameras
    if len(cameras) != 1:
        raise ValueError(f"{description.model_path.name}: body '{description.camera_body}' must hold exactly "
                         f"one camera, it holds {len(cameras)}")
    camera = cameras[0]
    if not camera.name:
        camera.name = description.camera_body
    return camera


def _check_intrinsics(intrinsics):
    """MuJoCo renders a symmetric frustum with square pixels: principal point at the image centre."""
    centre = ((intrinsics.width - 1) / 2, (intrinsics.height - 1) / 2)
    if intrinsics.fx != intrinsics.fy or (intrinsics.cx, intrinsics.cy) != centre:
        raise ValueError(f"the simulated camera needs fx == fy and (cx, cy) == {centre}; the description has "
                         f"fx={intrinsics.fx}, fy={intrinsics.fy}, cx={intrinsics.cx}, cy={intrinsics.cy}")
