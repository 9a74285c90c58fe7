// locate_hand_with_wave.cpp: one or two wave episodes and the decision between their sets of blocks.
#include "locate_hand_with_wave.hpp"

#include <algorithm>
#include <cstdlib>

namespace amb::host {
namespace {

// The sets of an episode large enough to count, as indices into its components (largest first).
std::vector<int> significant(const LocateHandConfig &config, const WaveEpisodeResult &episode) {
    std::vector<int> sets;
    for (std::size_t i = 0; i < episode.components.size(); ++i)
        if (episode.components[i].blocks >= config.min_blocks) sets.push_back(static_cast<int>(i));
    return sets;
}

bool is_rival(const LocateHandConfig &config, int largest_blocks, int other_blocks) {
    return other_blocks >= config.rival_blocks || other_blocks >= config.rival_fraction * largest_blocks;
}

// Sets of one episode that are taken for one object: a hand whose palm shows no motion breaks into
// pieces around it, so sets whose boxes come within merge_gap_px of each other form one group.
struct Group {
    std::vector<int> sets;
    int blocks = 0;
    amb_pixel_box box{};
};

bool near(const amb_pixel_box &a, const amb_pixel_box &b, int gap) {
    return a.x <= b.x + b.width + gap && b.x <= a.x + a.width + gap && a.y <= b.y + b.height + gap &&
           b.y <= a.y + a.height + gap;
}

amb_pixel_box united(const amb_pixel_box &a, const amb_pixel_box &b) {
    const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

// Groups of `sets` (largest first), themselves largest first.
std::vector<Group> grouped(const LocateHandConfig &config, const WaveEpisodeResult &episode, const std::vector<int> &sets) {
    std::vector<Group> groups;
    for (int set : sets) {
        const amb_wave_component &c = episode.components[set];
        Group joined{{set}, c.blocks, c.box};
        // Merge every group this set (or what it has joined so far) comes near, until none is left.
        for (bool merged = true; merged;) {
            merged = false;
            for (std::size_t g = 0; g < groups.size(); ++g)
                if (near(groups[g].box, joined.box, config.merge_gap_px)) {
                    joined.sets.insert(joined.sets.end(), groups[g].sets.begin(), groups[g].sets.end());
                    joined.blocks += groups[g].blocks;
                    joined.box = united(joined.box, groups[g].box);
                    groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(g));
                    merged = true;
                    break;
                }
        }
        groups.push_back(joined);
    }
    std::stable_sort(groups.begin(), groups.end(), [](const Group &a, const Group &b) { return a.blocks > b.blocks; });
    return groups;
}

// Whether a block of set `component` of `later` is within one block of a block of `earlier`'s `sets`.
bool lies_on(const WaveEpisodeResult &later, int component, const WaveEpisodeResult &earlier, const std::vector<int> &sets) {
    for (std::int32_t by = 0; by < later.blocks_y; ++by)
        for (std::int32_t bx = 0; bx < later.blocks_x; ++bx) {
            if (later.labels[by * later.blocks_x + bx] != component + 1) continue;
            for (std::int32_t ny = std::max(0, by - 1); ny <= std::min(earlier.blocks_y - 1, by + 1); ++ny)
                for (std::int32_t nx = std::max(0, bx - 1); nx <= std::min(earlier.blocks_x - 1, bx + 1); ++nx) {
                    const std::int32_t label = earlier.labels[ny * earlier.blocks_x + nx];
                    if (label && std::find(sets.begin(), sets.end(), label - 1) != sets.end()) return true;
                }
        }
    return false;
}

void answer(HandLocation &location, const WaveEpisodeResult &episode, const Group &hand, const std::string &reason) {
    location.outcome = HandLocationOutcome::found;
    location.reason = reason;
    location.box = hand.box;
    location.x = hand.box.x + 0.5 * hand.box.width;
    location.y = hand.box.y + 0.5 * hand.box.height;
    location.blocks = hand.blocks;
    location.block_mask.assign(episode.labels.size(), 0);
    for (std::size_t i = 0; i < episode.labels.size(); ++i)
        location.block_mask[i] = std::find(hand.sets.begin(), hand.sets.end(), episode.labels[i] - 1) != hand.sets.end();
}

// The one group among `candidates` (sets, largest first) without a rival, if there is one.
void decide_among(const LocateHandConfig &config, const WaveEpisodeResult &episode, const std::vector<int> &candidates,
                  const std::string &where, HandLocation &location) {
    const std::vector<Group> groups = grouped(config, episode, candidates);
    if (groups.empty()) {
        location.outcome = HandLocationOutcome::not_found;
        location.reason = "no set of blocks matched the wave" + where;
        return;
    }
    if (groups.size() > 1 && is_rival(config, groups[0].blocks, groups[1].blocks)) {
        location.outcome = HandLocationOutcome::ambiguous;
        location.reason = std::to_string(groups.size()) + " separate groups of blocks matched the wave" + where;
        return;
    }
    answer(location, episode, groups[0], "one group of blocks matched the wave" + where);
}

}  // namespace

bool first_episode_conclusive(const LocateHandConfig &config, const WaveEpisodeResult &first) {
    const std::vector<Group> groups = grouped(config, first, significant(config, first));
    if (groups.empty()) return false;
    return groups.size() == 1 || !is_rival(config, groups[0].blocks, groups[1].blocks);
}

HandLocation decide_hand(const LocateHandConfig &config, const WaveEpisodeResult &first, const WaveEpisodeResult *second) {
    HandLocation location;
    location.episodes.push_back(first);
    if (!second) {
        decide_among(config, first, significant(config, first), " in one episode", location);
        return location;
    }
    location.episodes.push_back(*second);
    const std::vector<int> first_sets = significant(config, first);
    std::vector<int> candidates;
    for (int set : significant(config, *second))
        if (first_sets.empty() || lies_on(*second, set, first, first_sets)) candidates.push_back(set);
    decide_among(config, *second, candidates,
                 first_sets.empty() ? " in a second episode" : " at both frequencies", location);
    return location;
}

Status LocateHandWithWave::create(const LocateHandConfig &config, std::unique_ptr<LocateHandWithWave> &out) {
    if (config.min_blocks < 1 || config.rival_blocks < config.min_blocks || !(config.rival_fraction > 0))
        return Status::error(Status::Code::invalid_argument,
                             "locate hand: min_blocks >= 1, rival_blocks >= min_blocks and rival_fraction > 0");
    if (!(config.second_frequency_hz > 0) ||
        std::abs(config.second_frequency_hz - config.wave.frequency_hz) < 0.1 * config.wave.frequency_hz)
        return Status::error(Status::Code::invalid_argument,
                             "locate hand: the second frequency must differ from the first by more than 10%");
    std::unique_ptr<LocateHandWithWave> made(new LocateHandWithWave(config));
    if (Status s = WaveEpisode::create(config.episode, made->episode_); !s) return s;
    out = std::move(made);
    return Status::ok();
}

Status LocateHandWithWave::locate(Robot &robot, Camera &camera, HandLocation &location) {
    WaveEpisodeResult first;
    if (Status s = episode_->run(robot, camera, config_.wave, first); !s) return s;
    if (first_episode_conclusive(config_, first)) {
        location = decide_hand(config_, first, nullptr);
        return Status::ok();
    }
    // Nothing, or rivals: a second episode at another frequency.
    WaveMotion other = config_.wave;
    other.frequency_hz = config_.second_frequency_hz;
    other.amplitude_rad = config_.second_amplitude_rad;
    WaveEpisodeResult second;
    if (Status s = episode_->run(robot, camera, other, second); !s) return s;
    location = decide_hand(config_, first, &second);
    return Status::ok();
}

}  // namespace amb::host
