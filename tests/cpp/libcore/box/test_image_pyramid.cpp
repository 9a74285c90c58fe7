// The pyramid of Sec. 6.4.3: 2x2 pooling of edges, gradients and colours, and cameras that project onto
// the pooled pixels.
#include <gtest/gtest.h>

#include <vector>

#include "amb/box/image_pyramid.hpp"
#include "amb/box/projection.hpp"

namespace {

struct PyramidInMemory {
    PyramidInMemory(const amb_intrinsics &camera, int levels) {
        amb::MemoryLayout count;
        amb::ImagePyramid::lay_out(count, camera, levels, nullptr);
        memory.resize(count.bytes_used() + AMB_ALIGNMENT);
        void *base = memory.data() + (AMB_ALIGNMENT - reinterpret_cast<std::uintptr_t>(memory.data()) % AMB_ALIGNMENT);
        amb::MemoryLayout layout(base);
        amb::ImagePyramid::lay_out(layout, camera, levels, &pyramid);
    }
    std::vector<unsigned char> memory;
    amb::ImagePyramid pyramid;
};

TEST(ImagePyramid, PoolsEachBlockIntoItsFirstEdgePixel) {
    const amb_intrinsics camera{4, 4, 1.5, 1.5, 4, 4};
    PyramidInMemory p(camera, 2);
    // 4x4: the top-left block has its edge at (1, 1), the top-right none.
    std::vector<std::uint8_t> edges(16, 0), hs(32, 0);
    std::vector<std::int16_t> gx(16), gy(16);
    for (int i = 0; i < 16; ++i) {
        gx[i] = static_cast<std::int16_t>(i);
        gy[i] = static_cast<std::int16_t>(-i);
        hs[2 * i] = static_cast<std::uint8_t>(i);
        hs[2 * i + 1] = static_cast<std::uint8_t>(100 + i);
    }
    edges[1 * 4 + 1] = 1;
    edges[3 * 4 + 2] = 1;  // bottom-right block: (2, 3)
    edges[3 * 4 + 3] = 1;
    const amb::BoxImages level0{edges.data(), gx.data(), gy.data(), hs.data(), 4, 4, 4, camera};
    p.pyramid.build(level0);
    const amb::BoxImages &top = p.pyramid.level(1);
    ASSERT_EQ(top.width, 2);
    ASSERT_EQ(top.height, 2);
    EXPECT_EQ(top.edges[0], 255);
    EXPECT_EQ(top.gradient_x[0], 5);
    EXPECT_EQ(top.hue_saturation[1], 105);
    EXPECT_EQ(top.edges[1], 0);
    EXPECT_EQ(top.gradient_x[1], 2);  // no edge: the top left pixel (2, 0)
    EXPECT_EQ(top.edges[3], 255);
    EXPECT_EQ(top.gradient_y[3], -14);  // the first edge pixel of the block in raster order
    EXPECT_EQ(top.hue_saturation[2 * 3], 14);
}

TEST(ImagePyramid, EachLevelsCameraProjectsIntoThePooledPixel) {
    const amb_intrinsics camera{525, 525, 319.5, 239.5, 640, 480};
    PyramidInMemory p(camera, 4);
    const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
    for (double x : {-0.2, 0.013, 0.31})
        for (double y : {-0.11, 0.0, 0.17}) {
            amb::ProjectedPoint p0, pl;
            Eigen::Matrix4d at_depth = pose;
            at_depth(2, 3) = 0.9;
            ASSERT_TRUE(amb::FacePlane::of(at_depth).project(camera, x, y, p0));
            for (int l = 1; l < 4; ++l) {
                ASSERT_TRUE(amb::FacePlane::of(at_depth).project(p.pyramid.level(l).camera, x, y, pl));
                // The level pixel holding a level-0 pixel u0 is floor((u0 + 0.5) / 2^l) at its centre.
                const double scale = 1 << l;
                EXPECT_NEAR(pl.u, (p0.u + 0.5) / scale - 0.5, 1e-9);
                EXPECT_NEAR(pl.v, (p0.v + 0.5) / scale - 0.5, 1e-9);
            }
        }
    EXPECT_EQ(p.pyramid.level(3).width, 80);
    EXPECT_EQ(p.pyramid.level(3).height, 60);
}

}  // namespace
