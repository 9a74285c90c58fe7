"""The hand model of Sec. 4.2.3 for the evals and benches: firmware_host's HandTracker (amb_core) over
recorded simulator frames.

record_wrist_turn() drives a SimWorld through the turn of Sec. 4.2.3 (from the centred pose to +90
degrees, to -90 degrees and back: 180 degrees of the wrist seen, a frame about every degree) and keeps the
frames with their truth, so that one recording can be replayed through trackers with different options;
build_from_recording() replays it as firmware_host's BuildHandModel does (track every frame, merge every
phi_model; beyond the thesis, every frame also shows, per surfel, whether it stayed where it was seen when
made or followed the hand, and what stayed goes at the end: what the hand's box held that the wrist joint
does not turn, the UR5's wrist 2 housing). Beyond the thesis too, remove_what_stays_behind() turns the
joints between the wrist joint and the hand each way and removes from the model what stayed where it was
(what the wrist joint turns beside the hand, BERT's wrist cover). record_arm_motion() records a short
move of the shoulder and elbow after the turn, track_frames() tracks such frames and tracking_errors()
measures tracked poses against the truth. The tracker's options are amb_core.hand_tracker_defaults() unless overridden; THESIS_METHOD switches off every
addition beyond the thesis.
"""
from dataclasses import dataclass

import numpy as np

ARM_JOINTS = ("shoulder_flexion", "elbow_flexion")
ARM_MOVE_RAD = 0.06
ARM_SPEED_RAD_S = 0.15
LIMIT_MARGIN_RAD = 0.05
# Beyond the thesis: the joints after the wrist joint turn this far each way, so that what the hand's box
# holds beside the hand and does not follow it (a wrist cover 1-7 cm from their axes) shows itself.
DISTAL_TURN_RAD = 0.35
LEFT_BEHIND_TOLERANCE_M = 0.003

# The additions beyond the thesis, off: no normal smoothing, no sub-pixel matching, the frame's normals in
# the point-to-plane metric, no coarse phase, one ICP gate throughout, no removal of unconfirmed surfels nor
# of what stays behind while the wrist turns (build_from_recording's remove_left_behind).
THESIS_METHOD = dict(normal_smoothing_px=0, subpixel_matching=False, model_normals=False, coarse_stride=1,
                     fine_max_distance_m=0.0, confirm_count=0, confirm_merges=0, remove_left_behind=False)


def intrinsics(camera):
    """amb_core.Intrinsics of a robot description's CameraSpec."""
    import amb_core  # built by the first amb command that needs it, after this module is imported
    return amb_core.Intrinsics(fx=camera.fx, fy=camera.fy, cx=camera.cx, cy=camera.cy, width=camera.width,
                               height=camera.height)


def make_tracker(camera, **options):
    """firmware_host's HandTracker for a robot description's camera, with option overrides."""
    import amb_core
    return amb_core.HandTracker(intrinsics(camera), camera.depth_min_m, camera.depth_max_m, **options)


def rotation_angle_deg(rotation):
    return float(np.degrees(np.arccos(np.clip((np.trace(rotation) - 1.0) / 2.0, -1.0, 1.0))))


@dataclass
class RecordedFrame:
    depth_mm: np.ndarray
    rgb: np.ndarray
    time_s: float
    T_cam_hand: np.ndarray
    depth_noise_free_m: np.ndarray


def hand_rect(mask):
    """(u_min, v_min, u_max, v_max) of a boolean mask."""
    rows, columns = np.nonzero(mask)
    if rows.size == 0:
        raise ValueError("the hand is not in view")
    return int(columns.min()), int(rows.min()), int(columns.max()), int(rows.max())


def record_wrist_turn(world, description, speed_deg_s=30.0, keep_noise_free=False):
    """Frames at the camera rate while the wrist turns 0 -> +90 -> -90 -> 0 degrees (each way no closer to
    its limits than LIMIT_MARGIN_RAD); returns the first frame's hand rectangle (from the truth's mask,
    standing in for the wave detector's box) and the frames."""
    wrist = description.joint_names.index(description.wrist_joint)
    start = world.measured_positions()
    up, down = turns_within_limits(description.joints[wrist], start[wrist], np.radians(90.0))
    first, truth = grab_frame(world, keep_noise_free)
    frames = [first]
    for turn in (up, down, 0.0):
        for _ in joint_motion(world, description, wrist, start, turn, np.radians(speed_deg_s)):
            frames.append(grab_frame(world, keep_noise_free)[0])
    return hand_rect(truth.hand_mask), frames


def turns_within_limits(joint, reading, turn_rad):
    """The turns up and down by turn_rad from reading, each stopping LIMIT_MARGIN_RAD short of the joint's
    limits."""
    return (min(turn_rad, joint.upper_rad - LIMIT_MARGIN_RAD - reading),
            max(-turn_rad, joint.lower_rad + LIMIT_MARGIN_RAD - reading))


