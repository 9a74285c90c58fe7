"""Seeded scenes for the hand-finding evals and the chain: a random start pose of the arm where the hand is
in view (the joints that centre the hand, as the robot description's [behaviours.centre] names them, each
spread about the description's start pose), with or without distractors (a periodic slider, a pendulum, a
wandering person-sized box, flicker)."""
from dataclasses import dataclass

import numpy as np

from amb_harness.sim import SceneOptions, SimWorld
from amb_harness.support.behaviour_settings import behaviour_settings
from amb_harness.support.realism import check_realism
from amb_harness.support.robot_description import exploratory_limits

ARM_SPREAD_RAD = 0.25      # each centring joint within this of the description's start pose
MIN_HAND_PIXELS = 2500     # the hand must show at least this much of itself ...
MARGIN_PX = 24             # ... and its bounding box stay this far inside the image
ATTEMPTS = 50


@dataclass(frozen=True)
class HandScene:
    seed: int
    start_positions: tuple
    scene: SceneOptions
    realism: str = "ideal"

    def world(self, description):
        """The SimWorld of this scene (call close(), or use `with`)."""
        return SimWorld(description, seed=self.seed, scene=self.scene, start_positions=self.start_positions,
                        realism=self.realism)


def hand_box(mask):
    """(x0, y0, x1, y1) of a boolean mask, pixels, x1 and y1 exclusive; None when empty."""
    ys, xs = np.nonzero(mask)
    if xs.size == 0:
        return None
    return int(xs.min()), int(ys.min()), int(xs.max()) + 1, int(ys.max()) + 1


def box_iou(a, b):
    ix = max(0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union else 0.0


def make_scene(description, seed, distractors, realism="ideal"):
    """A scene whose start pose shows the hand, drawn from seed; distractors: whether to add some; realism:
    the level of its world (support/realism.py)."""
    rng = np.random.default_rng(seed)
    if distractors:
        names = [n for n in ("periodic", "pendulum", "random_box") if rng.random() < 0.6] or ["pendulum"]
        scene = SceneOptions(distractors=tuple(names), flicker=bool(rng.random() < 0.3))
    else:
        scene = SceneOptions()
    start = np.array(description.start_positions_rad)
    arm = [description.joint_names.index(name) for name in behaviour_settings(description)["centre"]["joints"]]
    camera = description.camera
    for _ in range(ATTEMPTS):
        pose = start.copy()
        for i in arm:
            lower, upper = exploratory_limits(description.joints[i])
            pose[i] = np.clip(start[i] + rng.uniform(-ARM_SPREAD_RAD, ARM_SPREAD_RAD), lower, upper)
        with SimWorld(description, seed=seed, scene=scene, start_positions=pose) as world:
            mask = world.frame_truth().hand_mask
        box = hand_box(mask)
        if box and mask.sum() >= MIN_HAND_PIXELS and box[0] >= MARGIN_PX and box[1] >= MARGIN_PX \
                and box[2] <= camera.width - MARGIN_PX and box[3] <= camera.height - MARGIN_PX:
            return HandScene(seed, tuple(pose), scene, check_realism(realism))
    raise RuntimeError(f"seed {seed}: no start pose with the hand in view in {ATTEMPTS} attempts")
