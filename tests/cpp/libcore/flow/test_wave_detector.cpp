// Wave detection (Eq. 4.1-4.5, Fig. 4.2-4.3): NCC of block motion with the delayed input sine, the
// blocks matching in x and y, the largest connected set as the hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/flow/connected_blocks.hpp"
#include "flow_test_support.hpp"

namespace {

constexpr int kBlocksX = 20, kBlocksY = 15, kFrames = 150, kDelays = 30;
constexpr double kRate = 30.0;

using amb::test::WaveInMemory;

amb_wave_config wave_config(int max_frames = kFrames) {
    amb_wave_config c{};
    c.blocks_x = kBlocksX;
    c.blocks_y = kBlocksY;
    c.block_size_px = 8;
    c.max_frames = max_frames;
    c.max_delays = 64;
    c.lambda_hand = 0.52;
    return c;
}

amb_wave_signal wave_signal(double frequency = 1.0) { return {frequency, 0.5, 3.0, kDelays}; }

// The wrist's velocity (Eq. 4.3) seen by one block: amplitude times cos(2 pi f (t - start)) while the
// wave plays, with a phase lag, 0 before and after.
double wave_velocity(double t, double frequency, double start, double cycles, double amplitude, double lag) {
    const double s = t - start - lag;
    return (s >= 0 && s <= cycles / frequency) ? amplitude * std::cos(2 * M_PI * frequency * s) : 0.0;
}

struct Scene {
    std::vector<int> hand, distractor;  // block indices
    double distractor_frequency = 0.7;
    double noise_px = 0.3;
};

// Fills the episode: hand blocks move with the wave (x and y with opposite signs), distractor blocks
// with a sine of another frequency, every block with Gaussian noise.
void record(amb_wave *wave, const Scene &scene, std::uint32_t seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, scene.noise_px);
    std::vector<amb_block_motion> motions(kBlocksX * kBlocksY);
    amb_wave_begin(wave);
    for (int i = 0; i < kFrames; ++i) {
        const double t = i / kRate;
        for (auto &m : motions) m = {float(noise(random)), float(noise(random)), 0, 0, 0};
        for (int b : scene.hand) {
            motions[b].dx += float(wave_velocity(t, 1.0, 0.5, 3.0, 1.5, 0.1));
            motions[b].dy -= float(wave_velocity(t, 1.0, 0.5, 3.0, 0.8, 0.1));
        }
        for (int b : scene.distractor) {
            motions[b].dx += float(2.0 * std::sin(2 * M_PI * scene.distractor_frequency * t));
            motions[b].dy += float(2.0 * std::sin(2 * M_PI * scene.distractor_frequency * t + 1.0));
        }
        ASSERT_EQ(amb_wave_add_motion(wave, motions.data(), int(motions.size()), t), AMB_OK);
    }
}

std::vector<int> rectangle(int x0, int y0, int width, int height) {
    std::vector<int> blocks;
    for (int y = y0; y < y0 + height; ++y)
        for (int x = x0; x < x0 + width; ++x) blocks.push_back(y * kBlocksX + x);
    return blocks;
}

TEST(WaveDetector, FindsTheWavingBlocksAndIgnoresADistractorAtAnotherFrequency) {
    WaveInMemory wave(wave_config());
    ASSERT_EQ(wave.status, AMB_OK);
    Scene scene;
    scene.hand = rectangle(4, 3, 4, 3);
    scene.distractor = rectangle(13, 8, 4, 4);
    record(wave.handle, scene, 1);
    amb_wave_detection detection{};
    const amb_wave_signal signal = wave_signal();
    ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
    ASSERT_GE(detection.components, 1);
    amb_wave_component hand{};
    ASSERT_EQ(amb_wave_component_at(wave.handle, 0, &hand), AMB_OK);
    EXPECT_EQ(hand.blocks, 12);
    EXPECT_EQ(hand.box.x, 4 * 8);
    EXPECT_EQ(hand.box.y, 3 * 8);
    EXPECT_EQ(hand.box.width, 4 * 8);
    EXPECT_EQ(hand.box.height, 3 * 8);
    // y moves with amplitude 0.8 px over noise of 0.3 px for 3 of 5 s: rho ~ sqrt(0.19 / (0.19 + 0.09)) ~ 0.82.
    EXPECT_GT(hand.mean_ncc, 0.7);
    for (int b : scene.distractor) EXPECT_EQ(amb_wave_labels(wave.handle)[b], 0) << "distractor block " << b;
    for (int b : scene.hand) EXPECT_EQ(amb_wave_labels(wave.handle)[b], 1);
    // Noise alone rarely reaches lambda in both components; no other set rivals the hand.
    for (int k = 1; k < detection.components; ++k) {
        amb_wave_component other{};
        amb_wave_component_at(wave.handle, k, &other);
        EXPECT_LE(other.blocks, 2);
    }
}

