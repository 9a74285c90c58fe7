"""Hinge tests of a simulated box through the onboard code (Sec. 6.4.4): the box seen from above and
modelled (firmware_host/box: outline, proposals), then each potential hinge tested: placed on the ideal
hinge line, held, found in the front camera (libcore's pyramid search and a round of tracking), bent by the
pusher while the onboard HingeExploration follows effort and images, and judged.

Frames: the box frame is the model's (the measured outline's mean, on the box's top face, z up); while a
test runs it moves with the held face. Truth comes from the world: where every face is, the fold angle.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from amb_harness.sim.box.geometry import IDEAL_HINGE, INSPECTION_SPOT, THICKNESS_M
from amb_harness.support.core import amb_core

EDGE_SPACING_M = 0.003
HOLD_DEPTH_M = 0.025
MAX_EDGE_POINTS = 2048
LINE_END_CANDIDATES = 4     # edge points tried at each end of a design line for its hinge
PLACEMENT_ERROR_M = 0.0015      # the holding arm puts the box within this (one standard deviation) ...
PLACEMENT_ERROR_RAD = math.radians(0.5)   # ... and this of where it was sent
SEARCH = dict(half_range_xy_m=0.01, half_range_z_m=0.01, half_range_rotation_rad=0.03, min_fitness=0.3,
              max_search_evaluations=400000)
REFINE = dict(mode="full", max_translation_m=0.004, max_rotation_rad=0.02, max_hinge_change_rad=0.05, max_evaluations=800)
PLANAR = dict(max_translation_m=0.004, max_rotation_rad=0.03, max_hinge_change_rad=0.12, max_evaluations=300,
              record_every=2)


def planar_pose(x, y, yaw, z=0.0):
    T = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:3, 3] = [x, y, z]
    return T


def pose_xy_yaw(T):
    return float(T[0, 3]), float(T[1, 3]), math.atan2(T[1, 0], T[0, 0])


def transform_points(T, points_xy, z=0.0):
    p = np.column_stack([points_xy, np.full(len(points_xy), z), np.ones(len(points_xy))])
    return (p @ T.T)[:, :3]


@dataclass
class TrialResult:
    """One potential hinge tested: the verdict and what the tracker followed against the truth."""
    hinge: tuple                 # (first, second) edge points, the session's numbering
    kind: str                    # absent, present or moved
    found: tuple                 # the hinge the test ended with (moved: where Eq. 6.15 put it)
    lowest_fit: float
    worst_excess_n: float
    fits: list
    effort_n: list               # smoothed, as the haptic test compared it
    baseline_n: list             # smoothed
    raw_effort_n: list = field(default_factory=list)   # every force magnitude read
    tracked: list = field(default_factory=list)    # (T_cam_box, hinge angle) per frame
    truth: list = field(default_factory=list)      # (T_cam_box, hinge angle or None) per frame
    lost: bool = False           # the pyramid search did not find the box
    hinges_scored: int = 0
    first_frame: object = None   # the front camera's first frame (rgb) and its prepared images
    first_prepared: object = None
    start_state: object = None   # the state the search found


class BoxSession:
    """One box: laid out under the top camera, modelled, then tested hinge by hinge."""

    def __init__(self, world, seed, tracker_settings=None):
        self.world = world
        self.rng = np.random.default_rng(seed)
        camera = world.intrinsics()
        self.camera = camera
        # Sec. 6.4.4: the box flat on the plain table, seen from straight above.
        x0, y0 = INSPECTION_SPOT
        world.lay_flat(x0 + self.rng.uniform(-0.02, 0.02), y0 + self.rng.uniform(-0.02, 0.02), self.rng.uniform(-0.4, 0.4))
        self.top_rgb = world.render("top")
        self.outline = amb_core.box_outline_from_top_view(self.top_rgb, camera, world.top_view_height_m,
                                                          spacing_m=EDGE_SPACING_M)
        plane_points = self.outline.points
        self.model = amb_core.BoxModel(max_edge_points=MAX_EDGE_POINTS, max_hinges=4, max_interior_samples=400)
        centre = self.model.set_outline(plane_points)
        self.points = plane_points - centre            # the box frame's edge points, this numbering
        T_cam_plane = np.diag([1.0, -1.0, -1.0, 1.0])
        T_cam_plane[2, 3] = world.top_view_height_m
        self.T_world_box_inspected = world.T_world_camera("top") @ T_cam_plane @ planar_pose(centre[0], centre[1], 0.0)
        self.T_box_root = np.linalg.inv(self.T_world_box_inspected) @ world.face_pose(world.tree.root)
        self.proposals = self.outline.propose_hinges(self.top_rgb, camera, world.top_view_height_m)
        self.tracker = amb_core.BoxTracker(camera, **(tracker_settings or {}))
        self.preparer = amb_core.BoxFramePreparer(camera[4], camera[5])
        self._colour_learned = False

    # -- where the design is in the model --------------------------------------------------------------
    def design_to_box(self, points_xy):
        """Design-plane points (on the top face) in the box frame."""
        design = np.column_stack([np.asarray(points_xy, float), np.full(len(points_xy), THICKNESS_M), np.ones(len(points_xy))])
        return (design @ self.T_box_root.T)[:, :2]

    def edge_point_of(self, box_point):
        return int(np.argmin(np.linalg.norm(self.points - np.asarray(box_point), axis=1)))

    def hinge_of_line(self, line):
        """The potential hinge of a design line: the edge points nearest its ends, ordered. Where the
        outline is measured a little off, the nearest pair can cut a corner of the contour; then the
        nearest pair among the LINE_END_CANDIDATES nearest each end that the model takes as a hinge."""
        ends = self.design_to_box([line.a, line.b])
        distances = [np.linalg.norm(self.points - end, axis=1) for end in ends]
        nearest = [np.argsort(d)[:LINE_END_CANDIDATES] for d in distances]
        pairs = sorted(((distances[0][i] + distances[1][j], (min(i, j), max(i, j)))
                        for i in nearest[0] for j in nearest[1]), key=lambda pair: pair[0])
        for _, hinge in pairs:
            if self.is_valid_hinge(hinge):
                return (int(hinge[0]), int(hinge[1]))
        return pairs[0][1]

    def is_valid_hinge(self, hinge):
        """Whether the model takes (first, second) as a hinge: inside the outline, cutting off a face."""
        self.model.set_outline(self.points)
        try:
            self.model.set_hinges(np.array([hinge]))
        except amb_core.CoreError:
            return False
        return True

    # -- a test --------------------------------------------------------------------------------------
    def trial(self, hinge, motion, baseline_n, always_refine=False, exploration_settings=None, on_frame=None):
        """Tests the potential hinge (first, second) of this numbering; on_frame(t, rgb) sees each frame."""
        world = self.world
        n = len(self.points)
        start, points, tested, believed = self.placement(hinge)
        self.model.set_outline(points)     # the same mean: the box frame does not move
        self.model.set_hinges(np.array([tested]))
        # The arm is a little off where it was sent.
        error = planar_pose(*self.rng.normal(0.0, PLACEMENT_ERROR_M, 2), self.rng.normal(0.0, PLACEMENT_ERROR_RAD))
        T_world_box = believed @ error
        world.lay_flat(*pose_xy_yaw(T_world_box @ self.T_box_root))
        # The gripper holds the held side HOLD_DEPTH_M from the line: near enough that no other hinge of a narrow
        # wall lies between, far enough to leave free a real hinge next to a misplaced one.
        beside, flap_face, axis_world = self._faces_across(points, tested, T_world_box)
        held = self._held_face(points, tested, T_world_box, beside)
        world.hold(held)
        T_held_box = np.linalg.inv(world.face_pose(held)) @ T_world_box
        T_cam_world = np.linalg.inv(world.T_world_camera("front"))

        rgb = world.render("front")
        prepared = self.preparer.prepare(rgb)
        truth_now = T_cam_world @ T_world_box
        if not self._colour_learned:   # Sec. 6.5: the box's histogram from a frame where it is marked
            self.tracker.learn_colour(self.model, prepared, truth_now, np.zeros(1))
            self._colour_learned = True
        found = self.tracker.initialise(self.model, prepared, T_cam_world @ believed, np.zeros(1), **SEARCH, refine=REFINE)
        result = TrialResult(hinge=hinge, kind="lost", found=hinge, lowest_fit=0.0, worst_excess_n=0.0, fits=[],
                             effort_n=[], baseline_n=[], first_frame=rgb)
        if found is None:
            result.lost = True
            world.release()
            return result
        result.start_state = found
        settings = dict(PLANAR, **(exploration_settings or {}))
        exploration = amb_core.HingeExploration(self.model, self.tracker, self.camera[4], self.camera[5], list(baseline_n),
                                            always_refine=always_refine, **settings)
        exploration.begin([], tested, found["T_cam_box"], found["hinge_angles"])
        truths = []

        def frame(t, image):
            exploration.on_frame(self.preparer.prepare(image))
            angle = world.fold_angle_rad(beside, flap_face, axis_world) if flap_face is not None else None
            truths.append((T_cam_world @ world.face_pose(held) @ T_held_box, angle))
            if on_frame:
                on_frame(t, image)

        def force(t, f):
            result.raw_effort_n.append(float(np.linalg.norm(f)))
            return exploration.on_force(list(f))

        world.play(motion, force, frame)
        world.release()
        verdict = exploration.finish()
        moved = verdict["hinge"]
        result.kind = verdict["kind"]
        result.found = tuple(sorted(((moved[0] + start) % n, (moved[1] + start) % n)))
        result.lowest_fit = verdict["lowest_fit"]
        result.worst_excess_n = verdict["worst_excess_n"]
        result.fits = list(verdict["fits"])
        result.effort_n = list(verdict["effort_n"])
        result.baseline_n = list(verdict["baseline_n"])
        result.hinges_scored = verdict["hinges_scored"]
        result.tracked = [(s["T_cam_box"], float(s["hinge_angles"][0])) for s in verdict["states"]]
        # Each state is of one frame of the motion (a refined hinge's of every record_every-th only).
        result.truth = [truths[k] for k in verdict["state_frames"]]
        result.first_prepared = prepared
        return result

    def placement(self, hinge):
        """Fig. 6.6: where the box goes to test the potential hinge (first, second) of this numbering, so that
        the hinge lies on the ideal hinge line with the larger side held: (start, the edge points renumbered
        from start, the hinge in that numbering, T_world_box)."""
        start = amb_core.start_for_held_larger_side(self.points, *hinge)
        points = np.roll(self.points, -start, axis=0)
        tested = amb_core.renumbered_hinge(hinge[0], hinge[1], start, len(self.points))
        believed = planar_pose(*amb_core.pose_for_hinge(list(points[tested[0]]), list(points[tested[1]]),
                                                         list(IDEAL_HINGE[0]), list(IDEAL_HINGE[1])), THICKNESS_M)
        return start, points, tested, believed

    def _side_point(self, points, tested, T_world_box, flap_side, depth_m):
        """A world point depth_m from the hinge's middle into its flap side or its held side."""
        a, b = points[tested[0]], points[tested[1]]
        along = (b - a) / np.linalg.norm(b - a)
        left = np.array([-along[1], along[0]])      # the flap (the part cut off) is on the left
        p = 0.5 * (a + b) + (1 if flap_side else -1) * depth_m * left
        return transform_points(T_world_box, p[None, :], 0.0)[0]

    def _face_at(self, world_point):
        design = np.linalg.inv(self.world.face_pose(self.world.tree.root)) @ np.append(world_point, 1.0)
        return self.world.tree.face_of(design[:2])

    def _held_face(self, points, tested, T_world_box, fallback):
        for depth in (HOLD_DEPTH_M, 0.8 * HOLD_DEPTH_M, 1.2 * HOLD_DEPTH_M, 0.6 * HOLD_DEPTH_M):
            face = self._face_at(self._side_point(points, tested, T_world_box, False, depth))
            if face is not None:
                return face
        return fallback

    def _faces_across(self, points, tested, T_world_box):
        """The faces just either side of the tested line (held side, flap side) and the line's direction in
        the world; the flap side's is None when one face lies on both sides (no real hinge there)."""
        beside = self._face_at(self._side_point(points, tested, T_world_box, False, 0.004))
        flap = self._face_at(self._side_point(points, tested, T_world_box, True, 0.004))
        a, b = transform_points(T_world_box, points[[tested[0], tested[1]]], 0.0)
        if beside is None:
            beside = self.world.tree.root
        return beside, (flap if flap is not None and flap != beside else None), b - a
