// The surfel model (Sec. 4.2.3.2): Eq. 4.8 radii, the d_max merge rules, colour and radius updates, the
// confirmation window, removal of what stayed behind, capacity, noise averaging, no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "component_memory.hpp"
#include "synthetic_depth.hpp"

namespace {

using namespace amb::test;

const double kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

std::vector<uint16_t> wall(uint16_t depth_mm, int u_min = 0, int u_max = 639) {
    std::vector<uint16_t> depth(640 * 480, 0);
    for (int v = 100; v < 380; ++v)
        for (int u = u_min; u <= u_max; ++u) depth[v * 640 + u] = depth_mm;
    return depth;
}

struct Fusion {
    explicit Fusion(const amb_surfel_model_config &config = hand_surfel_config(400000)) : model(make_surfel_model(config)) {}
    int frame(const std::vector<uint16_t> &depth) {
        const amb_depth_image view{depth.data(), 640, 480, 640};
        return amb_cloud_from_depth(cloud, &view);
    }
    int start(const std::vector<uint16_t> &depth, amb_surfel_merge_stats *stats = nullptr) {
        EXPECT_EQ(frame(depth), AMB_OK);
        return amb_surfel_model_start(model, cloud, kIdentity, stats);
    }
    int merge(const std::vector<uint16_t> &depth, amb_surfel_merge_stats *stats = nullptr) {
        EXPECT_EQ(frame(depth), AMB_OK);
        return amb_surfel_model_merge(model, cloud, kIdentity, stats);
    }
    float z(int i) const { return amb_surfel_model_positions(model)[3 * i + 2]; }
    Component<amb_cloud> cloud = make_cloud();
    Component<amb_surfel_model> model;
};

TEST(SurfelModel, StartMakesOneSurfelPerPointWithTheRadiusOfEquation48) {
    Fusion f;
    ASSERT_EQ(f.model.status, AMB_OK);
    amb_surfel_merge_stats stats;
    ASSERT_EQ(f.start(wall(1000), &stats), AMB_OK);
    const int32_t n = amb_cloud_size(f.cloud);
    ASSERT_GT(n, 100000);
    EXPECT_EQ(amb_surfel_model_count(f.model), n);
    EXPECT_EQ(stats.added, n);
    // Eq. 4.8 for a wall facing the camera at 1 m: r = z / (sqrt(2) f).
    const float frontal = static_cast<float>(1.0 / (std::sqrt(2.0) * 525.0));
    for (int32_t i = 0; i < n; ++i) {
        ASSERT_NEAR(amb_surfel_model_radii(f.model)[i], frontal, 1e-7f);
        ASSERT_EQ(amb_surfel_model_confirmations(f.model)[i], 1);
        ASSERT_EQ(amb_surfel_model_positions(f.model)[3 * i + 2], amb_cloud_points(f.cloud)[3 * i + 2]);
    }
    // A wall turned 60 degrees away: twice the radius at the same depth (n . n_image = 1/2).
    Scene tilted;
    tilted.add(Plane{Eigen::Vector3d(std::sin(M_PI / 3), 0, -std::cos(M_PI / 3)), -std::cos(M_PI / 3) * 1.0});
    const Rendering r = tilted.render(kinect_camera(), Eigen::Isometry3d::Identity());
    const amb_depth_image depth = r.depth_view();
    ASSERT_EQ(amb_cloud_from_depth(f.cloud, &depth), AMB_OK);
    ASSERT_EQ(amb_surfel_model_start(f.model, f.cloud, kIdentity, nullptr), AMB_OK);
    // Each radius through its own estimated normal (a few degrees off after millimetre rounding), and their
    // mean, to 5% and 1%.
    int32_t near_centre = 0;
    double ratio_sum = 0;
    for (int32_t i = 0; i < amb_surfel_model_count(f.model); ++i) {
        const float *p = amb_surfel_model_positions(f.model) + 3 * i;
        if (std::abs(p[0]) > 0.02f || std::abs(p[1]) > 0.02f) continue;
        const double ratio = amb_surfel_model_radii(f.model)[i] / (2.0 * p[2] / (std::sqrt(2.0) * 525.0));
        EXPECT_NEAR(ratio, 1.0, 0.05);
        ratio_sum += ratio;
        ++near_centre;
    }
    ASSERT_GT(near_centre, 200);
    EXPECT_NEAR(ratio_sum / near_centre, 1.0, 0.01);
}

TEST(SurfelModel, MergeAveragesNearPointsReplacesSurfelsFarInFrontAndIgnoresOccluders) {
    Fusion f;
    ASSERT_EQ(f.start(wall(1000)), AMB_OK);
    const int32_t n = amb_surfel_model_count(f.model);
    amb_surfel_merge_stats stats;
    // 5 mm behind: |d| < d_max, the same surface seen again. The running average is halfway.
    ASSERT_EQ(f.merge(wall(1005), &stats), AMB_OK);
    EXPECT_EQ(stats.averaged, n);
    EXPECT_EQ(stats.added + stats.replaced + stats.ignored + stats.removed, 0);
    EXPECT_NEAR(f.z(0), 1.0025f, 1e-6f);
    EXPECT_EQ(amb_surfel_model_confirmations(f.model)[0], 2);
    // A third view at 1.008 m: the average of three.
    ASSERT_EQ(f.merge(wall(1008), &stats), AMB_OK);
    EXPECT_NEAR(f.z(0), (1.000f + 1.005f + 1.008f) / 3.0f, 1e-6f);
    // 3 cm behind the surfels: they were wrong, and are replaced by the points.
    ASSERT_EQ(f.merge(wall(1035), &stats), AMB_OK);
    EXPECT_EQ(stats.replaced, n);
    EXPECT_NEAR(f.z(0), 1.035f, 1e-6f);
    EXPECT_EQ(amb_surfel_model_confirmations(f.model)[0], 1);
    // 2.5 cm in front of them: an occluder, perhaps; nothing changes.
    ASSERT_EQ(f.merge(wall(1010), &stats), AMB_OK);
    EXPECT_EQ(stats.ignored, n);
    EXPECT_NEAR(f.z(0), 1.035f, 1e-6f);
    EXPECT_EQ(amb_surfel_model_count(f.model), n);
    // Points where no surfel lands become new surfels.
    const std::vector<uint16_t> wider = [] {
        std::vector<uint16_t> d = wall(1035, 0, 319);
        for (int v = 0; v < 100; ++v)
            for (int u = 0; u < 320; ++u) d[v * 640 + u] = 1035;
        return d;
    }();
    ASSERT_EQ(f.merge(wider, &stats), AMB_OK);
    EXPECT_GT(stats.added, 20000);
    EXPECT_EQ(amb_surfel_model_count(f.model), n + stats.added);
}

TEST(SurfelModel, APointTurnedFromItsSurfelBeyondTheNormalAngleIsANewSurfel) {
    // A wall face on at 1 m, then a plane through (0, 0, 1 m) turned 30 degrees about the vertical: in a
    // band about the middle column its points lie within d_max of the wall's surfels.
    Scene turned;
    const double a = 30 * M_PI / 180;
    turned.add(Plane{Eigen::Vector3d(std::sin(a), 0, -std::cos(a)), -std::cos(a) * 1.0});
    const Rendering r = turned.render(kinect_camera(), Eigen::Isometry3d::Identity());
    const std::vector<uint16_t> slanted(r.depth_mm.begin(), r.depth_mm.end());
    int32_t wall_surfels = 0;
    auto merged = [&](double max_normal_angle_deg, amb_surfel_merge_stats &stats) {
        amb_surfel_model_config c = hand_surfel_config(800000);
        c.max_normal_angle_rad = max_normal_angle_deg * M_PI / 180;
        auto f = std::make_unique<Fusion>(c);
        EXPECT_EQ(f->start(wall(1000)), AMB_OK);
        wall_surfels = amb_surfel_model_count(f->model);
        EXPECT_EQ(f->merge(slanted, &stats), AMB_OK);
        return f;
    };
    // How many of the wall's surfels the merge turned from facing the camera.
    auto turned_walls = [&](const Fusion &f) {
        int32_t turned_surfels = 0;
        for (int32_t i = 0; i < wall_surfels; ++i) turned_surfels += amb_surfel_model_normals(f.model)[3 * i + 2] > -0.999f;
        return turned_surfels;
    };
    amb_surfel_merge_stats thesis{}, checked{}, loose{};
    const auto averaged_in = merged(0.0, thesis);
    const auto kept_apart = merged(20.0, checked);
    merged(45.0, loose);
    ASSERT_GT(thesis.averaged, 1000) << "the band where the two surfaces meet";
    EXPECT_EQ(checked.averaged, 0) << "30 degrees apart: another surface";
    EXPECT_EQ(checked.added, thesis.added + thesis.averaged);
    EXPECT_EQ(loose.averaged, thesis.averaged) << "within 45 degrees: the same surface seen again";
    // Where the turned plane lies far behind, the wall's surfels are replaced either way; in the band, the
    // thesis averages the turned points into them, and kept apart they keep their normal.
    EXPECT_EQ(turned_walls(*averaged_in), thesis.replaced + thesis.averaged);
    EXPECT_EQ(turned_walls(*kept_apart), checked.replaced);
    amb_surfel_model_config bad = hand_surfel_config(10);
    bad.max_normal_angle_rad = -0.1;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_surfel_model_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_normal_angle_rad"), std::string::npos);
}

TEST(SurfelModel, AMoreDirectViewSetsTheColourAndAShallowerOneDoesNot) {
    // A flat card seen at 50 degrees, face on, then at 50 degrees again, in three colours.
    auto card = [](const Eigen::Vector3i &colour) {
        Scene s;
        s.add(OrientedBox{Eigen::Isometry3d::Identity(), {0.12, 0.12, 0.005}}, colour);
        return s;
    };
    const Eigen::Isometry3d slanted = pose({0, 1, 0}, 50 * M_PI / 180, {0, 0, 0.9}), facing = pose({0, 1, 0}, 0.0, {0, 0, 0.9});
    auto cloud = make_cloud();
    auto model = make_surfel_model(hand_surfel_config(400000));
    auto view = [&](const Eigen::Vector3i &colour, const Eigen::Isometry3d &T, bool first) {
        const Rendering r = card(colour).render(kinect_camera(), T);
        const amb_depth_image depth = r.depth_view();
        const amb_rgb_image rgb = r.rgb_view();
        EXPECT_EQ(amb_cloud_from_frame(cloud, &depth, &rgb, nullptr), AMB_OK);
        return first ? amb_surfel_model_start(model, cloud, RowMajor(T).m, nullptr)
                     : amb_surfel_model_merge(model, cloud, RowMajor(T).m, nullptr);
    };
    ASSERT_EQ(view({200, 0, 0}, slanted, true), AMB_OK);
    const int32_t first_count = amb_surfel_model_count(model);
    const std::vector<float> slanted_radii(amb_surfel_model_radii(model), amb_surfel_model_radii(model) + first_count);
    ASSERT_EQ(view({0, 200, 0}, facing, false), AMB_OK);
    ASSERT_EQ(view({0, 0, 200}, slanted, false), AMB_OK);
    int green = 0, observed = 0, smaller = 0;
    for (int32_t i = 0; i < first_count; ++i) {
        if (amb_surfel_model_confirmations(model)[i] < 3) continue;
        ++observed;
        const uint8_t *c = amb_surfel_model_colours(model) + 3 * i;
        green += c[0] == 0 && c[1] == 200 && c[2] == 0;
        smaller += amb_surfel_model_radii(model)[i] < 0.8f * slanted_radii[i];
    }
    ASSERT_GT(observed, 0.3 * first_count) << "the three views see the same surfels";
    EXPECT_EQ(green, observed) << "the face-on colour stays";
    EXPECT_EQ(smaller, observed) << "the face-on radius, cos 50 = 0.64 times the slanted one, stays";
}

TEST(SurfelModel, OverCapacityLeavesTheModelAsItWas) {
    amb_surfel_model_config c = hand_surfel_config(1);
    Fusion probe;
    ASSERT_EQ(probe.start(wall(1000, 0, 199)), AMB_OK);
    c.capacity = amb_surfel_model_count(probe.model) + 10;
    Fusion f(c);
    ASSERT_EQ(f.start(wall(1000, 0, 199)), AMB_OK);
    const int32_t n = amb_surfel_model_count(f.model);
    const std::vector<float> before(amb_surfel_model_positions(f.model), amb_surfel_model_positions(f.model) + 3 * n);
    EXPECT_EQ(f.merge(wall(1004, 0, 299)), AMB_E_CAPACITY);
    EXPECT_NE(std::string(amb_surfel_model_last_error(f.model)).find("capacity"), std::string::npos);
    EXPECT_EQ(amb_surfel_model_count(f.model), n);
    EXPECT_EQ(std::vector<float>(amb_surfel_model_positions(f.model), amb_surfel_model_positions(f.model) + 3 * n), before);
    EXPECT_EQ(amb_surfel_model_confirmations(f.model)[0], 1);
    EXPECT_EQ(f.start(wall(1000, 0, 299)), AMB_E_CAPACITY);
    EXPECT_EQ(amb_surfel_model_count(f.model), n) << "a failed start keeps the old model";
}

TEST(SurfelModel, SurfelsNeverConfirmedWithinTheWindowAreRemoved) {
    amb_surfel_model_config c = hand_surfel_config(400000);
    c.confirm_count = 2;
    c.confirm_merges = 2;
    Fusion f(c);
    ASSERT_EQ(f.start(wall(1000, 0, 299)), AMB_OK);  // left half, created at merge 0
    const int32_t left = amb_surfel_model_count(f.model);
    amb_surfel_merge_stats stats;
    ASSERT_EQ(f.merge(wall(1001, 0, 459), &stats), AMB_OK);  // left confirmed; a strip added at merge 1
    const int32_t strip = stats.added;
    ASSERT_GT(strip, 10000);
    EXPECT_EQ(stats.removed, 0);
    ASSERT_EQ(f.merge(wall(1000, 0, 299), &stats), AMB_OK);  // the strip unseen: 1 merge old, kept
    EXPECT_EQ(stats.removed, 0);
    ASSERT_EQ(f.merge(wall(1000, 0, 299), &stats), AMB_OK);  // 2 merges old with 1 confirmation: removed
    EXPECT_EQ(stats.removed, strip);
    EXPECT_EQ(amb_surfel_model_count(f.model), left);
    for (int32_t i = 0; i < left; ++i) ASSERT_GE(amb_surfel_model_confirmations(f.model)[i], 2);
    EXPECT_LT(amb_surfel_model_positions(f.model)[0], 0.0f);  // the left half, in order
}

TEST(SurfelModel, SurfelsThatStayedBehindWhileTheHandMovedAreRemoved) {
    // The first view: a "hand" strip (u 100-199) and a static strip beside it (u 250-349), both 1 m away.
    std::vector<uint16_t> first = wall(1000, 100, 199), static_part = wall(1000, 250, 349);
    for (size_t i = 0; i < first.size(); ++i) first[i] = std::max(first[i], static_part[i]);
    Fusion f;
    ASSERT_EQ(f.start(first), AMB_OK);
    const int32_t count = amb_surfel_model_count(f.model);
    auto is_hand = [&](int32_t i) { return amb_surfel_model_positions(f.model)[3 * i] < (200.0f - 319.5f) / 525.0f; };
    int32_t hand = 0;
    for (int32_t i = 0; i < count; ++i) hand += is_hand(i);
    ASSERT_GT(hand, 20000);
    ASSERT_GT(count - hand, 20000);
    // The hand came 10 cm nearer (the tracked pose); the static strip stayed where it was.
    std::vector<uint16_t> after = wall(1000, 250, 349);
    for (int v = 0; v < 480; ++v)
        for (int u = 70; u <= 190; ++u) after[v * 640 + u] = 900;
    const double now[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -0.1, 0, 0, 0, 1};
    const amb_depth_image view{after.data(), 640, 480, 640};
    // Where the nearer pose puts a static surfel, the frame shows its strip 10 cm behind it, or nothing.
    int32_t seen_behind = 0;
    for (int32_t i = 0; i < count; ++i) {
        if (is_hand(i)) continue;
        const float *p = amb_surfel_model_positions(f.model) + 3 * i;
        const long u = std::lround(525.0 * p[0] / (p[2] - 0.1) + 319.5), v = std::lround(525.0 * p[1] / (p[2] - 0.1) + 239.5);
        seen_behind += u >= 0 && u < 640 && v >= 0 && v < 480 && after[v * 640 + u] == 1000;
    }
    ASSERT_GT(seen_behind, (count - hand) / 2);
    auto observe = [&](const amb_depth_image &frame, const double *T_now) {
        return amb_surfel_model_observe_left_behind(f.model, &frame, T_now, 0.003);
    };
    int32_t removed = -1;
    // One frame is not enough evidence.
    ASSERT_EQ(observe(view, now), AMB_OK);
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    EXPECT_EQ(removed, 0);
    // Two frames showing the static strip where it was, one showing it where the hand went: not enough either.
    std::vector<uint16_t> strip_followed = wall(900, 250, 349);
    for (int v = 0; v < 480; ++v)
        for (int u = 70; u <= 190; ++u) strip_followed[v * 640 + u] = 900;
    const amb_depth_image followed{strip_followed.data(), 640, 480, 640};
    ASSERT_EQ(observe(view, now), AMB_OK);
    ASSERT_EQ(observe(view, now), AMB_OK);
    ASSERT_EQ(observe(followed, now), AMB_OK);
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    EXPECT_EQ(removed, 0);
    // Two frames showing it stayed (the counts start again after each removal): it goes.
    ASSERT_EQ(observe(view, now), AMB_OK);
    ASSERT_EQ(observe(view, now), AMB_OK);
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    ASSERT_EQ(amb_surfel_model_count(f.model), count - removed);
    int32_t hand_kept = 0;
    for (int32_t i = 0; i < amb_surfel_model_count(f.model); ++i) hand_kept += is_hand(i);
    EXPECT_EQ(hand_kept, hand) << "every surfel that followed the hand stays";
    EXPECT_EQ(removed, seen_behind) << "the static strip's surfels go where the frame shows it";
    // Nothing moved: nothing stayed behind.
    ASSERT_EQ(observe(view, kIdentity), AMB_OK);
    ASSERT_EQ(observe(view, kIdentity), AMB_OK);
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    EXPECT_EQ(removed, 0);
    EXPECT_EQ(amb_surfel_model_observe_left_behind(f.model, &view, now, 0.0), AMB_E_INVALID_ARGUMENT);
}

TEST(SurfelModel, ASurfelsPlaceIsWhereItWasSeenWhenMadeUntilMarkPlacesMovesIt) {
    // A "hand" strip (u 100-199, 1 m) starts the model. It comes 10 cm nearer, and a static part appears
    // beside it (u 400-499, 1 m): merged at that pose, the static part's surfels are made there.
    Fusion f;
    ASSERT_EQ(f.start(wall(1000, 100, 199)), AMB_OK);
    auto hand_at = [](uint16_t depth_mm, int u_min, int u_max) {
        std::vector<uint16_t> view = wall(1000, 400, 499);
        for (int v = 0; v < 480; ++v)
            for (int u = u_min; u <= u_max; ++u) view[v * 640 + u] = depth_mm;
        return view;
    };
    auto nearer = [](double metres) {
        return std::vector<double>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -metres, 0, 0, 0, 1};
    };
    const std::vector<uint16_t> second = hand_at(900, 70, 190);
    ASSERT_EQ(f.frame(second), AMB_OK);
    ASSERT_EQ(amb_surfel_model_merge(f.model, f.cloud, nearer(0.1).data(), nullptr), AMB_OK);
    // In the model's frame the hand's surfels lie 1 m away, the static part's 1.1 m.
    auto count_static = [&] {
        int32_t n = 0;
        for (int32_t i = 0; i < amb_surfel_model_count(f.model); ++i) n += f.z(i) > 1.05f;
        return n;
    };
    const int32_t made = count_static(), hand = amb_surfel_model_count(f.model) - made;
    ASSERT_GT(made, 20000);
    // The hand comes 10 cm nearer again; the static part stays. Its surfels are judged where they were
    // seen (at the second pose), the hand's where the first frame saw them.
    const std::vector<uint16_t> third = hand_at(800, 40, 180);
    const amb_depth_image view{third.data(), 640, 480, 640};
    const std::vector<double> now = nearer(0.2);
    for (int frame = 0; frame < 2; ++frame) ASSERT_EQ(amb_surfel_model_observe_left_behind(f.model, &view, now.data(), 0.003), AMB_OK);
    int32_t removed = -1;
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    EXPECT_GT(removed, made / 2) << "the static part's surfels, made at the second pose, stayed there";
    EXPECT_EQ(amb_surfel_model_count(f.model) - count_static(), hand) << "no hand surfel went";
    // mark_places: from now on each surfel's place is where the current pose puts it; nothing moves, so
    // nothing stays behind.
    ASSERT_EQ(amb_surfel_model_mark_places(f.model, now.data()), AMB_OK);
    for (int frame = 0; frame < 2; ++frame) ASSERT_EQ(amb_surfel_model_observe_left_behind(f.model, &view, now.data(), 0.003), AMB_OK);
    ASSERT_EQ(amb_surfel_model_remove_left_behind(f.model, &removed), AMB_OK);
    EXPECT_EQ(removed, 0);
    const double sheared[16] = {1, 0.2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_EQ(amb_surfel_model_mark_places(f.model, sheared), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_surfel_model_last_error(f.model)).find("T_cam_model"), std::string::npos);
}