TEST(WaveDetector, ADistractorAtTheSameFrequencyIsASecondLargeComponent) {
    WaveInMemory wave(wave_config());
    Scene scene;
    scene.hand = rectangle(2, 2, 3, 3);
    scene.distractor = rectangle(12, 6, 4, 4);
    scene.distractor_frequency = 1.0;  // the same as the wave: it correlates at some delay
    record(wave.handle, scene, 2);
    amb_wave_detection detection{};
    const amb_wave_signal signal = wave_signal();
    ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
    ASSERT_GE(detection.components, 2);
    amb_wave_component first{}, second{};
    amb_wave_component_at(wave.handle, 0, &first);
    amb_wave_component_at(wave.handle, 1, &second);
    EXPECT_EQ(first.blocks, 16);  // the larger distractor ranks first: only a second episode can tell
    EXPECT_EQ(second.blocks, 9);
    EXPECT_EQ(second.box.x, 16);
}

// Eq. 4.5 computed directly, in double, from its definition, for one delay.
double reference_ncc(const std::vector<double> &x, const std::vector<double> &y) {
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
    double cov = 0, vx = 0, vy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        cov += (x[i] - mx) * (y[i] - my);
        vx += (x[i] - mx) * (x[i] - mx);
        vy += (y[i] - my) * (y[i] - my);
    }
    return cov / std::sqrt(vx * vy);
}

TEST(WaveDetector, TheCorrelationCurveIsEquation4_5AgainstEachDelayedSine) {
    WaveInMemory wave(wave_config());
    Scene scene;
    scene.hand = rectangle(4, 3, 2, 2);
    record(wave.handle, scene, 3);
    const int block = scene.hand[0];
    const amb_wave_signal signal = wave_signal();
    std::vector<float> curve_x(kDelays), curve_y(kDelays);
    ASSERT_EQ(amb_wave_ncc_curve(wave.handle, &signal, block, curve_x.data(), curve_y.data()), AMB_OK);

    // The recorded series, rebuilt from the same seed.
    std::mt19937 random(3);
    std::normal_distribution<double> noise(0.0, scene.noise_px);
    std::vector<double> series_x, times;
    for (int i = 0; i < kFrames; ++i) {
        const double t = i / kRate;
        double value = 0;
        for (int b = 0; b < kBlocksX * kBlocksY; ++b) {
            const double nx = noise(random);
            noise(random);
            if (b == block) value = float(float(nx) + float(wave_velocity(t, 1.0, 0.5, 3.0, 1.5, 0.1)));
        }
        series_x.push_back(value);
        times.push_back(t);
    }
    double best = -2;
    for (int k = 0; k < kDelays; ++k) {
        std::vector<double> delayed;
        for (double t : times) {
            const double s = t - 0.5;
            delayed.push_back(s >= 0 && s <= 3.0 ? std::sin(2 * M_PI * (s - k / (1.0 * kDelays))) : 0.0);
        }
        const double expected = reference_ncc(delayed, series_x);
        EXPECT_NEAR(curve_x[k], expected, 1e-4) << "delay " << k;
        best = std::max(best, expected);
    }
    amb_wave_detection detection{};
    ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
    EXPECT_NEAR(amb_wave_ncc_x(wave.handle)[block], best, 1e-4);
    // x: 1.5 px amplitude for 3 of 5 s over 0.3 px noise, rho ~ sqrt(0.675 / (0.675 + 0.09)) ~ 0.94, less the lag.
    EXPECT_GT(best, 0.85);
    // The velocity is a cosine: the best match is the sine delayed by about a quarter period minus the lag.
    const int delay = amb_wave_best_delay_x(wave.handle)[block];
    EXPECT_NEAR(delay, kDelays * (0.75 + 0.1), 1.5);
}

// The running mean of a series over 2 half + 1 frames, fewer at its ends, computed directly.
std::vector<double> reference_running_mean(const std::vector<double> &series, int half) {
    std::vector<double> out;
    for (int i = 0; i < int(series.size()); ++i) {
        double sum = 0;
        int count = 0;
        for (int k = std::max(0, i - half); k <= std::min(int(series.size()) - 1, i + half); ++k) sum += series[k], ++count;
        out.push_back(sum / count);
    }
    return out;
}

