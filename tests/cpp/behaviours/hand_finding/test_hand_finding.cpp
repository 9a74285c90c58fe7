// LocateHandWithWave and CentreHand (Sec. 4.2.1-4.2.2, Algorithm 1) over a small image world: the hand is
// found by its wave, a distractor at the wave's frequency is resolved by a second episode or reported as
// ambiguous, and centring reaches the image centre without a command ever leaving the joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "centre_hand.hpp"
#include "centring_step.hpp"
#include "locate_hand_with_wave.hpp"
#include "planar_hand_world.hpp"

namespace {

using amb::host::HandLocation;
using amb::host::HandLocationOutcome;
using amb::test::PlanarHandWorld;

amb::host::LocateHandConfig locate_config(PlanarHandWorld &world) {
    amb::host::LocateHandConfig c;
    c.episode.camera = world.intrinsics();
    c.episode.camera_rate_hz = amb::test::kRate;
    for (const auto &joint : world.joints()) {
        c.episode.limits.push_back(joint.limits);
        c.episode.max_speeds_rad_s.push_back(joint.max_speed_rad_s);
    }
    c.wave.joint = amb::test::kWrist;
    c.wave.amplitude_rad = 0.1;
    c.wave.frequency_hz = 1.0;
    c.second_frequency_hz = 0.7;
    c.second_amplitude_rad = 0.14;
    return c;
}

double iou(const amb_pixel_box &found, const std::array<double, 4> &truth) {
    const double x0 = std::max<double>(found.x, truth[0]), y0 = std::max<double>(found.y, truth[1]);
    const double x1 = std::min<double>(found.x + found.width, truth[0] + truth[2]);
    const double y1 = std::min<double>(found.y + found.height, truth[1] + truth[3]);
    const double inter = std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0);
    return inter / (double(found.width) * found.height + truth[2] * truth[3] - inter);
}

HandLocation locate(PlanarHandWorld &world) {
    std::unique_ptr<amb::host::LocateHandWithWave> locator;
    EXPECT_TRUE(amb::host::LocateHandWithWave::create(locate_config(world), locator).is_ok());
    HandLocation location;
    const amb::host::Status status = locator->locate(world, world, location);
    EXPECT_TRUE(status.is_ok()) << status.message();
    return location;
}

TEST(LocateHandWithWave, FindsTheHandInOneEpisode) {
    PlanarHandWorld world;
    const HandLocation location = locate(world);
    ASSERT_EQ(location.outcome, HandLocationOutcome::found) << location.reason;
    EXPECT_EQ(location.episodes.size(), 1u);
    EXPECT_GE(iou(location.box, world.hand_box()), 0.5);
    EXPECT_NEAR(location.x, world.hand_centre()[0], 8.0);
    EXPECT_NEAR(location.y, world.hand_centre()[1], 8.0);
    EXPECT_EQ(world.position()[amb::test::kWrist], 0.0) << "the wrist returns to where it was";
    EXPECT_EQ(world.refused_commands(), 0);
}

TEST(LocateHandWithWave, ADistractorAtOtherFrequenciesIsIgnored) {
    PlanarHandWorld world;
    world.distractor = [](const PlanarHandWorld &w) {
        return std::array<double, 2>{230 + 8 * std::sin(2 * M_PI * 0.37 * w.time()),
                                     150 + 6 * std::sin(2 * M_PI * 1.61 * w.time())};
    };
    const HandLocation location = locate(world);
    ASSERT_EQ(location.outcome, HandLocationOutcome::found) << location.reason;
    EXPECT_GE(iou(location.box, world.hand_box()), 0.5);
}

TEST(LocateHandWithWave, ADistractorAtTheWaveFrequencyIsResolvedByASecondEpisode) {
    PlanarHandWorld world;
    // A larger object that moves at exactly 1 Hz, the first wave's frequency, all the time.
    world.distractor = [](const PlanarHandWorld &w) {
        const double s = std::sin(2 * M_PI * 1.0 * w.time() + 0.4);
        return std::array<double, 2>{230 + 7 * s, 160 - 5 * s};
    };
    const HandLocation location = locate(world);
    ASSERT_EQ(location.episodes.size(), 2u) << "the first episode must see two comparable sets";
    ASSERT_EQ(location.outcome, HandLocationOutcome::found) << location.reason;
    EXPECT_GE(iou(location.box, world.hand_box()), 0.5);
}

