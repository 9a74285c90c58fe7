"""A wave episode of LocateHandWithWave recorded and replayed through libcore, for the figures and the demo.

The behaviour keeps only its maps (the best NCC per block and the labels). To show what lies behind them
(the block flow of a frame, Fig. 4.1; the NCC of one block against delay, Fig. 4.2), the camera keeps the
grey images it served, and the first episode is replayed through amb_core's BlockFlow and WaveDetector
configured as the behaviour was: the replay gives the behaviour's own maps again, exactly.
"""
from dataclasses import dataclass

import numpy as np

from amb_harness.sim.robot import SimCamera
from amb_harness.support.core import amb_core


class GreyKeepingCamera(SimCamera):
    """A SimCamera that keeps the grey image (BT.601, as the behaviours make it) and the time of each of
    its first `capacity` grabs."""

    def __init__(self, world, capacity):
        super().__init__(world, depth=False)
        self.capacity = capacity
        self.grey = []
        self.times = []

    def grab(self):
        rgb, depth, time_s, index = super().grab()
        if len(self.grey) < self.capacity:
            self.grey.append(amb_core.grey_from_rgb(rgb))
            self.times.append(time_s)
        return rgb, depth, time_s, index


def episode_capacity(find_hand, rate_hz):
    """Enough grabs for the first wave episode of the find_hand settings (support/behaviour_settings.py) at
    the camera's rate: one before the wave, then one per camera period through the hold, the wave and the
    settling, with room to spare."""
    seconds = find_hand["hold_s"] + find_hand["cycles"] / find_hand["frequency_hz"] + find_hand["settle_s"]
    return int(np.ceil(seconds * rate_hz)) + 8


@dataclass
class ReplayedEpisode:
    motions: np.ndarray        # (frames, blocks_y, blocks_x) amb_block_motion records, frame k from grey k to k + 1
    motion_times: np.ndarray   # (frames,) the midpoint of the two frames' times, s
    wave: object               # amb_core.WaveDetector holding the episode, detected with `signal`
    signal: tuple              # (frequency_hz, start_time_s, cycles, delays) as WaveDetector.detect takes it
    grey: list                 # the episode's frames; the last is the hand at rest where the wave was centred

    def ncc_curve(self, block_y, block_x):
        """Fig. 4.2: the NCC of the block's x and y motion against each delay of the signal."""
        return self.wave.ncc_curve(*self.signal, block_y * self.motions.shape[2] + block_x)


def replay_first_episode(config, camera, location):
    """The first episode of a LocateHandWithWave result (`location`, with the find_hand settings `config`)
    from the grey images `camera` (a GreyKeepingCamera) kept, through BlockFlow and WaveDetector as the
    behaviour ran them."""
    episode = location["episodes"][0]
    grabs = episode["frames"] + 1
    if len(camera.grey) < grabs:
        raise ValueError(f"the camera kept {len(camera.grey)} frames; the first episode took {grabs}")
    height, width = camera.grey[0].shape
    flow = amb_core.BlockFlow(width, height, config["search_radius_px"],
                              subpixel="equiangular" if config["subpixel"] else "none",
                              still_margin=config["still_margin"], normalise_brightness=config["normalise_brightness"])
    wave = amb_core.WaveDetector(flow.blocks_x, flow.blocks_y, max_frames=episode["frames"],
                                 max_delays=episode["delays"], lambda_hand=config["lambda_hand"],
                                 smoothing_frames=config["smoothing_frames"])
    motions, times = [], []
    for k in range(grabs):
        flow.push(camera.grey[k])
        if k:
            times.append(0.5 * (camera.times[k - 1] + camera.times[k]))
            wave.add_flow(flow, times[-1])
            motions.append(flow.motions.copy())
    signal = (episode["frequency_hz"], episode["start_time_s"], episode["cycles"], episode["delays"])
    wave.detect(*signal)
    return ReplayedEpisode(np.array(motions), np.array(times), wave, signal, camera.grey[:grabs])
