"""A kinematics run against the simulator's truth: the identified axes against the true ones (direction; the
position of a revolute axis near the hand), the identified joint types against the MJCF's, and the IK grid's
prediction errors (Fig. 4.14)."""
import numpy as np

from amb_harness.metrics.true_axes import line_distance
from amb_harness.support.robot_description import PRISMATIC


def axis_errors(run, description):
    """Direction and position errors (degrees, mm) of the fitted axes and of the thesis's endpoint screws;
    positions of the truly revolute joints only (a prismatic joint's axis has a direction alone); also each
    joint's own errors (axis_err_by_joint)."""
    index = {j.name: i for i, j in enumerate(description.joints)}
    fit_dir, fit_pos, end_dir, end_pos, prismatic_dir, by_joint = [], [], [], [], [], {}
    for joint in run.model.joints:
        true_direction, true_point = run.true_axes[joint["robot_joint"]]
        error = angle_deg(joint["direction"], true_direction)
        fit_dir.append(error)
        by_joint[joint["name"]] = {"dir_deg": round(error, 3)}
        if description.joints[joint["robot_joint"]].type == PRISMATIC:
            prismatic_dir.append(error)
        else:
            fit_pos.append(line_distance(joint["point"], true_point, true_direction) * 1e3)
            by_joint[joint["name"]]["pos_mm"] = round(fit_pos[-1], 2)
    for identified in run.identified:
        robot_joint = index[identified["name"]]
        true_direction, true_point = run.true_axes[robot_joint]
        screw = identified["endpoints"]
        end_dir.append(angle_deg(screw.direction, true_direction))
        if description.joints[robot_joint].type != PRISMATIC:
            end_pos.append(line_distance(np.asarray(screw.point), true_point, true_direction) * 1e3)
    return {"axis_dir_err_deg_max": largest(fit_dir), "axis_dir_err_deg_mean": mean(fit_dir),
            "axis_pos_err_mm_max": largest(fit_pos), "axis_pos_err_mm_mean": mean(fit_pos),
            "endpoint_axis_dir_err_deg_max": largest(end_dir), "endpoint_axis_pos_err_mm_max": largest(end_pos),
            "prismatic_dir_err_deg_max": largest(prismatic_dir), "axis_err_by_joint": by_joint}


def joint_types(model, description):
    """How the identified types compare with the simulator's (the MJCF's hinge or slide)."""
    identified = {j["name"]: j["type"] for j in model.joints}
    prismatic = [j.name for j in description.joints if j.type == PRISMATIC]
    return {"prismatic_joints_true": len(prismatic),
            "prismatic_joints_identified": sum(identified[name] == PRISMATIC for name in prismatic),
            "joints_misclassified": [j.name for j in description.joints if identified[j.name] != j.type]}


def grid_errors(grid):
    """Sizes of the grid's prediction errors: translation (mm) and rotation (degrees), median, p95, max."""
    translation = np.linalg.norm(np.array(grid["translation_m"]).reshape(-1, 3), axis=1) * 1e3
    rotation = np.degrees(np.linalg.norm(np.array(grid["rotation_rad"]).reshape(-1, 3), axis=1))
    return {"pred_err_mm_median": percentile(translation, 50), "pred_err_mm_p95": percentile(translation, 95),
            "pred_err_mm_max": percentile(translation, 100), "rot_err_deg_median": percentile(rotation, 50),
            "rot_err_deg_p95": percentile(rotation, 95)}


def angle_deg(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.degrees(np.arccos(np.clip(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))))


def largest(values):
    return max(values) if values else None


def mean(values):
    return float(np.mean(values)) if values else None


def percentile(values, q):
    return float(np.percentile(values, q)) if len(values) else None