TEST(LocateHandWithWave, AnObjectThatMovesWithTheWristAtEveryFrequencyIsAmbiguousNotAGuess) {
    PlanarHandWorld world;
    // Something that copies the wrist's motion (a second hand on the same wrist): no wave can tell them apart.
    world.distractor = [](const PlanarHandWorld &w) {
        const double wrist = w.position()[amb::test::kWrist];
        return std::array<double, 2>{230 - 60 * wrist, 160 + 45 * wrist};
    };
    const HandLocation location = locate(world);
    EXPECT_EQ(location.episodes.size(), 2u);
    EXPECT_EQ(location.outcome, HandLocationOutcome::ambiguous) << location.reason;
}

// ---- the decision alone ----

amb::host::WaveEpisodeResult episode_with(const std::vector<std::vector<int>> &sets) {
    amb::host::WaveEpisodeResult e;
    e.blocks_x = 10;
    e.blocks_y = 10;
    e.labels.assign(100, 0);
    for (std::size_t k = 0; k < sets.size(); ++k) {
        amb_wave_component c{};
        c.blocks = int(sets[k].size());
        const int first = sets[k][0];
        c.box = {first % 10 * 8, first / 10 * 8, 8, 8};
        e.components.push_back(c);
        for (int b : sets[k]) e.labels[b] = int(k) + 1;
    }
    return e;
}

TEST(DecideHand, SmallSetsAreNoiseAndComparableSetsAreRivals) {
    PlanarHandWorld world;
    const auto config = locate_config(world);
    const auto lone = episode_with({{11, 12, 13, 21, 22, 23}, {88, 89}});
    EXPECT_TRUE(amb::host::first_episode_conclusive(config, lone));
    EXPECT_EQ(amb::host::decide_hand(config, lone, nullptr).outcome, HandLocationOutcome::found);
    const auto rivals = episode_with({{11, 12, 13, 21, 22, 23, 31}, {66, 67, 68, 76, 77}});
    EXPECT_FALSE(amb::host::first_episode_conclusive(config, rivals));
    EXPECT_EQ(amb::host::decide_hand(config, rivals, nullptr).outcome, HandLocationOutcome::ambiguous);
    EXPECT_FALSE(amb::host::first_episode_conclusive(config, episode_with({})));
}

TEST(DecideHand, PiecesOfOneObjectCloseTogetherAreOneGroupWithTheirUnitedBox) {
    PlanarHandWorld world;
    const auto config = locate_config(world);  // merge_gap_px 16: two blocks
    // Fingers and a thumb around a palm that did not move: three sets two blocks apart or closer.
    auto pieces = episode_with({{13, 14, 15, 23, 24}, {41, 51, 61}, {46, 47, 56}});
    pieces.components[0].box = {24, 8, 24, 16};
    pieces.components[1].box = {8, 32, 8, 24};
    pieces.components[2].box = {48, 32, 16, 16};
    EXPECT_TRUE(amb::host::first_episode_conclusive(config, pieces));
    const HandLocation location = amb::host::decide_hand(config, pieces, nullptr);
    ASSERT_EQ(location.outcome, HandLocationOutcome::found) << location.reason;
    EXPECT_EQ(location.blocks, 11);
    EXPECT_EQ(location.box.x, 8);
    EXPECT_EQ(location.box.y, 8);
    EXPECT_EQ(location.box.width, 56);
    EXPECT_EQ(location.box.height, 48);
    EXPECT_EQ(location.block_mask[51], 1);
}

TEST(DecideHand, TheSecondEpisodeKeepsOnlyTheSetThatMovedAtBothFrequencies) {
    PlanarHandWorld world;
    const auto config = locate_config(world);
    const auto first = episode_with({{66, 67, 68, 76, 77, 78, 86}, {11, 12, 13, 21, 22}});  // distractor largest
    // A larger new object at the second frequency elsewhere, and the hand again, one block lower.
    const auto second = episode_with({{5, 6, 7, 15, 16, 17}, {21, 22, 23, 31, 32}});
    const HandLocation location = amb::host::decide_hand(config, first, &second);
    ASSERT_EQ(location.outcome, HandLocationOutcome::found) << location.reason;
    EXPECT_EQ(location.blocks, 5);
    EXPECT_EQ(location.box.y, 16);
    const auto neither = episode_with({{8, 9, 18, 19, 28, 29}});  // far from both sets of the first
    EXPECT_EQ(amb::host::decide_hand(config, first, &neither).outcome, HandLocationOutcome::not_found);
}

// ---- Eq. 4.7 within the limits ----

