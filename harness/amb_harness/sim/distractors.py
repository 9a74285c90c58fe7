"""Distractors: motion in view that is not the hand, and flickering light.

- "periodic": a box sliding to and fro on the table at its own frequency (not the wave's);
- "pendulum": a ball on a rod swinging beside the hand, at the period its length gives;
- "random_box": a person-sized box wandering sideways at random between the table and the wall;
- flicker: every light's intensity wavers from frame to frame.

Each is a mocap body (or the lights) placed kinematically; every motion is a fixed function of time
whose phases and frequencies are drawn once from the world's seed. They are placed for BERT's start
pose: in view, beside or behind the hand (further from the camera), never in front of it.
"""
import math

import mujoco
import numpy as np

GRAVITY_M_S2 = 9.81

PERIODIC_CENTRE_M = (1.0, -0.02, 0.0)      # z is added to the table top
PERIODIC_HALF_SIZE_M = (0.05, 0.05, 0.05)
PERIODIC_AMPLITUDE_M = 0.10                # along y
PERIODIC_FREQUENCY_HZ = 0.3

PENDULUM_PIVOT_M = (1.2, 0.15, 1.3)
PENDULUM_LENGTH_M = 1.0                    # period 2 s: 0.5 Hz
PENDULUM_BOB_RADIUS_M = 0.06
PENDULUM_AMPLITUDE_RAD = 0.25              # swings in the y-z plane

BOX_HALF_SIZE_M = (0.15, 0.25, 0.85)       # a person: 0.3 m deep, 0.5 m wide, 1.7 m tall
BOX_GAP_TO_WALL_M = 0.1
BOX_CENTRE_Y_M = 0.5
BOX_RANGE_M = 0.9                          # wanders within +-0.9 m of BOX_CENTRE_Y_M
BOX_FREQUENCIES_HZ = (0.03, 0.25)          # of the three sines that make its wandering

FLICKER_DEPTH = 0.12                       # relative intensity swing
FLICKER_FREQUENCIES_HZ = (7.3, 13.1, 2.3)  # aliased by the 30 Hz frame rate into an irregular flicker


class Distractors:
    """The distractors of a SceneOptions; rng draws their phases and frequencies; table_top_z_m and
    floor_z_m are where the sliding box and the person-sized box stand."""

    def __init__(self, scene, rng, table_top_z_m, floor_z_m):
        self.names = scene.distractors
        self.flicker = scene.flicker
        self._table_top_z = table_top_z_m
        self._floor_z = floor_z_m
        self._wall_x = scene.wall_distance_m
        self._periodic_phase = rng.uniform(0, 2 * math.pi)
        self._pendulum_phase = rng.uniform(0, 2 * math.pi)
        self._box_frequencies = rng.uniform(*BOX_FREQUENCIES_HZ, size=3)
        self._box_phases = rng.uniform(0, 2 * math.pi, size=3)
        self._flicker_phases = rng.uniform(0, 2 * math.pi, size=len(FLICKER_FREQUENCIES_HZ))
        self._mocap = {}
        self._light_diffuse = self._light_ambient = self._headlight = None

    def add_to(self, spec):
        """Adds a mocap body with geoms for every distractor of the scene."""
        world = spec.worldbody
        if "periodic" in self.names:
            body = world.add_body(name="distractor_periodic", mocap=True)
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=list(PERIODIC_HALF_SIZE_M),
                          rgba=[0.85, 0.15, 0.1, 1.0], contype=0, conaffinity=0)
        if "pendulum" in self.names:
            body = world.add_body(name="distractor_pendulum", mocap=True)
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=[0, 0, 0, 0, 0, -PENDULUM_LENGTH_M],
                          size=[0.006, 0, 0], rgba=[0.2, 0.2, 0.2, 1.0], contype=0, conaffinity=0)
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=[0, 0, -PENDULUM_LENGTH_M],
                          size=[PENDULUM_BOB_RADIUS_M, 0, 0], rgba=[0.1, 0.35, 0.8, 1.0],
                          contype=0, conaffinity=0)
        if "random_box" in self.names:
            body = world.add_body(name="distractor_random_box", mocap=True)
            body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=list(BOX_HALF_SIZE_M), material="cloth_surface",
                          contype=0, conaffinity=0)

    def bind(self, model):
        """Finds the distractors in the compiled model; keeps the lights' own intensities."""
        for name in self.names:
            body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"distractor_{name}")
            self._mocap[name] = model.body_mocapid[body]
        self._light_diffuse = model.light_diffuse.copy()
        self._light_ambient = model.light_ambient.copy()
        self._headlight = (model.vis.headlight.diffuse.copy(), model.vis.headlight.ambient.copy())

    def place(self, model, data, time):
        """Puts every distractor where it is at time and sets the lights' flicker."""
        if "periodic" in self._mocap:
            x, y, z = PERIODIC_CENTRE_M
            offset = PERIODIC_AMPLITUDE_M * math.sin(2 * math.pi * PERIODIC_FREQUENCY_HZ * time + self._periodic_phase)
            data.mocap_pos[self._mocap["periodic"]] = (x, y + offset, self._table_top_z + PERIODIC_HALF_SIZE_M[2] + z)
        if "pendulum" in self._mocap:
            period = 2 * math.pi * math.sqrt(PENDULUM_LENGTH_M / GRAVITY_M_S2)
            angle = PENDULUM_AMPLITUDE_RAD * math.cos(2 * math.pi * time / period + self._pendulum_phase)
            mocap = self._mocap["pendulum"]
            data.mocap_pos[mocap] = PENDULUM_PIVOT_M
            data.mocap_quat[mocap] = (math.cos(angle / 2), math.sin(angle / 2), 0.0, 0.0)   # about x
        if "random_box" in self._mocap:
            wander = np.sin(2 * math.pi * self._box_frequencies * time + self._box_phases).sum() / 3
            data.mocap_pos[self._mocap["random_box"]] = (
                self._wall_x - BOX_GAP_TO_WALL_M - BOX_HALF_SIZE_M[0], BOX_CENTRE_Y_M + BOX_RANGE_M * wander,
                self._floor_z + BOX_HALF_SIZE_M[2])
        if self.flicker:
            waves = np.sin(2 * math.pi * np.array(FLICKER_FREQUENCIES_HZ) * time + self._flicker_phases)
            gain = 1.0 - FLICKER_DEPTH * (0.5 + 0.5 * waves.mean())
            model.light_diffuse[:] = gain * self._light_diffuse
            model.light_ambient[:] = gain * self._light_ambient
            model.vis.headlight.diffuse[:] = gain * self._headlight[0]
            model.vis.headlight.ambient[:] = gain * self._headlight[1]