TEST(WaveDetector, ARunningMeanLiftsAWeakWaveOutOfMatchingNoise) {
    // One block waves with 0.4 px against matching noise of 0.5 px per frame: rho ~ sqrt(0.048 / 0.298)
    // ~ 0.4 as measured; the mean over 5 frames keeps 95% of the 1 Hz wave and a fifth of the noise's
    // power, rho ~ sqrt(0.043 / 0.093) ~ 0.68.
    std::mt19937 random(6);
    std::normal_distribution<double> noise(0.0, 0.5);
    // The motions on the detector's grid of 1/256 px, so that it keeps them exactly as the reference sees them.
    const auto on_grid = [](double px) { return std::round(px * 256.0) / 256.0; };
    std::vector<double> series_x, series_y, times;
    for (int i = 0; i < kFrames; ++i) {
        const double t = i / kRate, v = wave_velocity(t, 1.0, 0.5, 3.0, 0.4, 0.0);
        series_x.push_back(on_grid(v + noise(random)));
        series_y.push_back(on_grid(-v + noise(random)));
        times.push_back(t);
    }
    const amb_wave_signal signal = wave_signal();
    float raw[2] = {0, 0}, smoothed[2] = {0, 0};
    for (int smoothing : {0, 5}) {
        amb_wave_config config = wave_config();
        config.smoothing_frames = smoothing;
        WaveInMemory wave(config);
        ASSERT_EQ(wave.status, AMB_OK);
        std::vector<amb_block_motion> motions(kBlocksX * kBlocksY, amb_block_motion{0, 0, 0, 0, 0});
        for (int i = 0; i < kFrames; ++i) {
            motions[0].dx = float(series_x[i]);
            motions[0].dy = float(series_y[i]);
            ASSERT_EQ(amb_wave_add_motion(wave.handle, motions.data(), int(motions.size()), times[i]), AMB_OK);
        }
        amb_wave_detection detection{};
        ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
        float *out = smoothing ? smoothed : raw;
        out[0] = amb_wave_ncc_x(wave.handle)[0];
        out[1] = amb_wave_ncc_y(wave.handle)[0];
        // The curve against delay is Eq. 4.5 on the running mean, computed here from its definition.
        std::vector<float> curve_x(kDelays), curve_y(kDelays);
        ASSERT_EQ(amb_wave_ncc_curve(wave.handle, &signal, 0, curve_x.data(), curve_y.data()), AMB_OK);
        const std::vector<double> mean_x = reference_running_mean(series_x, smoothing / 2);
        for (int k = 0; k < kDelays; ++k) {
            std::vector<double> delayed;
            for (double t : times) {
                const double s = t - 0.5;
                delayed.push_back(s >= 0 && s <= 3.0 ? std::sin(2 * M_PI * (s - k / (1.0 * kDelays))) : 0.0);
            }
            EXPECT_NEAR(curve_x[k], reference_ncc(delayed, mean_x), 1e-4) << "smoothing " << smoothing << " delay " << k;
        }
    }
    for (int c = 0; c < 2; ++c) {
        EXPECT_LT(raw[c], 0.52) << "component " << c << ": the noise alone defeats lambda_hand";
        EXPECT_GT(smoothed[c], 0.6) << "component " << c;
    }
    amb_wave_config bad = wave_config();
    bad.smoothing_frames = 4;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_wave_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("smoothing_frames 4"), std::string::npos);
    bad.smoothing_frames = 33;
    EXPECT_EQ(amb_wave_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
}

TEST(WaveDetector, StillBlocksCorrelateZeroAndTheEpisodeHasAFixedCapacity) {
    WaveInMemory wave(wave_config(5));
    std::vector<amb_block_motion> still(kBlocksX * kBlocksY, amb_block_motion{0, 0, 0, 0, 0});
    amb_wave_detection detection{};
    const amb_wave_signal signal = {1.0, 0.0, 1.0, 4};
    for (int i = 0; i < 2; ++i) ASSERT_EQ(amb_wave_add_motion(wave.handle, still.data(), int(still.size()), i), AMB_OK);
    EXPECT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_E_STATE);
    for (int i = 2; i < 5; ++i) ASSERT_EQ(amb_wave_add_motion(wave.handle, still.data(), int(still.size()), i / 30.0), AMB_OK);
    EXPECT_EQ(amb_wave_add_motion(wave.handle, still.data(), int(still.size()), 1.0), AMB_E_CAPACITY);
    EXPECT_NE(std::string(amb_wave_last_error(wave.handle)).find("max_frames 5"), std::string::npos);
    EXPECT_EQ(amb_wave_frames(wave.handle), 5);
    ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
    EXPECT_EQ(detection.matched_blocks, 0);
    EXPECT_EQ(detection.components, 0);
    EXPECT_EQ(amb_wave_ncc_x(wave.handle)[0], 0.0f);
    amb_wave_component none{};
    EXPECT_EQ(amb_wave_component_at(wave.handle, 0, &none), AMB_E_INVALID_ARGUMENT);
    amb_wave_begin(wave.handle);
    EXPECT_EQ(amb_wave_frames(wave.handle), 0);
}

