"""Wave detection (Eq. 4.5) against an independent numpy computation, and its outputs as numpy views."""
import numpy as np
import pytest

amb_core = pytest.importorskip("amb_core", reason="the pybind11 module is built by ./amb test")

BLOCKS_X, BLOCKS_Y, FRAMES, RATE = 12, 9, 140, 30.0
FREQUENCY, START, CYCLES, DELAYS = 0.8, 0.6, 3.0, 24


def episode(seed):
    """Random motion everywhere, a waving patch of blocks, and a random-walk mover, to 1/256 px."""
    rng = np.random.default_rng(seed)
    t = np.arange(FRAMES) / RATE
    motion = np.zeros((FRAMES, BLOCKS_Y, BLOCKS_X), dtype=[("dx", "f4"), ("dy", "f4"), ("search_dx", "i2"),
                                                           ("search_dy", "i2"), ("sad", "u2")])
    motion["dx"] = rng.normal(0, 0.4, motion.shape)
    motion["dy"] = rng.normal(0, 0.4, motion.shape)
    s = t - START
    velocity = np.where((s >= 0) & (s <= CYCLES / FREQUENCY), np.cos(2 * np.pi * FREQUENCY * (s - 0.07)), 0.0)
    motion["dx"][:, 2:5, 3:6] += (1.2 * velocity)[:, None, None]
    motion["dy"][:, 2:5, 3:6] += (-0.9 * velocity)[:, None, None]
    motion["dx"][:, 6:8, 8:11] += np.cumsum(rng.normal(0, 0.5, FRAMES))[:, None, None]
    # On the detector's grid of 1/256 px, which it keeps exactly (amb_wave_add_motion).
    for component in ("dx", "dy"):
        motion[component] = np.round(motion[component] * 256) / 256
    return t, motion


def running_mean(series, frames):
    """The mean over `frames` frames centred on each, fewer at the ends (np.convolve of the series and of
    ones: sums over the window and the counts in it)."""
    window = np.ones(frames)
    return np.convolve(series, window, mode="same") / np.convolve(np.ones_like(series), window, mode="same")


def numpy_ncc(series, t):
    """max over the delays of Eq. 4.5, rho = cov / sqrt(var var), with np.corrcoef, and the argmax."""
    s = t - START
    inside = (s >= 0) & (s <= CYCLES / FREQUENCY)
    best, best_k = -np.inf, 0
    for k in range(DELAYS):
        delayed = np.where(inside, np.sin(2 * np.pi * FREQUENCY * (s - k / (FREQUENCY * DELAYS))), 0.0)
        rho = np.corrcoef(delayed, series)[0, 1]
        if rho > best:
            best, best_k = rho, k
    return best, best_k


@pytest.mark.parametrize("smoothing", [0, 5])
def test_ncc_map_matches_numpy_and_the_hand_is_the_largest_matching_set(smoothing):
    t, motion = episode(1)
    wave = amb_core.WaveDetector(BLOCKS_X, BLOCKS_Y, max_frames=FRAMES, max_delays=DELAYS, smoothing_frames=smoothing)
    for i in range(FRAMES):
        wave.add_motion(motion[i], float(t[i]))
    result = wave.detect(FREQUENCY, START, CYCLES, DELAYS)
    ncc_x, ncc_y = wave.ncc_x, wave.ncc_y
    assert ncc_x.shape == (BLOCKS_Y, BLOCKS_X) and not ncc_x.flags.owndata
    for by in range(BLOCKS_Y):
        for bx in range(BLOCKS_X):
            for ours, delays, component in ((ncc_x, wave.best_delay_x, "dx"), (ncc_y, wave.best_delay_y, "dy")):
                series = motion[component][:, by, bx].astype(float)
                expected, k = numpy_ncc(running_mean(series, smoothing) if smoothing else series, t)
                assert ours[by, bx] == pytest.approx(expected, abs=2e-5), (by, bx, component)
                if expected > 0.3:
                    assert delays[by, bx] == k
    matched = (ncc_x >= 0.52) & (ncc_y >= 0.52)
    assert result["matched_blocks"] == matched.sum()
    hand = result["components"][0]
    assert hand["box"] == (3 * 8, 2 * 8, 3 * 8, 3 * 8)
    assert hand["blocks"] == 9
    assert np.all(wave.labels[2:5, 3:6] == 1)
    assert np.all(wave.labels[6:8, 8:11] != 1), "the random mover is not the hand"


def test_a_single_curve_against_delay_is_the_same_computation():
    t, motion = episode(2)
    wave = amb_core.WaveDetector(BLOCKS_X, BLOCKS_Y, max_frames=FRAMES, max_delays=DELAYS)
    for i in range(FRAMES):
        wave.add_motion(motion[i], float(t[i]))
    block = 3 * BLOCKS_X + 4
    curve_x, curve_y = wave.ncc_curve(FREQUENCY, START, CYCLES, DELAYS, block)
    assert curve_x.shape == (DELAYS,)
    s = t - START
    inside = (s >= 0) & (s <= CYCLES / FREQUENCY)
    for k in range(DELAYS):
        delayed = np.where(inside, np.sin(2 * np.pi * FREQUENCY * (s - k / (FREQUENCY * DELAYS))), 0.0)
        assert curve_y[k] == pytest.approx(np.corrcoef(delayed, motion["dy"][:, 3, 4])[0, 1], abs=2e-5)


def test_a_full_episode_and_bad_signals_raise_core_errors():
    wave = amb_core.WaveDetector(4, 3, max_frames=3, max_delays=8)
    still = np.zeros((3, 4), dtype=amb_core.BlockFlow(32, 24).motions.dtype)
    for i in range(3):
        wave.add_motion(still, i / 30)
    with pytest.raises(amb_core.CoreError, match="AMB_E_CAPACITY.*max_frames 3"):
        wave.add_motion(still, 0.2)
    with pytest.raises(amb_core.CoreError, match="delays 9"):
        wave.detect(1.0, 0.0, 1.0, 9)
    with pytest.raises(amb_core.CoreError, match="12 blocks"):
        wave.add_motion(np.zeros((2, 2), dtype=still.dtype), 0.0)
