// locate_hand_with_wave.hpp: LocateHandWithWave of Algorithm 1 (Sec. 4.2.1): the hand is the largest
// connected set of blocks whose motion matches the exploratory wave.
//
// Sets of matching blocks close to each other are taken for one object (a hand whose plain palm shows no
// motion breaks into pieces around it); the hand's box is their union. One episode is enough when one
// such group stands alone. Another group large enough to be a moving object (a rival) makes the answer
// ambiguous: something else moves at the wave's frequency. A second episode at another frequency settles
// it, because only the hand follows the wrist at both: the answer is the one group of the second
// episode's sets that lie on sets of the first. If no group or more than one comparable group survives,
// the result says ambiguous or not found; it is never a guess.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wave_episode.hpp"

namespace amb::host {

struct LocateHandConfig {
    WaveEpisodeConfig episode;
    WaveMotion wave;                     // the first episode's wave
    double second_frequency_hz = 0.7;    // the second episode's, when the first is inconclusive ...
    double second_amplitude_rad = 0.14;  // ... and its amplitude (the first's A f / f2 keeps the speed)
    int min_blocks = 3;                  // smaller sets are taken for noise
    int merge_gap_px = 16;               // sets whose boxes come this close are parts of one object
    int rival_blocks = 5;                // a second set this large ...
    double rival_fraction = 0.3;         // ... or this fraction of the largest is a rival
};

enum class HandLocationOutcome { found, ambiguous, not_found };

struct HandLocation {
    HandLocationOutcome outcome = HandLocationOutcome::not_found;
    std::string reason;                  // why, in words
    amb_pixel_box box{};                 // the hand's bounding box, pixels (found)
    double x = 0.0, y = 0.0;             // its centre, pixels: the x of Algorithm 1
    int blocks = 0;                      // blocks of the hand's set
    std::vector<std::uint8_t> block_mask;  // per block of the final episode: 1 on the hand's set
    std::vector<WaveEpisodeResult> episodes;  // one or two, in order
};

// The decision, apart from the robot: which set of the final episode is the hand. `first` alone when
// second is null.
HandLocation decide_hand(const LocateHandConfig &config, const WaveEpisodeResult &first, const WaveEpisodeResult *second);

// Whether the first episode alone is conclusive: one set of blocks without a rival. Otherwise (nothing
// matched, or rivals) a second episode follows.
bool first_episode_conclusive(const LocateHandConfig &config, const WaveEpisodeResult &first);

class LocateHandWithWave {
public:
    static Status create(const LocateHandConfig &config, std::unique_ptr<LocateHandWithWave> &out);
    Status locate(Robot &robot, Camera &camera, HandLocation &location);
    // Its libcore components' memory.
    std::vector<ComponentMemory> memory() const { return episode_->memory(); }

private:
    explicit LocateHandWithWave(const LocateHandConfig &config) : config_(config) {}
    LocateHandConfig config_;
    std::unique_ptr<WaveEpisode> episode_;
};

}  // namespace amb::host