TEST(SurfelModel, MergingRepeatedNoisyViewsAveragesTheNoiseAway) {
    Scene scene;
    scene.add(Sphere{{0, 0, 0}, 0.06});
    const Eigen::Isometry3d T = pose({1, 0, 0}, 0.0, {0.0, 0.0, 0.7});
    auto cloud = make_cloud();
    auto model = make_surfel_model(hand_surfel_config(400000));
    auto rms_to_sphere = [&] {
        double sum = 0;
        const int32_t n = amb_surfel_model_count(model);
        for (int32_t i = 0; i < n; ++i) {
            const double d = scene.distance_to_surface(Eigen::Map<const Eigen::Vector3f>(amb_surfel_model_positions(model) + 3 * i).cast<double>());
            sum += d * d;
        }
        return std::sqrt(sum / n);
    };
    double single = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const Rendering r = scene.render(kinect_camera(), T, 0.00137, seed);
        const amb_depth_image depth = r.depth_view();
        ASSERT_EQ(amb_cloud_from_depth(cloud, &depth), AMB_OK);
        const RowMajor T_cam_model(T);
        if (seed == 1) {
            ASSERT_EQ(amb_surfel_model_start(model, cloud, T_cam_model.m, nullptr), AMB_OK);
            single = rms_to_sphere();
        } else {
            ASSERT_EQ(amb_surfel_model_merge(model, cloud, T_cam_model.m, nullptr), AMB_OK);
        }
    }
    EXPECT_GT(single, 0.0008) << "one frame carries the camera's noise";
    EXPECT_LT(rms_to_sphere(), 0.35 * single) << "20 views averaged (1 / sqrt(20) = 0.22)";
}

