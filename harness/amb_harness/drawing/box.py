"""Drawings of a box's hinge tests (Fig. 6.4-6.7): the edge matching, the sample points, the poses and the effort
profiles."""
import numpy as np
from matplotlib.figure import Figure

from amb_harness.drawing import DPI
from amb_harness.sim.box.geometry import IDEAL_HINGE
from amb_harness.sim.box.world import FORCE_RATE_HZ

MATCH_EVERY = 3          # Fig. 6.4 shows every third edge point
CROP_MARGIN_PX = 40
ZETA_H_N = 4.0           # the haptic test's threshold over the baseline (HingeExploration's)


def draw_showcase(showcase, out_dir):
    written = [out_dir / "fig_6_4_edge_matching.png", out_dir / "fig_6_5_colour_samples.png",
               out_dir / "fig_6_6_hinge_poses.png", out_dir / "fig_6_7_effort_profiles.png"]
    draw_matching(showcase, written[0])
    draw_samples(showcase, written[1])
    draw_poses(showcase, written[2])
    draw_efforts(showcase, written[3])
    return written


def _crop(axes, uv, shape):
    """Limits the axes to the box's image (uv, n x 2) and a margin."""
    height, width = shape[:2]
    u0, v0 = np.nanmin(uv, axis=0) - CROP_MARGIN_PX
    u1, v1 = np.nanmax(uv, axis=0) + CROP_MARGIN_PX
    axes.set_xlim(max(u0, 0), min(u1, width - 1))
    axes.set_ylim(min(v1, height - 1), max(v0, 0))


def draw_matching(showcase, path):
    """Fig. 6.4: projected edge points, the search along their normals (D_i) and the edge pixels found."""
    m = showcase.matches
    figure = Figure(figsize=(9, 6.5), dpi=DPI)
    axes = figure.subplots()
    axes.imshow(showcase.rgb)
    shown = np.zeros(len(m["points"]), bool)
    shown[::MATCH_EVERY] = True
    shown &= m["visible"]
    p, n, reach = m["points"][shown], m["normals"][shown], m["search_px"][shown]
    for (u, v), (nu, nv), d in zip(p, n, reach):
        axes.plot([u - d * nu, u + d * nu], [v - d * nv, v + d * nv], color="white", lw=0.6, alpha=0.7)
    found = shown & m["found"]
    for (u, v), (eu, ev) in zip(m["points"][found], m["edgels"][found]):
        axes.plot([u, eu], [v, ev], color="yellow", lw=1.2)
    axes.scatter(p[:, 0], p[:, 1], s=8, color="red", label="projected edge points $p_i$", zorder=3)
    axes.scatter(m["edgels"][found, 0], m["edgels"][found, 1], s=8, color="cyan", label="matched edge pixels", zorder=3)
    axes.plot([], [], color="white", label="search along $n'_i$ up to $D_i$ (2.5 cm)")
    axes.plot([], [], color="yellow", label="$d_i$")
    _crop(axes, m["points"][m["visible"]], showcase.rgb.shape)
    score = float(np.mean(m["score"][m["visible"]]))
    axes.set_title(f"Fig. 6.4: matching edge points with edge pixels (edgefit {score:.2f})")
    axes.legend(loc="lower right", fontsize=8)
    axes.axis("off")
    figure.tight_layout()
    figure.savefig(path)


def draw_samples(showcase, path):
    """Fig. 6.5: the interior and exterior sample points of the colour histograms."""
    figure = Figure(figsize=(9, 6.5), dpi=DPI)
    axes = figure.subplots()
    axes.imshow(showcase.rgb)
    inside, outside = showcase.interior_uv, showcase.exterior_uv[::2]
    axes.scatter(inside[:, 0], inside[:, 1], s=6, color="lime", label=f"inside ({len(inside)})")
    axes.scatter(outside[:, 0], outside[:, 1], s=6, color="magenta", label=f"outside (every second of {len(showcase.exterior_uv)})")
    _crop(axes, np.vstack([inside, outside]), showcase.rgb.shape)
    axes.set_title("Fig. 6.5: colour sample points inside and outside the projected box")
    axes.legend(loc="lower right", fontsize=8)
    axes.axis("off")
    figure.tight_layout()
    figure.savefig(path)


def draw_poses(showcase, path):
    """Fig. 6.6: the measured pose (green), the potential hinge (orange), the ideal hinge line (red) and the
    pose that puts the hinge on it (blue), seen from above in the world."""
    figure = Figure(figsize=(9, 5.5), dpi=DPI)
    axes = figure.subplots()
    for outline, hinge, colour, label in ((showcase.inspected, showcase.hinge_inspected, "green", "measured pose"),
                                          (showcase.placed, showcase.hinge_placed, "blue", "pose for the test")):
        closed = np.vstack([outline, outline[:1]])
        axes.plot(closed[:, 0], closed[:, 1], color=colour, lw=1.5, label=label)
        axes.plot(hinge[:, 0], hinge[:, 1], color="orange", lw=3)
    axes.plot([], [], color="orange", lw=3, label="potential hinge")
    ideal = np.asarray(IDEAL_HINGE)
    axes.plot(ideal[:, 0], ideal[:, 1], color="red", lw=2, label="ideal hinge line")
    axes.axvspan(axes.get_xlim()[0], 0.0, color="0.92", zorder=0)
    axes.set_aspect("equal")
    axes.set_xlabel("world x (m); the table covers x < 0")
    axes.set_ylabel("world y (m)")
    axes.set_title("Fig. 6.6: placing a potential hinge on the ideal hinge line")
    axes.legend(loc="upper left", fontsize=8)
    figure.tight_layout()
    figure.savefig(path)


def draw_efforts(showcase, path):
    """Fig. 6.7: the smoothed effort of the test motion with and without a hinge against the baseline."""
    figure = Figure(figsize=(9, 4.8), dpi=DPI)
    axes = figure.subplots()
    for values, colour, label in ((showcase.baseline_n, "black", "baseline (recorded)"),
                                  (showcase.hinge_effort_n, "green", f"hinge present: {showcase.hinge_kind}"),
                                  (showcase.no_hinge_effort_n, "red", f"no hinge: {showcase.no_hinge_kind}")):
        t = np.arange(len(values)) / FORCE_RATE_HZ
        axes.plot(t, values, color=colour, label=label)
    t = np.arange(len(showcase.baseline_n)) / FORCE_RATE_HZ
    axes.plot(t, np.asarray(showcase.baseline_n) + ZETA_H_N, color="black", ls="--", lw=0.8, label="baseline + $\\zeta_h$")
    axes.set_xlabel("time (s)")
    axes.set_ylabel("effort, moving average of 50 (N)")
    axes.set_title("Fig. 6.7: effort of the hinge test against the baseline")
    axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path)
