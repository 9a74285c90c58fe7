"""One kinematic identification of the simulated robot and its test, as amb eval kinematics, the report's
figures and the demo run it: the hand model is built (Sec. 4.2.3), IdentifyKinematics sweeps every joint
while the hand is tracked (Sec. 4.2.4), the model's files are written, and the model is tested on a 3D grid
of targets reached by IK (Fig. 4.12)."""
from dataclasses import dataclass

import numpy as np

from amb_harness.kinematics import hand_poses
from amb_harness.kinematics.grid_test import run_grid
from amb_harness.kinematics.model_file import KinematicModelFile, load_model
from amb_harness.kinematics.sim_identification import identify
from amb_harness.kinematics.true_axes import true_axes_in_camera

# Faster than the behaviour's defaults (which suit the real robot); tracking still sees < 2 mm per frame.
SIM_SETTINGS = {"max_sweep": 0.5, "max_sweep_speed": 0.2, "limit_margin": 0.12}
# Faster still, for the tests: half the frames to render. (The tracker keeps up with the arm's joints and a
# rail at this speed, not with the neck's tilt, which moves the camera.)
QUICK_SETTINGS = {**SIM_SETTINGS, "speed_fraction": 0.5, "max_sweep_speed": 0.3}
MAX_SIM_TIME_S = 20 * 60.0   # the thesis: about 20 minutes for 9 joints


class IdentificationFailed(RuntimeError):
    """IdentifyKinematics ended without a model; the message says why, naming the joint."""


@dataclass
class KinematicsRun:
    model: KinematicModelFile
    identified: list         # the behaviour's joints (name, attempts, fit, endpoints, ...), in sweep order
    true_axes: list          # (direction, point) per robot joint, camera frame, at the initial pose
    reference_rgb: np.ndarray  # the camera's colour image at the initial pose
    grid: dict               # run_grid's per-target errors
    sim_time_s: float        # simulated robot time spent identifying
    paths: dict              # the model's files: json, dh, urdf


def identify_and_test(description, seed, settings, out_dir, grid_steps=3, hand_poses_from="tracker"):
    """Identifies the robot of description in a world of seed with the hand's poses from the named source
    (kinematics/hand_poses.py: "tracker" or "truth"), writes model.json, dh.csv and model.urdf into out_dir
    and tests the model on a grid_steps^3 grid."""
    from amb_harness.sim import SimWorld

    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {"json": out_dir / "model.json", "dh": out_dir / "dh.csv", "urdf": out_dir / "model.urdf"}
    with SimWorld(description, seed=seed) as world:
        # The tracker's model is built first: the wrist turns and comes back to the initial pose.
        hand = hand_poses.SOURCES[hand_poses_from](world, seed)
        initial_true = world.true_positions()
        reference_rgb = world.capture().rgb
        behaviour, sim_time_s = identify(world, hand, settings, MAX_SIM_TIME_S)
        if behaviour.progress != "done":
            raise IdentificationFailed(behaviour.error)
        behaviour.write_model(str(paths["json"]), str(paths["dh"]), str(paths["urdf"]))
        model = load_model(paths["json"])
        true_axes = true_axes_in_camera(world, initial_true)
        grid = run_grid(world, model, hand.T_hand_tracked, steps=grid_steps, seed=seed)
    return KinematicsRun(model=model, identified=behaviour.joints, true_axes=true_axes, reference_rgb=reference_rgb,
                         grid=grid, sim_time_s=sim_time_s, paths=paths)
