"""Drawings of the hand model (Sec. 4.2.3): the surfels from several sides (Fig. 4.6), the phi_model x d_max study
(Fig. 4.7) and tracking error histograms."""

import numpy as np
from matplotlib.figure import Figure

from amb_harness.drawing import DPI

VIEW_YAW_DEG = (-70.0, 0.0, 70.0, 180.0)  # turns of the viewer about the model's vertical (camera y) axis
HISTOGRAM_BINS = 20


def yaw_rotation(degrees):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def draw_surfel_model(positions, normals, colours, radii, path):
    """The surfels as discs seen orthographically along the model frame's z turned by each yaw: only those
    facing the viewer, far ones first, each of its colour times |cos| of its normal to the view."""
    figure = Figure(figsize=(3.2 * len(VIEW_YAW_DEG), 3.6), dpi=DPI)
    centre = positions.mean(axis=0)
    extent = 1000 * np.max(np.linalg.norm(positions - centre, axis=1))
    for k, yaw in enumerate(VIEW_YAW_DEG):
        axes = figure.add_subplot(1, len(VIEW_YAW_DEG), k + 1)
        turn = yaw_rotation(yaw)
        p, n = (positions - centre) @ turn.T, normals @ turn.T
        facing = -n[:, 2]  # the viewer looks along +z
        shown = np.nonzero(facing > 0)[0]
        shown = shown[np.argsort(-p[shown, 2])]
        shade = (0.25 + 0.75 * facing[shown])[:, None]
        rgb = np.clip(colours[shown] / 255.0 * shade, 0, 1)
        # Marker areas in points^2 from the radii: the axes span 2 * extent mm over about 2.6 inches.
        points_per_mm = 2.6 * 72 / (2 * extent)
        axes.scatter(1000 * p[shown, 0], -1000 * p[shown, 1], s=(2 * 1000 * radii[shown] * points_per_mm) ** 2,
                     c=rgb, marker="h", linewidths=0)
        axes.set_xlim(-extent, extent)
        axes.set_ylim(-extent, extent)
        axes.set_aspect("equal")
        axes.set_title(f"turned {yaw:+.0f} deg", fontsize=9)
        axes.set_xlabel("mm", fontsize=8)
        axes.tick_params(labelsize=7)
    figure.suptitle(f"Fig. 4.6: the hand's surfel model, {len(radii)} surfels", fontsize=10)
    figure.savefig(path)


def draw_parameter_study(study, path):
    """Fig. 4.7 from the hand_model eval's phi_model_x_d_max_rms_mm ({"phi<deg>_dmax<mm>mm": rms_mm})."""
    cells = {}
    for key, rms in study.items():  # keys read phi<degrees>_dmax<millimetres>mm
        phi, d_max = key[len("phi"):-len("mm")].split("_dmax")
        cells[(float(phi), float(d_max))] = rms
    phis, d_maxes = sorted({c[0] for c in cells}), sorted({c[1] for c in cells})
    table = np.array([[cells.get((phi, d), np.nan) for d in d_maxes] for phi in phis])
    figure = Figure(figsize=(5.0, 4.0), dpi=DPI)
    axes = figure.add_subplot()
    image = axes.imshow(table, cmap="viridis_r", origin="lower")
    for r in range(len(phis)):
        for c in range(len(d_maxes)):
            axes.text(c, r, f"{table[r, c]:.2f}", ha="center", va="center", fontsize=9,
                      color="white" if table[r, c] > np.nanmean(table) else "black")
    axes.set_xticks(range(len(d_maxes)), [f"{d:g}" for d in d_maxes])
    axes.set_yticks(range(len(phis)), [f"{phi:g}" for phi in phis])
    axes.set_xlabel("d_max (mm)")
    axes.set_ylabel("phi_model (degrees)")
    figure.colorbar(image, ax=axes, label="RMS distance from the true mesh (mm)")
    axes.set_title("Fig. 4.7: phi_model x d_max, model RMS (mm)", fontsize=10)
    figure.tight_layout()
    figure.savefig(path)


def draw_error_histograms(errors, path):
    """errors: {label: (translation errors (m), rotation vectors (rad))}, stacked in each axis's histogram."""
    figure = Figure(figsize=(10.0, 5.5), dpi=DPI)
    labels = list(errors)
    for r, (scale, unit, what) in enumerate(((1000.0, "mm", "translation"), (np.degrees(1.0), "degrees", "rotation"))):
        for c, axis in enumerate("xyz"):
            axes = figure.add_subplot(2, 3, 3 * r + c + 1)
            axes.hist([scale * np.abs(errors[label][r][:, c]) for label in labels], bins=HISTOGRAM_BINS, stacked=True,
                      label=labels)
            axes.set_xlabel(f"|{what} error| {'about' if r else 'in'} {axis} ({unit})", fontsize=8)
            axes.tick_params(labelsize=7)
    figure.axes[0].legend(fontsize=7)
    figure.suptitle("hand tracking errors against the truth, frames tracked with the surfel model", fontsize=10)
    figure.tight_layout()
    figure.savefig(path)