TEST(CentringStep, SolvesEquation4_7ExactlyWhenNoLimitIsNear) {
    amb::host::CentringStepInput in;
    in.jacobian = {200, 0, 50, -30, /* v */ 20, 150, 40, 60};
    in.error_u = 30;
    in.error_v = -25;
    in.gain = 1.0;
    in.positions = {0, 0, 0, 0};
    in.limits.assign(4, {-1, 1});
    const auto out = amb::host::centring_step(in);
    EXPECT_FALSE(out.limited);
    double du = 0, dv = 0;
    for (int j = 0; j < 4; ++j) du += in.jacobian[j] * out.step_rad[j], dv += in.jacobian[4 + j] * out.step_rad[j];
    EXPECT_NEAR(du, 30, 1e-9);
    EXPECT_NEAR(dv, -25, 1e-9);
}

TEST(CentringStep, NeverLeavesTheLimitsAndStillUsesTheFreeJoints) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 2000; ++trial) {
        amb::host::CentringStepInput in;
        for (int i = 0; i < 8; ++i) in.jacobian.push_back(300 * u(random));
        in.error_u = 400 * u(random);
        in.error_v = 300 * u(random);
        in.gain = 0.5 + std::abs(u(random));
        for (int j = 0; j < 4; ++j) {
            const double lower = -0.2 - std::abs(u(random)), upper = 0.2 + std::abs(u(random));
            in.limits.push_back({lower, upper});
            in.positions.push_back(lower + (upper - lower) * (0.5 + 0.5 * u(random)));
        }
        in.max_step_rad = 0.3;
        const auto out = amb::host::centring_step(in);
        for (int j = 0; j < 4; ++j) {
            ASSERT_TRUE(in.limits[j].contains(out.target_rad[j])) << "trial " << trial << " joint " << j;
            ASSERT_NEAR(out.target_rad[j], in.positions[j] + out.step_rad[j], 1e-12);
            ASSERT_LE(std::abs(out.step_rad[j]), 0.3 + 1e-12);
        }
    }
    // One joint pinned at its limit: the others take over the whole error.
    amb::host::CentringStepInput in;
    in.jacobian = {200, 0, 100, 0, /* v */ 0, 150, 0, 100};
    in.error_u = 40;
    in.error_v = 30;
    in.positions = {1.0, 0, 0, 0};
    in.limits.assign(4, {-1, 1});
    const auto out = amb::host::centring_step(in);
    EXPECT_TRUE(out.limited);
    EXPECT_NEAR(out.step_rad[0], 0.0, 1e-12);
    double du = 0, dv = 0;
    for (int j = 0; j < 4; ++j) du += in.jacobian[j] * out.step_rad[j], dv += in.jacobian[4 + j] * out.step_rad[j];
    EXPECT_NEAR(du, 40, 1e-9);
    EXPECT_NEAR(dv, 30, 1e-9);
}

// ---- Algorithm 1 ----

amb::host::CentreHandConfig centre_config(PlanarHandWorld &world) {
    amb::host::CentreHandConfig c;
    c.locate = locate_config(world);
    c.jacobian.camera = world.intrinsics();
    c.jacobian.joints = {0, 1, 2, 3};
    c.jacobian.limits = c.locate.episode.limits;
    c.jacobian.max_speeds_rad_s = c.locate.episode.max_speeds_rad_s;
    c.jacobian.step_rad = 0.05;
    // The hand's box is made of whole blocks, so its centre moves in steps of half a block (4 px): a
    // smaller epsilon_hand could be missed by the quantisation alone.
    c.epsilon_hand_px = 5.0;
    c.max_iterations = 3;
    return c;
}

TEST(CentreHand, BringsTheHandToTheCentreWithinThreeIterations) {
    PlanarHandWorld world;
    world.position() = {-0.35, 0.3, 0.1, -0.2, 0.0};  // the hand well off centre
    const double start = std::hypot(world.hand_centre()[0] - 159.5, world.hand_centre()[1] - 119.5);
    ASSERT_GT(start, 60.0);
    std::unique_ptr<amb::host::CentreHand> centre;
    ASSERT_TRUE(amb::host::CentreHand::create(centre_config(world), centre).is_ok());
    amb::host::CentringResult result;
    const amb::host::Status status = centre->run(world, world, result);
    ASSERT_TRUE(status.is_ok()) << status.message();
    EXPECT_TRUE(result.centred) << result.reason;
    EXPECT_LE(result.iterations.size(), 3u);
    EXPECT_LT(std::hypot(world.hand_centre()[0] - 159.5, world.hand_centre()[1] - 119.5), 10.0);
    EXPECT_EQ(world.refused_commands(), 0);
}