def joint_motion(world, description, joint, start, offset_rad, speed_rad_s):
    """Commands joint to its start reading plus offset_rad at speed_rad_s, the others held at start, and
    yields after each camera period until every joint has settled."""
    target = start.copy()
    target[joint] += offset_rad
    speeds = np.array([j.max_speed_rad_s for j in description.joints])
    speeds[joint] = speed_rad_s
    world.command(target, speeds)
    while not world.is_settled():
        world.advance(1.0 / description.camera.rate_hz)
        yield


def grab_frame(world, keep_noise_free=False):
    """The world's next frame as a RecordedFrame, with the truth of it."""
    frame, truth = world.capture(), world.frame_truth()
    return RecordedFrame(frame.depth_mm, frame.rgb, frame.time, truth.T_cam_hand,
                         truth.depth_noise_free_m if keep_noise_free else None), truth


def joints_after_wrist(description):
    """The joints between the wrist joint and the hand (after it in its group): they turn the hand but not
    what the wrist joint turns beside it."""
    wrist = description.joint_names.index(description.wrist_joint)
    group = description.joints[wrist].group
    return [i for i, joint in enumerate(description.joints) if i > wrist and joint.group == group]


def remove_what_stays_behind(world, description, tracker, speed_deg_s=30.0):
    """As firmware_host's remove_what_stays_behind (one round), on the simulated world: turns each joint
    after the wrist joint up and down by DISTAL_TURN_RAD (within its limits) and back, tracking the hand;
    every tracked frame counts, per surfel, as showing it stayed where it was before the joint moved or
    followed the hand, and after each joint's turns the surfels shown staying go. Returns (frames, frames
    lost, surfels removed)."""
    frames = lost = removed = 0
    for joint in joints_after_wrist(description):
        start = world.measured_positions()
        up, down = turns_within_limits(description.joints[joint], start[joint], DISTAL_TURN_RAD)
        tracker.mark_places()
        for turn in (up, down, 0.0):
            for _ in joint_motion(world, description, joint, start, turn, np.radians(speed_deg_s)):
                frame = world.capture()
                frames += 1
                if tracker.track(frame.depth_mm, frame.rgb, frame.time):
                    tracker.observe_left_behind(frame.depth_mm, LEFT_BEHIND_TOLERANCE_M)
                else:
                    lost += 1
        removed += tracker.remove_left_behind()
    return frames, lost, removed


def build_from_recording(camera, rect, frames, remove_left_behind=True, **options):
    """Builds the model from recorded frames; returns the tracker (its model and final pose) and the
    tracked T_cam_model of every frame (None where lost). Beyond the thesis (remove_left_behind), every
    tracked frame also counts, per surfel, whether it stayed where it was seen when made (what the hand's
    box held beside the hand that the wrist joint does not turn) or followed the hand, and the surfels shown
    staying go at the end."""
    tracker = make_tracker(camera, **options)
    tracker.start(frames[0].depth_mm, frames[0].rgb, rect)
    poses = [tracker.T_cam_model]
    for frame in frames[1:]:
        tracked = tracker.track(frame.depth_mm, frame.rgb, frame.time_s)
        poses.append(tracker.T_cam_model if tracked else None)
        if tracked:
            if remove_left_behind:
                tracker.observe_left_behind(frame.depth_mm, LEFT_BEHIND_TOLERANCE_M)
            tracker.merge_if_turned()
    if remove_left_behind:
        tracker.remove_left_behind()
    return tracker, poses


def record_arm_motion(world, description):
    """Frames while the shoulder and elbow each turn by ARM_MOVE_RAD, moving the hand a few centimetres."""
    dt = 1.0 / description.camera.rate_hz
    target = world.measured_positions()
    for name in ARM_JOINTS:
        target[description.joint_names.index(name)] += ARM_MOVE_RAD
    world.command(target, np.full(len(target), ARM_SPEED_RAD_S))
    frames = []
    while not world.is_settled():
        world.advance(dt)
        frames.append(grab_frame(world)[0])
    return frames


def track_frames(tracker, frames):
    """Tracks frames on from the tracker's pose; the tracked T_cam_model of each frame (None where lost)."""
    return [tracker.T_cam_model if tracker.track(f.depth_mm, f.rgb, f.time_s) else None for f in frames]


def tracking_errors(poses, first_frame, frames, model_point):
    """Errors of tracked poses (T_cam_model per frame, None where lost; the model frame is first_frame's
    camera frame) against the truth: per tracked frame, model_point's error along the camera's x, y, z
    (metres) and the rotation error as a rotation vector (radians)."""
    from scipy.spatial.transform import Rotation
    point = np.append(model_point, 1.0)
    T_hand0_model = np.linalg.inv(first_frame.T_cam_hand)
    translation, rotation = [], []
    for T, frame in zip(poses, frames):
        if T is None:
            continue
        truth = frame.T_cam_hand @ T_hand0_model
        translation.append((T @ point)[:3] - (truth @ point)[:3])
        rotation.append(Rotation.from_matrix(truth[:3, :3].T @ T[:3, :3]).as_rotvec())
    return np.reshape(translation, (-1, 3)), np.reshape(rotation, (-1, 3))