TEST(WaveDetector, RefusesBadSignalsAndInputsWithReasons) {
    WaveInMemory wave(wave_config());
    Scene scene;
    record(wave.handle, scene, 4);
    amb_wave_detection detection{};
    amb_wave_signal bad = wave_signal();
    bad.frequency_hz = 0;
    EXPECT_EQ(amb_wave_detect(wave.handle, &bad, &detection), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_wave_last_error(wave.handle)).find("frequency_hz"), std::string::npos);
    bad = wave_signal();
    bad.delays = 65;
    EXPECT_EQ(amb_wave_detect(wave.handle, &bad, &detection), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_wave_last_error(wave.handle)).find("max_delays 64"), std::string::npos);
    std::vector<amb_block_motion> too_few(3);
    WaveInMemory empty(wave_config());
    EXPECT_EQ(amb_wave_add_motion(empty.handle, too_few.data(), 3, 0.0), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_wave_last_error(empty.handle)).find("300 blocks"), std::string::npos);
    // A motion is stored to 1/256 px in int16: one beyond 127.99 px, or not finite, is refused whole.
    for (const float beyond : {128.0f, -128.0f, std::numeric_limits<float>::quiet_NaN()}) {
        std::vector<amb_block_motion> motions(300);
        motions[7].dy = beyond;
        EXPECT_EQ(amb_wave_add_motion(empty.handle, motions.data(), 300, 0.0), AMB_E_INVALID_ARGUMENT);
        EXPECT_NE(std::string(amb_wave_last_error(empty.handle)).find("block 7"), std::string::npos);
        EXPECT_EQ(amb_wave_frames(empty.handle), 0);
    }
    amb_wave_config config = wave_config();
    config.lambda_hand = 1.5;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_wave_check_config(&config, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("lambda_hand"), std::string::npos);
}

TEST(WaveDetector, DetectionDoesNotAllocate) {
    WaveInMemory wave(wave_config());
    Scene scene;
    scene.hand = rectangle(4, 3, 4, 3);
    record(wave.handle, scene, 5);
    amb_wave_detection detection{};
    const amb_wave_signal signal = wave_signal();
    amb::test::CountAllocations scope;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(amb_wave_detect(wave.handle, &signal, &detection), AMB_OK);
    EXPECT_EQ(scope.count(), 0u);
}

// ---- connected sets ----

struct Labelled {
    std::vector<std::int32_t> labels;
    std::vector<amb::flow::BlockSet> sets;
};

Labelled label(const std::vector<std::string> &rows) {
    const int width = int(rows[0].size()), height = int(rows.size());
    std::vector<std::uint8_t> marked;
    std::vector<float> scores;
    for (const auto &row : rows)
        for (char c : row) marked.push_back(c != '.'), scores.push_back(c == '#' ? 1.0f : 0.5f);
    Labelled out{std::vector<std::int32_t>(width * height), std::vector<amb::flow::BlockSet>(width * height)};
    std::vector<std::int32_t> scratch(width * height);
    const int n = amb::flow::label_connected_blocks(marked.data(), scores.data(), width, height, out.labels.data(),
                                                    scratch.data(), out.sets.data());
    out.sets.resize(n);
    return out;
}

TEST(ConnectedBlocks, DiagonalNeighboursJoinAndTheLargestSetRanksFirst) {
    const Labelled l = label({"#.....",
                              ".#..##",
                              "..#.##",
                              "......",
                              "#....."});
    ASSERT_EQ(l.sets.size(), 3u);
    EXPECT_EQ(l.sets[0].blocks, 4);  // the 2x2 square
    EXPECT_EQ(l.sets[0].min_x, 4);
    EXPECT_EQ(l.sets[0].max_y, 2);
    EXPECT_EQ(l.sets[1].blocks, 3);  // the diagonal, connected through corners
    EXPECT_EQ(l.sets[1].min_x, 0);
    EXPECT_EQ(l.sets[1].max_x, 2);
    EXPECT_EQ(l.sets[2].blocks, 1);
    EXPECT_EQ(l.labels[1 * 6 + 4], 1);
    EXPECT_EQ(l.labels[0], 2);
    EXPECT_EQ(l.labels[4 * 6], 3);
    EXPECT_EQ(l.labels[3 * 6], 0);
    EXPECT_DOUBLE_EQ(l.sets[0].score_sum, 4.0);
}

TEST(ConnectedBlocks, EqualSizesKeepTheOrderOfTheirFirstBlock) {
    const Labelled l = label({"...++",
                              "##...",
                              "....."});
    ASSERT_EQ(l.sets.size(), 2u);
    EXPECT_EQ(l.sets[0].first_block, 3);
    EXPECT_EQ(l.sets[1].first_block, 5);
    EXPECT_DOUBLE_EQ(l.sets[0].score_sum, 1.0);
    EXPECT_EQ(label({"....."}).sets.size(), 0u);
}

}  // namespace
