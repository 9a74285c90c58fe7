// The masked mean filter that steadies normals: exact against a brute-force mean.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "amb/cloud/depth_smoothing.hpp"

namespace {

TEST(DepthSmoothing, EqualsTheBruteForceMeanOfTheMaskedSquare) {
    const int w = 64, h = 48;
    std::mt19937 random(2);
    std::uniform_int_distribution<int> depth_mm(500, 3000), coin(0, 4);
    std::vector<uint16_t> depth(w * h);
    std::vector<uint8_t> mask(w * h);
    for (int i = 0; i < w * h; ++i) depth[i] = static_cast<uint16_t>(depth_mm(random)), mask[i] = coin(random) != 0;
    const amb_depth_image image{depth.data(), w, h, w};
    const amb_pixel_rect roi{5, 3, 50, 40};
    for (int radius : {1, 2, 3, 7, 30}) {
        const int ring = w * amb::smoothing_ring_rows(radius);
        std::vector<int32_t> row_sum(ring), column_sum(w), column_count(w);
        std::vector<uint8_t> row_count(ring);
        std::vector<float> out(w * h, -1.0f);
        amb::smooth_depth(image, mask.data(), w, roi, radius,
                          {row_sum.data(), row_count.data(), column_sum.data(), column_count.data()}, out.data());
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const bool inside = u >= roi.u_min && u <= roi.u_max && v >= roi.v_min && v <= roi.v_max;
                if (!inside) {
                    ASSERT_EQ(out[v * w + u], -1.0f) << "outside the roi nothing is written";
                    continue;
                }
                long sum = 0, count = 0;
                for (int dv = -radius; dv <= radius; ++dv)
                    for (int du = -radius; du <= radius; ++du) {
                        const int x = u + du, y = v + dv;
                        if (x < roi.u_min || x > roi.u_max || y < roi.v_min || y > roi.v_max || !mask[y * w + x]) continue;
                        sum += depth[y * w + x], ++count;
                    }
                const double expected = 1e-3 * (count ? double(sum) / count : depth[v * w + u]);
                ASSERT_NEAR(out[v * w + u], expected, 1e-6) << u << "," << v << " radius " << radius;
            }
    }
}

}  // namespace
