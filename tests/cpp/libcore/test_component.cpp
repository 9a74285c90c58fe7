// The fixed-memory mechanism every component shares: sizing, alignment, error text and status names.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "amb/amb.h"
#include "amb/core/memory_layout.hpp"

namespace {

TEST(Version, HeaderAndLibraryAgree) {
    EXPECT_EQ(amb_version(), (AMB_VERSION_MAJOR << 16u) | (AMB_VERSION_MINOR << 8u) | AMB_VERSION_PATCH);
    EXPECT_STREQ(amb_version_string(), "0.1.0");
}

TEST(Status, EveryCodeHasItsName) {
    EXPECT_STREQ(amb_status_name(AMB_OK), "AMB_OK");
    EXPECT_STREQ(amb_status_name(AMB_E_CAPACITY), "AMB_E_CAPACITY");
    EXPECT_STREQ(amb_status_name(AMB_E_MISALIGNED), "AMB_E_MISALIGNED");
    EXPECT_STREQ(amb_status_name(AMB_E_STATE), "AMB_E_STATE");
    EXPECT_STREQ(amb_status_name(12345), "AMB_E_UNKNOWN");
}

TEST(MemoryLayout, CountingAndPlacingAgreeAndEveryArrayIsAligned) {
    amb::MemoryLayout counting;
    counting.take<char>(3);
    counting.take<double>(5);
    counting.take<int>(1);
    alignas(AMB_ALIGNMENT) static unsigned char block[1024];
    amb::MemoryLayout placing(block);
    char *a = placing.take<char>(3);
    double *b = placing.take<double>(5);
    int *c = placing.take<int>(1);
    EXPECT_EQ(counting.bytes_used(), placing.bytes_used());
    EXPECT_EQ(reinterpret_cast<unsigned char *>(a), block);
    EXPECT_TRUE(amb::is_aligned(b));
    EXPECT_TRUE(amb::is_aligned(c));
    EXPECT_EQ(placing.bytes_used(), 2u * AMB_ALIGNMENT + sizeof(int));
}

}  // namespace
