"""The kinematics figures: the model with its joint axes drawn in camera space over the camera's image
(Fig. 4.10), and histograms of the prediction errors on the test grid (Fig. 4.14). Pillow only."""
import numpy as np
from PIL import Image, ImageDraw

AXIS_LENGTH_M = 0.08
YELLOW, WHITE, RED, GREEN, BLUE = (255, 220, 0), (255, 255, 255), (230, 40, 40), (40, 200, 40), (60, 110, 255)


def project(point, camera):
    """Pixel of a camera-frame point (x right, y down, z forward)."""
    x, y, z = point
    return camera.fx * x / z + camera.cx, camera.fy * y / z + camera.cy


def draw_model(rgb, model, camera, path):
    """Fig. 4.10: on the left the camera's image with the axes in view; on the right the whole chain seen
    from above the camera (its x-z plane, z forward up the page). Each joint's axis is a yellow arrow from
    its point, the chain white lines from the camera through the axis points to the hand, whose frame is
    drawn red, green, blue (x, y, z)."""
    image = Image.fromarray(rgb).convert("RGB")
    side = Image.new("RGB", (image.height, image.height), (40, 40, 48))
    canvas = Image.new("RGB", (image.width + side.width, image.height))
    view = ImageDraw.Draw(image)
    _draw_chain(view, model, lambda p: project(p, camera) if p[2] > 0.05 else None)
    points = np.array(skeleton_points(model) + [model.T_cam_hand_reference[:3, 3], np.zeros(3)])
    low, high = points[:, [0, 2]].min(axis=0) - 0.15, points[:, [0, 2]].max(axis=0) + 0.15
    scale = (side.width - 20) / max(high - low)

    def from_above(p):
        return 10 + (p[0] - low[0]) * scale, side.height - 10 - (p[2] - low[1]) * scale

    above = ImageDraw.Draw(side)
    _draw_chain(above, model, from_above)
    camera_pixel = from_above(np.zeros(3))
    above.rectangle([camera_pixel[0] - 6, camera_pixel[1] - 4, camera_pixel[0] + 6, camera_pixel[1] + 4], fill=WHITE)
    above.text((8, 6), "from above: x right, z forward", fill=WHITE)
    canvas.paste(image, (0, 0))
    canvas.paste(side, (image.width, 0))
    canvas.save(path)


def skeleton_points(model):
    """A point on each joint's axis for drawing: the one nearest the previous joint's (the camera's origin
    for the first), so that the chain runs through the joints rather than past the hand. A prismatic
    joint's axis has a direction alone: it is drawn where the chain reaches the next joint (or the hand)."""
    previous, points = np.zeros(3), []
    for joint in model.joints:
        if joint["type"] == "prismatic":
            points.append(None)
            continue
        point, direction = np.asarray(joint["point"]), np.asarray(joint["direction"])
        previous = point + ((previous - point) @ direction) * direction
        points.append(previous)
    following = model.T_cam_hand_reference[:3, 3]
    for k in reversed(range(len(points))):
        if points[k] is None:
            points[k] = following
        following = points[k]
    return points


def _draw_chain(draw, model, to_pixel):
    """The chain, its axes and the hand frame through to_pixel (None: not drawable)."""
    hand = model.T_cam_hand_reference
    on_axes = skeleton_points(model)
    points = [np.zeros(3)] + on_axes + [hand[:3, 3]]
    for a, b in zip(points[:-1], points[1:]):
        pa, pb = to_pixel(a), to_pixel(b)
        if pa and pb:
            draw.line([pa, pb], fill=WHITE, width=1)
    for joint, start in zip(model.joints, on_axes):
        p0, p1 = to_pixel(start), to_pixel(start + AXIS_LENGTH_M * np.asarray(joint["direction"]))
        if not (p0 and p1):
            continue
        draw.line([p0, p1], fill=YELLOW, width=3)
        draw.ellipse([p1[0] - 3, p1[1] - 3, p1[0] + 3, p1[1] + 3], fill=YELLOW)
        draw.text((p1[0] + 4, p1[1] - 6), joint["name"], fill=YELLOW)
    origin = to_pixel(hand[:3, 3])
    for column, colour in zip(range(3), (RED, GREEN, BLUE)):
        tip = to_pixel(hand[:3, 3] + 0.05 * hand[:3, column])
        if origin and tip:
            draw.line([origin, tip], fill=colour, width=2)


def draw_histograms(translation_m, rotation_rad, path, bins=12):
    """Fig. 4.14: absolute errors per axis, translation (mm) above and rotation (degrees) below."""
    translation = np.abs(np.asarray(translation_m, float).reshape(-1, 3)) * 1e3
    rotation = np.degrees(np.abs(np.asarray(rotation_rad, float).reshape(-1, 3)))
    panel_w, panel_h, margin = 220, 160, 30
    image = Image.new("RGB", (3 * panel_w, 2 * panel_h), WHITE)
    draw = ImageDraw.Draw(image)
    panels = [(translation[:, k], f"{axis} error (mm)") for k, axis in enumerate("xyz")]
    panels += [(rotation[:, k], f"theta_{axis} error (deg)") for k, axis in enumerate("xyz")]
    for index, (values, title) in enumerate(panels):
        left, top = (index % 3) * panel_w, (index // 3) * panel_h
        draw.text((left + margin, top + 4), title, fill=(0, 0, 0))
        if len(values) == 0:
            continue
        top_value = max(float(values.max()), 1e-9)
        counts, edges = np.histogram(values, bins=bins, range=(0.0, top_value))
        width = (panel_w - 2 * margin) / bins
        height = panel_h - 2 * margin
        for b, count in enumerate(counts):
            x0 = left + margin + b * width
            bar = height * count / max(counts.max(), 1)
            draw.rectangle([x0, top + panel_h - margin - bar, x0 + width - 2, top + panel_h - margin], fill=BLUE)
        draw.line([left + margin, top + panel_h - margin, left + panel_w - margin, top + panel_h - margin],
                  fill=(0, 0, 0))
        draw.text((left + margin, top + panel_h - margin + 4), "0", fill=(0, 0, 0))
        draw.text((left + panel_w - margin - 30, top + panel_h - margin + 4), f"{edges[-1]:.2g}", fill=(0, 0, 0))
    image.save(path)
