"""Offscreen rendering of one fixed camera of a MuJoCo model with EGL (Mesa's software rasteriser here).

One pass gives colour and depth together; a second, on demand, gives a segmentation by geom. The GL
context, MuJoCo's render context and the read-back buffers are made once and reused for every frame.
Depth is the distance along the optical axis (z of the camera frame) in metres, 0 where nothing is.

A real Kinect's colour is registered to its depth only to within a few pixels: with colour_offset_px
(du, dv), colour pixel (u, v) shows what depth pixel (u + du, v + dv) sees. The camera then renders a
margin of max(|du|, |dv|) pixels about the image, with the same focal length (model.py and the box
world set the MuJoCo camera's field of view for the larger image, camera_field_of_view), and crops the
depth (and the segmentation) from its middle and the colour from the offset window.
"""
import math
import weakref

import mujoco
import numpy as np
from mujoco.egl import GLContext

MAX_GEOMS = 2000


def render_margin_px(colour_offset_px):
    """The margin about the image that a colour offset needs rendered."""
    return max(abs(int(colour_offset_px[0])), abs(int(colour_offset_px[1])))


def camera_field_of_view(spec, intrinsics, margin_px):
    """The vertical field of view (degrees) of a MuJoCo camera of intrinsics (a symmetric pinhole) that
    renders margin_px more on every side; and the offscreen buffer of spec made big enough for it."""
    spec.visual.global_.offwidth = intrinsics.width + 2 * margin_px
    spec.visual.global_.offheight = intrinsics.height + 2 * margin_px
    return math.degrees(2.0 * math.atan(0.5 * (intrinsics.height + 2 * margin_px) / intrinsics.fy))


class OffscreenCamera:
    def __init__(self, model, camera_name, width, height, colour_offset_px=(0, 0)):
        self.width, self.height = width, height
        margin = render_margin_px(colour_offset_px)
        du, dv = (int(d) for d in colour_offset_px)
        self._depth_window = (slice(margin, margin + height), slice(margin, margin + width))
        self._colour_window = (slice(margin + dv, margin + dv + height), slice(margin + du, margin + du + width))
        width, height = width + 2 * margin, height + 2 * margin
        self._model = model
        self._gl = GLContext(width, height)
        self._gl.make_current()
        self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR   # reversed z: 1 at near, 0 at far
        self._scene = mujoco.MjvScene(model, maxgeom=MAX_GEOMS)
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._camera.fixedcamid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera_name)
        self._option = mujoco.MjvOption()
        self._perturb = mujoco.MjvPerturb()
        self._viewport = mujoco.MjrRect(0, 0, width, height)
        self._rgb_upside_down = np.empty((height, width, 3), np.uint8)
        self._depth_upside_down = np.empty((height, width), np.float32)
        extent = model.stat.extent
        self._near, self._far = model.vis.map.znear * extent, model.vis.map.zfar * extent
        # Freed by close(), or when collected or at exit: an EGL context left over prints errors then.
        self._release = weakref.finalize(self, _free, self._gl, self._context)

    def render(self, data, rgb_out, depth_out):
        """Colour (uint8, height x width x 3) and depth (float32 metres) of the scene in data."""
        self._make_current()
        mujoco.mjv_updateScene(self._model, data, self._option, self._perturb, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        mujoco.mjr_render(self._viewport, self._scene, self._context)
        mujoco.mjr_readPixels(self._rgb_upside_down, self._depth_upside_down, self._viewport, self._context)
        rgb_out[...] = self._rgb_upside_down[::-1][self._colour_window]
        # Reversed z: buffer value b = near (far - z) / (z (far - near)), so z = near far / (near + b (far - near)).
        buffer = self._depth_upside_down[::-1][self._depth_window]
        np.multiply(buffer, np.float32(self._far - self._near), out=depth_out)
        depth_out += np.float32(self._near)
        np.divide(np.float32(self._near * self._far), depth_out, out=depth_out)
        depth_out[buffer <= 0] = 0.0

    def segment(self, data, geom_ids):
        """A boolean image: where one of geom_ids is the nearest surface (occlusion respected)."""
        self._make_current()
        mujoco.mjv_updateScene(self._model, data, self._option, self._perturb, self._camera,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        flags = self._scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = True
        try:
            mujoco.mjr_render(self._viewport, self._scene, self._context)
            mujoco.mjr_readPixels(self._rgb_upside_down, None, self._viewport, self._context)
        finally:
            flags[mujoco.mjtRndFlag.mjRND_SEGMENT] = flags[mujoco.mjtRndFlag.mjRND_IDCOLOR] = False
        wanted = set(int(g) for g in geom_ids)
        # A pixel holds 1 + the segment id of its scene geom, in little-endian RGB; 0 is the background.
        segment_ids = [self._scene.geoms[i].segid + 1 for i in range(self._scene.ngeom)
                       if self._scene.geoms[i].objtype == mujoco.mjtObj.mjOBJ_GEOM
                       and self._scene.geoms[i].objid in wanted]
        image = self._rgb_upside_down[::-1][self._depth_window].astype(np.int32)
        ids = image[..., 0] | (image[..., 1] << 8) | (image[..., 2] << 16)
        return np.isin(ids, segment_ids)

    def close(self):
        self._release()

    def _make_current(self):
        if not self._release.alive:
            raise RuntimeError("the offscreen camera is closed (SimWorld.close() was called)")
        self._gl.make_current()


def _free(gl, context):
    gl.make_current()
    context.free()
    gl.free()
