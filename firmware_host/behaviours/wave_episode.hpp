// wave_episode.hpp: one detection episode of Sec. 4.2.1 over a Robot and a Camera.
//
// The robot holds still, passes gamma(t) = A sin(2 pi f t) (Eq. 4.1) through one wrist joint for a few
// cycles, holds still again while the camera records the end of the motion, and returns the wrist to
// where it was. Every frame's grey image goes through libcore's block flow; every block's motion goes
// into the wave detector, which then correlates it with the delayed input (Eq. 4.5) and labels the
// connected sets of matching blocks.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "amb/amb.h"
#include "amb/host/camera.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "amb/host/libcore_component.hpp"

namespace amb::host {

// The exploratory wave.
struct WaveMotion {
    std::size_t joint = 0;       // the wrist joint that waves
    double amplitude_rad = 0.1;  // A of Eq. 4.1
    double frequency_hz = 1.0;   // f of Eq. 4.1
    double cycles = 3.0;         // how many periods play
    double hold_s = 0.4;         // held still before the wave
    double settle_s = 0.5;       // held still after it: the last motion reaches the camera
};

struct WaveEpisodeConfig {
    amb_intrinsics camera{};           // the colour camera the flow sees
    double camera_rate_hz = 30.0;      // frames per second, for the episode's capacity and delays
    std::vector<JointRange> limits;    // per joint: no command leaves these
    std::vector<double> max_speeds_rad_s;  // per joint: the speed every command allows
    int search_radius_px = 8;          // block flow search, +-R
    amb_flow_subpixel subpixel = AMB_FLOW_SUBPIXEL_NONE;
    int still_margin = 64;             // SAD a flat block must gain to move (amb_block_flow_config)
    bool normalise_brightness = true;  // frames scaled to one brightness: flicker moves no block
    double lambda_hand = 0.52;         // Sec. 4.2.1
    int smoothing_frames = 5;          // running mean of each block's motion (amb_wave_config)
    double max_episode_s = 12.0;       // capacity of the episode
    double frame_timeout_s = 1.0;      // a camera silent this long fails the episode
};

// What an episode saw: the matching sets of blocks and the maps behind them.
struct WaveEpisodeResult {
    WaveMotion motion;
    amb_wave_signal signal{};
    std::int32_t blocks_x = 0, blocks_y = 0;
    std::int32_t frames = 0;
    std::vector<amb_wave_component> components;  // largest first
    std::vector<std::int32_t> labels;            // per block: 0, or the rank + 1 of its component
    std::vector<float> ncc_x, ncc_y;             // per block: the best correlation of x and y motion
    std::vector<std::uint8_t> rest_image;        // grey, the last frame: the hand at rest after the wave
    double rest_time_s = 0.0;
};

class WaveEpisode {
public:
    static Status create(const WaveEpisodeConfig &config, std::unique_ptr<WaveEpisode> &out);

    // Plays one episode from the robot's current pose and detects. The wrist's wave is centred where the
    // wrist is, or moved inwards to fit within its limits.
    Status run(Robot &robot, Camera &camera, const WaveMotion &motion, WaveEpisodeResult &result);
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return {flow_.footprint, wave_.footprint}; }

private:
    explicit WaveEpisode(const WaveEpisodeConfig &config) : config_(config) {}
    Status grab_grey(Camera &camera, Frame &frame);
    Status command(Robot &robot, const std::vector<double> &targets);
    void collect(const amb_wave_detection &detection, WaveEpisodeResult &result) const;

    WaveEpisodeConfig config_;
    LibcoreComponent<amb_block_flow> flow_;
    LibcoreComponent<amb_wave> wave_;
    std::vector<std::uint8_t> grey_;
};

}  // namespace amb::host
