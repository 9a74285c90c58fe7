"""Drawings of hand finding (Sec. 4.2.1-4.3.1): the block flow, the NCC against delay, the NCC map and the centring
paths (Fig. 4.1-4.3, 4.11)."""
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from amb_harness.drawing import DPI

ARROW_SCALE = 6                         # Fig. 4.1's arrows are the motion per frame times this
CROP_MARGIN_PX = 48
BLOCK = 8


def hand_blocks(location, shape):
    """A boolean block map: the blocks inside the hand's box."""
    x, y, w, h = location["box"]
    inside = np.zeros(shape, bool)
    inside[y // BLOCK:(y + h) // BLOCK, x // BLOCK:(x + w) // BLOCK] = True
    return inside


def draw_flow_field(replay, location, path):
    """Fig. 4.1: the block flow of the frame in which the hand's blocks moved most, over the whole image
    and around the hand."""
    motions = replay.motions
    speed = np.hypot(motions["dx"], motions["dy"])
    frame = int(np.argmax(speed[:, hand_blocks(location, speed.shape[1:])].mean(axis=1)))
    grey = replay.grey[frame]
    moving = speed[frame] > 0
    by, bx = np.nonzero(moving)
    u, v = motions["dx"][frame][moving], motions["dy"][frame][moving]
    x, y, w, h = location["box"]
    figure = Figure(figsize=(12, 4.8), dpi=DPI)
    whole, near = figure.subplots(1, 2, gridspec_kw={"width_ratios": [4, 3]})
    for axes in (whole, near):
        axes.imshow(grey, cmap="gray", vmin=0, vmax=255)
        axes.quiver(BLOCK * bx + BLOCK / 2, BLOCK * by + BLOCK / 2, ARROW_SCALE * u, ARROW_SCALE * v, color="yellow",
                    angles="xy", scale_units="xy", scale=1, width=0.003, headwidth=4)
        axes.set_axis_off()
    near.set_xlim(max(x - CROP_MARGIN_PX, 0), min(x + w + CROP_MARGIN_PX, grey.shape[1]))
    near.set_ylim(min(y + h + CROP_MARGIN_PX, grey.shape[0]), max(y - CROP_MARGIN_PX, 0))
    whole.set_title(f"block flow (8x8 SAD), t = {replay.motion_times[frame]:.2f} s; arrows x{ARROW_SCALE}")
    near.set_title(f"around the hand: up to {speed[frame].max():.1f} px per frame")
    figure.suptitle("Fig. 4.1: optical flow from block matching during the exploratory wave")
    figure.tight_layout()
    figure.savefig(path)


def best_hand_block(location):
    """(block y, block x) of the matching block of the hand's box with the highest min(ncc x, ncc y)."""
    episode = location["episodes"][0]
    score = np.minimum(episode["ncc_x"], episode["ncc_y"])
    score[~(hand_blocks(location, score.shape) & (episode["labels"] > 0))] = -np.inf
    return np.unravel_index(int(np.argmax(score)), score.shape)


def draw_ncc_against_delay(replay, location, config, path):
    """Fig. 4.2: one hand block's motion beside the input wave, and Eq. 4.5 against each delay of the
    input for its x and y motion."""
    by, bx = best_hand_block(location)
    frequency, start, cycles, delays = replay.signal
    curve_x, curve_y = replay.ncc_curve(by, bx)
    delay_s = np.arange(delays) / (frequency * delays)
    t = replay.motion_times
    playing = (t >= start) & (t <= start + cycles / frequency)
    amplitude = location["episodes"][0]["amplitude_rad"]
    wave = np.where(playing, amplitude * np.sin(2 * np.pi * frequency * (t - start)), 0.0)
    figure = Figure(figsize=(9, 6.5), dpi=DPI)
    signals, correlation = figure.subplots(2, 1)
    signals.plot(t, replay.motions["dx"][:, by, bx], label="block flow x (px/frame)", color="tab:blue")
    signals.plot(t, replay.motions["dy"][:, by, bx], label="block flow y (px/frame)", color="tab:orange")
    signals.set_xlabel("time (s)")
    signals.set_ylabel("flow (px per frame)")
    input_axes = signals.twinx()
    input_axes.plot(t, wave, color="black", linestyle="--", label="input: wrist angle (rad)")
    input_axes.set_ylabel("wrist angle (rad), Eq. 4.1")
    lines = signals.get_legend_handles_labels()[0] + input_axes.get_legend_handles_labels()[0]
    signals.legend(lines, [line.get_label() for line in lines], loc="upper right", fontsize=8)
    signals.set_title(f"block ({bx}, {by}) on the hand: pixels {BLOCK * bx}..{BLOCK * bx + BLOCK - 1}, "
                      f"{BLOCK * by}..{BLOCK * by + BLOCK - 1}")
    correlation.plot(delay_s, curve_x, marker=".", label="NCC of x flow", color="tab:blue")
    correlation.plot(delay_s, curve_y, marker=".", label="NCC of y flow", color="tab:orange")
    correlation.axhline(config["lambda_hand"], color="red", linestyle=":",
                        label=f"lambda_hand = {config['lambda_hand']}")
    correlation.set_xlabel(f"delay of the input sine (s); one period is {1 / frequency:.3f} s")
    correlation.set_ylabel("correlation coefficient, Eq. 4.5")
    correlation.set_ylim(-1.05, 1.05)
    correlation.legend(loc="lower right", fontsize=8)
    figure.suptitle(f"Fig. 4.2: NCC of a hand block's flow against delayed copies of the {frequency:g} Hz input")
    figure.tight_layout()
    figure.savefig(path)


def draw_ncc_map(grey, location, truth, lambda_hand, path):
    """Fig. 4.3: min(best NCC of x, of y) per block over the image, the blocks reaching lambda_hand in
    yellow, the hand's box (red) and the true hand box (dashed cyan)."""
    episode = location["episodes"][0]
    score = np.minimum(episode["ncc_x"], episode["ncc_y"])
    rows, cols = score.shape
    extent = (0, BLOCK * cols, BLOCK * rows, 0)
    matched = np.zeros((rows, cols, 4))
    matched[episode["labels"] > 0] = (1.0, 0.9, 0.0, 0.75)
    figure = Figure(figsize=(8, 6.4), dpi=DPI)
    axes = figure.subplots()
    axes.imshow(grey, cmap="gray", vmin=0, vmax=255)
    shown = axes.imshow(np.clip(score, 0, 1), cmap="magma", vmin=0, vmax=1, alpha=0.45, extent=extent,
                        interpolation="nearest")
    axes.imshow(matched, extent=extent, interpolation="nearest")
    x, y, w, h = location["box"]
    axes.add_patch(Rectangle((x, y), w, h, fill=False, edgecolor="red", linewidth=2, label="hand box (wave)"))
    if truth is not None:
        axes.add_patch(Rectangle((truth[0], truth[1]), truth[2] - truth[0], truth[3] - truth[1], fill=False,
                                 edgecolor="cyan", linewidth=1.5, linestyle="--", label="true hand box"))
    axes.legend(loc="lower left", fontsize=8)
    axes.set_axis_off()
    figure.colorbar(shown, ax=axes, fraction=0.035, label="min(NCC x, NCC y) per 8x8 block")
    axes.set_title(f"{int((episode['labels'] > 0).sum())} blocks reach lambda_hand = {lambda_hand} in x and y; "
                   f"{location['reason']}", fontsize=9)
    figure.suptitle("Fig. 4.3: output of the wave detection")
    figure.tight_layout()
    figure.savefig(path)


def draw_centring_paths(paths, camera, path, background=None):
    """Fig. 4.11: each start's measured hand centre before every step of Algorithm 1 (joined, numbered
    from 0) and the true centre at the end (x), about the image centre with circles of 10 and 20 px;
    over `background` (a grey image) when given."""
    figure = Figure(figsize=(8, 6.4), dpi=DPI)
    axes = figure.subplots()
    if background is not None:
        axes.imshow(background, cmap="gray", vmin=0, vmax=255)
    for k, run in enumerate(paths):
        measured = np.array(run["measured"], float).reshape(-1, 2)
        line, = axes.plot(measured[:, 0], measured[:, 1], marker="o", markersize=4,
                          label=f"start {k + 1}: {run['iterations']} steps")
        for step, (u, v) in enumerate(measured):
            axes.annotate(str(step), (u, v), textcoords="offset points", xytext=(4, 4), fontsize=7, color=line.get_color())
        if run["true_end"] is not None:
            axes.plot(*run["true_end"], marker="x", markersize=8, color=line.get_color())
    for radius in (10, 20):
        axes.add_patch(Circle((camera.cx, camera.cy), radius, fill=False, linestyle=":", color="grey"))
    axes.plot(camera.cx, camera.cy, marker="+", markersize=14, color="black")
    axes.set_xlim(0, camera.width)
    axes.set_ylim(camera.height, 0)
    axes.set_aspect("equal")
    axes.set_xlabel("u (px)")
    axes.set_ylabel("v (px)")
    axes.legend(loc="upper right", fontsize=8)
    figure.suptitle("Fig. 4.11: centring the hand (Algorithm 1); circles of 10 and 20 px about the centre")
    figure.tight_layout()
    figure.savefig(path)
