// One hinge test end to end (Sec. 6.4.4.2-6.4.4.4) over drawn frames of a flap being bent: the right hinge
// is confirmed, a hinge 1.2 cm off is moved back by Eq. 6.15, and an effort far over the baseline says
// there is no hinge at all.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "box_components.hpp"
#include "hinge_exploration.hpp"
#include "hinge_refinement.hpp"

namespace {

using namespace amb;
using namespace amb::test;

struct BendSequence {
    Eigen::Isometry3d pose = viewing_pose();
    std::vector<double> angles;
    std::vector<SyntheticFrame> frames;
    BendSequence() {
        for (int t = 0; t < 12; ++t) {
            angles.push_back(t * 2.5 * M_PI / 180.0);
            frames.push_back(draw_flap_box(kinect_colour_camera(), pose, angles.back(), 7 + t));
        }
    }
};

struct Rig {
    Model model = make_flap_model();
    Tracker tracker = make_tracker();
    BendSequence bend;
    FlapBox box = flap_box();
    Rig() {
        const amb_box_frame f = bend.frames[0].view();
        const amb_box_state flat = state_of(bend.pose, 0.0);
        amb_box_tracker_learn_colour(tracker, model, &f, &flat);
    }
    std::unique_ptr<host::HingeExploration> exploration(double zeta_v, bool always_refine = false, int record_every = 1) {
        host::ExplorationSettings s;
        s.zeta_v = zeta_v;
        s.always_refine = always_refine;
        s.record_every = record_every;
        s.planar.max_evaluations = 300;
        std::unique_ptr<host::HingeExploration> e;
        EXPECT_TRUE(host::HingeExploration::make(model, tracker, 640, 480, std::vector<double>(300, 1.0), s, e));
        return e;
    }
    // Runs the test motion with the hinge (first, second): a steady 1 N, or over_n newtons more from sample 40.
    host::HingeVerdict run(host::HingeExploration &e, int first, int second, double over_n) {
        EXPECT_TRUE(e.begin({}, {first, second}, state_of(bend.pose, 0.0)));
        bool stopped = false;
        for (std::size_t t = 0; t < bend.frames.size() && !stopped; ++t) {
            for (int i = 0; i < 10 && !stopped; ++i)
                stopped = e.on_force({1.0 + (t * 10 + i >= 40 ? over_n : 0.0), 0.0, 0.0});
            if (!stopped) {
                EXPECT_TRUE(e.on_frame(bend.frames[t].view()));
            }
        }
        host::HingeVerdict verdict;
        EXPECT_TRUE(e.finish(verdict));
        return verdict;
    }
};

double mean_of(const std::vector<double> &v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
}

TEST(HingeExploration, TheRightHingeIsConfirmedAndFitsBetterThanAMisplacedOne) {
    Rig rig;
    auto e = rig.exploration(0.45);
    const int j = rig.box.hinge[0], k = rig.box.hinge[1];
    const host::HingeVerdict right = rig.run(*e, j, k, 0.0);
    const host::HingeVerdict off = rig.run(*e, j + 3, k - 3, 0.0);
    EXPECT_EQ(right.kind, host::HingeVerdict::Kind::present);
    EXPECT_EQ(right.frames, 12);
    // The tracked flap follows the true angle with the right hinge.
    EXPECT_NEAR(right.states.back().hinge_angles_rad[0], rig.bend.angles.back(), 1.5 * M_PI / 180.0);
    std::printf("boxfit: right hinge mean %.4f lowest %.4f, misplaced mean %.4f lowest %.4f\n", mean_of(right.fits),
                right.lowest_fit, mean_of(off.fits), off.lowest_fit);
    EXPECT_GT(mean_of(right.fits), mean_of(off.fits));
}

TEST(HingeExploration, AMisplacedHingeIsMovedBackByEquation615) {
    Rig rig;
    const int j = rig.box.hinge[0], k = rig.box.hinge[1];
    auto e = rig.exploration(0.45, true);
    const host::HingeVerdict verdict = rig.run(*e, j + 3, k - 3, 0.0);
    EXPECT_EQ(verdict.kind, host::HingeVerdict::Kind::moved);
    EXPECT_LE(std::abs(verdict.first - j), 1);
    EXPECT_LE(std::abs(verdict.second - k), 1);
    EXPECT_GT(verdict.hinges_scored, 8);
    EXPECT_EQ(verdict.states.size(), 12u);
    EXPECT_EQ(verdict.state_frames, std::vector<int>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));
    std::printf("refined (%d, %d) -> (%d, %d), truth (%d, %d), %d hinges tracked\n", j + 3, k - 3, verdict.first,
                verdict.second, j, k, verdict.hinges_scored);
}

TEST(HingeExploration, ARefinedHingesStatesSayWhichFramesTheyAreOf) {
    // Eq. 6.15 over every 2nd frame: the states tracked again are of frames 0, 2, 4 ..., each following that
    // frame's true angle (paired with frames 0, 1, 2 ... they would lag by up to 14 degrees).
    Rig rig;
    const int j = rig.box.hinge[0], k = rig.box.hinge[1];
    auto e = rig.exploration(0.45, true, 2);
    const host::HingeVerdict verdict = rig.run(*e, j + 3, k - 3, 0.0);
    ASSERT_EQ(verdict.state_frames, std::vector<int>({0, 2, 4, 6, 8, 10}));
    ASSERT_EQ(verdict.states.size(), verdict.state_frames.size());
    for (std::size_t i = 0; i < verdict.states.size(); ++i)
        EXPECT_NEAR(verdict.states[i].hinge_angles_rad[0], rig.bend.angles[verdict.state_frames[i]], 1.5 * M_PI / 180.0)
            << "state " << i;
}

TEST(HingeExploration, AFitBelowZetaVSearchesAndKeepsTheRightHinge) {
    Rig rig;
    auto e = rig.exploration(1.01);  // every fit is below: the visual test always says misplaced
    const host::HingeVerdict verdict = rig.run(*e, rig.box.hinge[0], rig.box.hinge[1], 0.0);
    EXPECT_EQ(verdict.kind, host::HingeVerdict::Kind::present);
    EXPECT_EQ(verdict.first, rig.box.hinge[0]);
    EXPECT_EQ(verdict.second, rig.box.hinge[1]);
    EXPECT_GT(verdict.hinges_scored, 8);
}

TEST(HingeExploration, TooMuchEffortMeansNoHinge) {
    Rig rig;
    auto e = rig.exploration(0.45);
    const host::HingeVerdict verdict = rig.run(*e, rig.box.hinge[0], rig.box.hinge[1], 9.0);
    EXPECT_EQ(verdict.kind, host::HingeVerdict::Kind::absent);
    EXPECT_GT(verdict.worst_excess_n, 4.0);
    EXPECT_LT(verdict.frames, 12);  // the motion stopped early
}

}  // namespace