TEST(SurfelModel, SetLoadsAModelAndRefusesBadSurfels) {
    auto model = make_surfel_model(hand_surfel_config(10));
    const std::vector<float> positions = {0, 0, 1, 0.1f, 0, 1};
    const std::vector<float> normals = {0, 0, -1, 0, 0.6f, -0.8f};
    const std::vector<float> radii = {0.001f, 0.002f};
    const std::vector<uint8_t> colours = {1, 2, 3, 4, 5, 6};
    const std::vector<int32_t> confirmations = {3, 7};
    ASSERT_EQ(amb_surfel_model_set(model, 2, positions.data(), normals.data(), radii.data(), colours.data(),
                                   confirmations.data()),
              AMB_OK);
    EXPECT_EQ(amb_surfel_model_count(model), 2);
    EXPECT_EQ(amb_surfel_model_colours(model)[5], 6);
    EXPECT_EQ(amb_surfel_model_confirmations(model)[1], 7);
    const amb_oriented_points view = amb_surfel_model_points(model);
    EXPECT_EQ(view.count, 2);
    EXPECT_EQ(view.normals[4], 0.6f);
    const std::vector<float> bad_normals = {0, 0, -2, 0, 0.6f, -0.8f};
    EXPECT_EQ(amb_surfel_model_set(model, 2, positions.data(), bad_normals.data(), radii.data(), nullptr, nullptr),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_surfel_model_last_error(model)).find("surfel 0 has a normal of length 2"), std::string::npos);
    const std::vector<float> bad_radii = {0.001f, -1.0f};
    EXPECT_EQ(amb_surfel_model_set(model, 2, positions.data(), normals.data(), bad_radii.data(), nullptr, nullptr),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_surfel_model_set(model, 11, positions.data(), normals.data(), radii.data(), nullptr, nullptr),
              AMB_E_CAPACITY);
    EXPECT_EQ(amb_surfel_model_count(model), 2) << "refused sets keep the model";
    amb_surfel_model_config c = hand_surfel_config(10);
    c.confirm_count = 2;
    c.confirm_merges = 0;
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_surfel_model_check_config(&c, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("confirm_merges"), std::string::npos);
}

TEST(SurfelModel, MakesNoAllocationAcrossHundredsOfMerges) {
    amb_surfel_model_config c = hand_surfel_config(400000);
    c.confirm_count = 2;
    c.confirm_merges = 3;
    Fusion f(c);
    ASSERT_EQ(f.start(wall(1000, 100, 299)), AMB_OK);
    const std::vector<uint16_t> frames[2] = {wall(1003, 100, 299), wall(1001, 150, 349)};
    const amb_depth_image views[2] = {{frames[0].data(), 640, 480, 640}, {frames[1].data(), 640, 480, 640}};
    CountAllocations scope;
    for (int merge = 0; merge < 300; ++merge) {
        ASSERT_EQ(amb_cloud_from_depth(f.cloud, &views[merge % 2]), AMB_OK);
        ASSERT_EQ(amb_surfel_model_merge(f.model, f.cloud, kIdentity, nullptr), AMB_OK);
    }
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
