// The template tracker of the centring moves (Sec. 4.2.2): zero-mean NCC finds a moved, re-lit template
// exactly, the mask keeps a still background from holding it back, a lost target is reported.
#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.hpp"
#include "flow_test_support.hpp"

namespace {

using amb::test::GreyImage;
using amb::test::TrackerInMemory;
using amb::test::random_image;

amb_template_tracker_config tracker_config(int radius = 12) {
    amb_template_tracker_config c{};
    c.width = 160;
    c.height = 120;
    c.max_template_pixels = 40 * 40;
    c.search_radius = radius;
    c.min_score = 0.5;
    return c;
}

// background with a textured patch (the "hand") of 30x20 pixels pasted at (x, y), brightness scaled.
GreyImage scene(const GreyImage &background, const GreyImage &patch, int x, int y, double gain, int offset) {
    GreyImage image = background;
    for (int v = 0; v < patch.height; ++v)
        for (int u = 0; u < patch.width; ++u)
            image.at(x + u, y + v) = static_cast<std::uint8_t>(std::min(255.0, patch.at(u, v) * gain + offset));
    return image;
}

TEST(TemplateTracker, FindsTheMovedTemplateDespiteAChangeOfBrightness) {
    TrackerInMemory tracker(tracker_config());
    ASSERT_EQ(tracker.status, AMB_OK);
    const GreyImage background = random_image(160, 120, 1), patch = random_image(30, 20, 2);
    const GreyImage before = scene(background, patch, 60, 50, 0.8, 10);
    const amb_grey_image view_before = before.view();
    ASSERT_EQ(amb_template_tracker_set(tracker.handle, &view_before, {60, 50, 30, 20}, nullptr, 0), AMB_OK);
    for (int dx : {-11, 0, 7}) {
        for (int dy : {-9, 3, 12}) {
            const GreyImage after = scene(background, patch, 60 + dx, 50 + dy, 0.6, 40);
            const amb_grey_image view_after = after.view();
            amb_template_match match{};
            ASSERT_EQ(amb_template_tracker_find(tracker.handle, &view_after, 60, 50, &match), AMB_OK);
            EXPECT_NEAR(match.x, 60 + dx, 0.5);
            EXPECT_NEAR(match.y, 50 + dy, 0.5);
            EXPECT_EQ(std::lround(match.x), 60 + dx);
            EXPECT_EQ(std::lround(match.y), 50 + dy);
            EXPECT_GT(match.score, 0.95);
        }
    }
}

TEST(TemplateTracker, TheMaskKeepsAStillBackgroundFromHoldingTheMatch) {
    // The box holds the patch in its left third and still background in the rest: unmasked, the
    // background wins when the patch moves; masked to the patch, the patch is found.
    TrackerInMemory tracker(tracker_config());
    const GreyImage background = random_image(160, 120, 3), patch = random_image(12, 20, 4);
    const GreyImage before = scene(background, patch, 60, 50, 1.0, 0);
    const GreyImage after = scene(background, patch, 68, 54, 1.0, 0);
    const amb_grey_image view_before = before.view(), view_after = after.view();
    const amb_pixel_box box{60, 50, 36, 20};
    amb_template_match match{};
    ASSERT_EQ(amb_template_tracker_set(tracker.handle, &view_before, box, nullptr, 0), AMB_OK);
    amb_template_tracker_find(tracker.handle, &view_after, 60, 50, &match);
    EXPECT_NE(std::lround(match.x), 68);
    std::vector<std::uint8_t> mask(36 * 20, 0);
    for (int v = 0; v < 20; ++v)
        for (int u = 0; u < 12; ++u) mask[v * 36 + u] = 1;
    ASSERT_EQ(amb_template_tracker_set(tracker.handle, &view_before, box, mask.data(), 36), AMB_OK);
    ASSERT_EQ(amb_template_tracker_find(tracker.handle, &view_after, 60, 50, &match), AMB_OK);
    EXPECT_EQ(std::lround(match.x), 68);
    EXPECT_EQ(std::lround(match.y), 54);
}

TEST(TemplateTracker, ATargetThatLeftIsLostAndBadInputIsRefused) {
    TrackerInMemory tracker(tracker_config(4));
    const GreyImage before = random_image(160, 120, 5), other = random_image(160, 120, 6);
    const amb_grey_image view_before = before.view(), view_other = other.view();
    amb_template_match match{};
    EXPECT_EQ(amb_template_tracker_find(tracker.handle, &view_before, 10, 10, &match), AMB_E_STATE);
    ASSERT_EQ(amb_template_tracker_set(tracker.handle, &view_before, {20, 20, 30, 30}, nullptr, 0), AMB_OK);
    EXPECT_EQ(amb_template_tracker_find(tracker.handle, &view_other, 20, 20, &match), AMB_E_LOST);
    EXPECT_LT(match.score, 0.5);
    EXPECT_NE(std::string(amb_template_tracker_last_error(tracker.handle)).find("below min_score"), std::string::npos);
    EXPECT_EQ(amb_template_tracker_find(tracker.handle, &view_before, 200, 20, &match), AMB_E_LOST);
    EXPECT_EQ(amb_template_tracker_set(tracker.handle, &view_before, {150, 20, 30, 30}, nullptr, 0),
              AMB_E_INVALID_ARGUMENT);
    EXPECT_EQ(amb_template_tracker_set(tracker.handle, &view_before, {0, 0, 50, 50}, nullptr, 0), AMB_E_CAPACITY);
    GreyImage flat(160, 120);
    const amb_grey_image view_flat = flat.view();
    EXPECT_EQ(amb_template_tracker_set(tracker.handle, &view_flat, {0, 0, 20, 20}, nullptr, 0), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_template_tracker_last_error(tracker.handle)).find("no contrast"), std::string::npos);
}

TEST(TemplateTracker, SearchingDoesNotAllocate) {
    TrackerInMemory tracker(tracker_config());
    const GreyImage image = random_image(160, 120, 7);
    const amb_grey_image view = image.view();
    ASSERT_EQ(amb_template_tracker_set(tracker.handle, &view, {50, 40, 30, 30}, nullptr, 0), AMB_OK);
    amb_template_match match{};
    amb::test::CountAllocations scope;
    for (int i = 0; i < 5; ++i) ASSERT_EQ(amb_template_tracker_find(tracker.handle, &view, 45 + i, 40, &match), AMB_OK);
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_EQ(std::lround(match.x), 50);
}

}  // namespace
