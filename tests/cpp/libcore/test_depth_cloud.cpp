// Depth to cloud (Sec. 4.2.3): exact back-projection, capacity as an error, no allocation per frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"

namespace {

amb_cloud_config kinect_config(int max_points) {
    amb_cloud_config c{};
    c.max_points = max_points;
    c.camera = {525.0, 525.0, 319.5, 239.5, 640, 480};
    c.min_depth_m = 0.4;
    c.max_depth_m = 4.0;
    return c;
}

struct CloudInMemory {
    explicit CloudInMemory(const amb_cloud_config &config) {
        bytes = amb_cloud_bytes_required(&config);
        memory = std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT);
        status = amb_cloud_init(memory, bytes, &config, &cloud);
    }
    ~CloudInMemory() { std::free(memory); }
    std::size_t bytes = 0;
    void *memory = nullptr;
    amb_cloud *cloud = nullptr;
    int status = AMB_E_STATE;
};

amb_depth_image view(const std::vector<uint16_t> &depth) { return {depth.data(), 640, 480, 640}; }

TEST(DepthCloud, BackProjectsEveryValidPixelExactly) {
    CloudInMemory c(kinect_config(640 * 480));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<uint16_t> depth(640 * 480, 0);
    depth[100 * 640 + 200] = 1000;  // 1 m at (u, v) = (200, 100)
    depth[479 * 640 + 639] = 2500;
    depth[5] = 300;                 // nearer than the Kinect can see: ignored
    depth[6] = 4500;                // farther: ignored
    amb_depth_image image = view(depth);
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);
    ASSERT_EQ(amb_cloud_size(c.cloud), 2);
    const float *p = amb_cloud_points(c.cloud);
    EXPECT_NEAR(p[0], (200 - 319.5) * 1.0 / 525.0, 1e-6);
    EXPECT_NEAR(p[1], (100 - 239.5) * 1.0 / 525.0, 1e-6);
    EXPECT_NEAR(p[2], 1.0, 1e-6);
    EXPECT_NEAR(p[3], (639 - 319.5) * 2.5 / 525.0, 1e-6);
    EXPECT_EQ(amb_cloud_pixels(c.cloud)[0], 100 * 640 + 200);
    EXPECT_EQ(amb_cloud_pixels(c.cloud)[1], 479 * 640 + 639);
}

TEST(DepthCloud, OverCapacityIsAnErrorThatKeepsThePreviousCloud) {
    CloudInMemory c(kinect_config(10));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<uint16_t> depth(640 * 480, 0);
    for (int i = 0; i < 10; ++i) depth[i] = 800;
    amb_depth_image image = view(depth);
    ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);
    depth[10] = 800;
    EXPECT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_E_CAPACITY);
    EXPECT_EQ(amb_cloud_size(c.cloud), 10);
    EXPECT_NE(std::string(amb_cloud_last_error(c.cloud)).find("max_points 10"), std::string::npos);
}

TEST(DepthCloud, RefusesBadConfigsAndMemoryWithReasons) {
    amb_cloud_config bad = kinect_config(0);
    char why[AMB_ERROR_TEXT_BYTES];
    EXPECT_EQ(amb_cloud_check_config(&bad, why, sizeof why), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(why).find("max_points"), std::string::npos);
    EXPECT_EQ(amb_cloud_bytes_required(&bad), 0u);

    amb_cloud_config good = kinect_config(100);
    const std::size_t bytes = amb_cloud_bytes_required(&good);
    ASSERT_GT(bytes, 0u);
    std::vector<unsigned char> block(bytes + 2 * AMB_ALIGNMENT);
    unsigned char *memory = block.data() + (AMB_ALIGNMENT - reinterpret_cast<std::uintptr_t>(block.data()) % AMB_ALIGNMENT);
    amb_cloud *cloud = reinterpret_cast<amb_cloud *>(1);
    EXPECT_EQ(amb_cloud_init(memory, bytes - 1, &good, &cloud), AMB_E_MEMORY_TOO_SMALL);
    EXPECT_EQ(cloud, nullptr);
    EXPECT_EQ(amb_cloud_init(memory + 1, bytes, &good, &cloud), AMB_E_MISALIGNED);
    EXPECT_EQ(amb_cloud_init(memory, bytes, &bad, &cloud), AMB_E_INVALID_ARGUMENT);
    ASSERT_EQ(amb_cloud_init(memory, bytes, &good, &cloud), AMB_OK);
    std::vector<uint16_t> small(320 * 240, 900);
    amb_depth_image wrong_size{small.data(), 320, 240, 320};
    EXPECT_EQ(amb_cloud_from_depth(cloud, &wrong_size), AMB_E_INVALID_ARGUMENT);
    EXPECT_NE(std::string(amb_cloud_last_error(cloud)).find("320x240"), std::string::npos);
}

TEST(DepthCloud, MakesNoAllocationAcrossHundredsOfFrames) {
    CloudInMemory c(kinect_config(640 * 480));
    ASSERT_EQ(c.status, AMB_OK);
    std::vector<uint16_t> depth(640 * 480);
    for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<uint16_t>(500 + i % 3000);
    amb_depth_image image = view(depth);
    amb::test::CountAllocations scope;
    for (int frame = 0; frame < 300; ++frame) ASSERT_EQ(amb_cloud_from_depth(c.cloud, &image), AMB_OK);
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
