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
    """Fig. 4.10: each joint's axis as a yellow arrow from its point, the chain as white lines, the hand frame."""
    image = Image.fromarray(rgb).convert("RGB")
    draw = ImageDraw.Draw(image)
    hand = model.T_cam_hand_reference
    points = [np.asarray(j["point"]) for j in model.joints] + [hand[:3, 3]]
    for a, b in zip(points[:-1], points[1:]):
        if a[2] > 0.05 and b[2] > 0.05:
            draw.line([project(a, camera), project(b, camera)], fill=WHITE, width=1)
    for joint in model.joints:
        start = np.asarray(joint["point"])
        end = start + AXIS_LENGTH_M * np.asarray(joint["direction"])
        if start[2] <= 0.05 or end[2] <= 0.05:
            continue
        p0, p1 = project(start, camera), project(end, camera)
        draw.line([p0, p1], fill=YELLOW, width=3)
        draw.ellipse([p1[0] - 3, p1[1] - 3, p1[0] + 3, p1[1] + 3], fill=YELLOW)
        draw.text((p1[0] + 4, p1[1] - 6), joint["name"], fill=YELLOW)
    origin = hand[:3, 3]
    for column, colour in zip(range(3), (RED, GREEN, BLUE)):
        tip = origin + 0.05 * hand[:3, column]
        draw.line([project(origin, camera), project(tip, camera)], fill=colour, width=2)
    image.save(path)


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