// The Jacobian's columns against the world's own derivative of the hand's corner at the links' angles:
// the measured column's part along the true one, the farthest from 1 of the four.
double worst_column_ratio(const amb::host::ImageJacobian &measured, const std::array<double, amb::test::kJoints> &links) {
    double worst = 1.0;
    for (std::size_t j = 0; j < 4; ++j) {
        auto ahead = links, behind = links;
        ahead[j] += 1e-6, behind[j] -= 1e-6;
        const auto a = PlanarHandWorld::hand_corner(ahead), b = PlanarHandWorld::hand_corner(behind);
        const double du = (a[0] - b[0]) / 2e-6, dv = (a[1] - b[1]) / 2e-6;
        const double along = (measured.columns[j] * du + measured.columns[4 + j] * dv) / (du * du + dv * dv);
        if (std::abs(along - 1.0) > std::abs(worst - 1.0)) worst = along;
    }
    return worst;
}

TEST(CentreHand, TakesUpThePlayOfGearedJointsBeforeMeasuringAndStepping) {
    // Play of 0.03 rad against exploratory moves of 0.05: a column measured from a move that first crosses
    // the play comes out 40 % short. Taking up the play first measures each column within a few percent
    // and brings the hand to the centre within three iterations.
    for (const double take_up : {0.0, 0.04}) {
        PlanarHandWorld world;
        world.play_rad = 0.03;
        world.position() = {-0.35, 0.3, 0.1, -0.2, 0.0};
        // Each arm joint's link at the upper end of its play: the first exploratory move (upwards) crosses it.
        amb::host::CentreHandConfig config = centre_config(world);
        for (std::size_t j = 0; j < 4; ++j) {
            std::vector<double> targets(world.position().begin(), world.position().end());
            for (const double move : {0.05, -0.05}) {  // up, then down to where it was
                targets[j] += move;
                ASSERT_TRUE(world.command_positions(targets.data(), config.jacobian.max_speeds_rad_s.data()).is_ok());
                ASSERT_TRUE(world.wait_until_settled(5.0).is_ok());
            }
        }
        const auto start_links = world.links();
        config.jacobian.take_up_rad = take_up;
        std::unique_ptr<amb::host::CentreHand> centre;
        ASSERT_TRUE(amb::host::CentreHand::create(config, centre).is_ok());
        amb::host::CentringResult result;
        const amb::host::Status status = centre->run(world, world, result);
        ASSERT_TRUE(status.is_ok()) << status.message();
        ASSERT_FALSE(result.iterations.empty());
        const double ratio = worst_column_ratio(result.iterations.front().jacobian, start_links);
        const double error = std::hypot(world.hand_centre()[0] - 159.5, world.hand_centre()[1] - 119.5);
        if (take_up == 0.0) {
            EXPECT_LT(ratio, 0.75) << "without taking up the play a column should come out short";
        } else {
            EXPECT_NEAR(ratio, 1.0, 0.1);
            EXPECT_TRUE(result.centred) << result.reason;
            EXPECT_LE(result.iterations.size(), 3u);
            EXPECT_LT(error, 10.0);
        }
        EXPECT_EQ(world.refused_commands(), 0);
    }
}

TEST(CentreHand, StaysWithinTightLimitsWhereTheCentreIsOutOfReach) {
    PlanarHandWorld world;
    // Joint limits so tight around the start that the centre cannot be reached: every command must still
    // stay inside them, and the loop must end without centring.
    for (std::size_t j = 0; j < 4; ++j) world.joints()[j].limits = {-0.45, -0.25};
    world.position() = {-0.35, -0.35, -0.35, -0.35, 0.0};
    std::unique_ptr<amb::host::CentreHand> centre;
    ASSERT_TRUE(amb::host::CentreHand::create(centre_config(world), centre).is_ok());
    amb::host::CentringResult result;
    const amb::host::Status status = centre->run(world, world, result);
    ASSERT_TRUE(status.is_ok()) << status.message();
    EXPECT_FALSE(result.centred);
    EXPECT_EQ(world.refused_commands(), 0);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_TRUE(world.joints()[j].limits.contains(world.position()[j]));
    ASSERT_FALSE(result.iterations.empty());
    EXPECT_TRUE(result.iterations.back().step.limited);
}

}  // namespace
