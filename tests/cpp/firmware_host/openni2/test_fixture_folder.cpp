// Reading a fixture folder for the OpenNI2 driver: what it serves, and an exact reason for each bad folder.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fixture_folder.hpp"
#include "png_writing.hpp"

namespace amb::openni2 {
namespace {

constexpr int kWidth = 8, kHeight = 6;

class FixtureFolderTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (std::filesystem::temp_directory_path() / "amb_fixture_folder_XXXXXX").string();
        folder = mkdtemp(pattern.data());
        std::filesystem::create_directory(folder + "/frames");
        for (int i = 0; i < 3; ++i) write_frame(i, kWidth, kHeight);
        write_meta(R"("frame_count": 3)");
    }
    void TearDown() override { std::filesystem::remove_all(folder); }

    void write_frame(int i, int width, int height) {
        std::vector<std::uint16_t> depth(std::size_t(width) * height, std::uint16_t(1000 + i));
        std::vector<std::uint8_t> rgb(3 * std::size_t(width) * height, std::uint8_t(i));
        char stem[32];
        std::snprintf(stem, sizeof stem, "/frames/%06d", i);
        test::write_file(folder + stem + ".depth.png", test::encode_png(depth.data(), width, height, true));
        test::write_file(folder + stem + ".rgb.png", test::encode_png(rgb.data(), width, height, false));
    }
    void write_meta(const std::string &extra, const std::string &camera = R"("width": 8, "height": 6,
        "fx": 5.25, "fy": 5.5, "cx": 3.5, "cy": 2.5)") {
        test::write_text(folder + "/meta.json", "{\"schema_version\": 1, \"camera\": {" + camera + "}" +
                                                    (extra.empty() ? "" : ", " + extra) + "}");
    }
    std::string open_error() {
        FixtureFolder fixture;
        std::string why;
        EXPECT_FALSE(fixture.open(folder, why));
        return why;
    }

    std::string folder;
};

TEST_F(FixtureFolderTest, ReadsTheCameraFramesAndDefaultTimes) {
    FixtureFolder fixture;
    std::string why;
    ASSERT_TRUE(fixture.open(folder + "/", why)) << why;
    EXPECT_EQ(fixture.camera().width, kWidth);
    EXPECT_EQ(fixture.camera().height, kHeight);
    EXPECT_DOUBLE_EQ(fixture.camera().fx, 5.25);
    EXPECT_DOUBLE_EQ(fixture.camera().fy, 5.5);
    EXPECT_DOUBLE_EQ(fixture.camera().cx, 3.5);
    ASSERT_EQ(fixture.frame_count(), 3u);
    EXPECT_EQ(fixture.depth_file(2), folder + "/frames/000002.depth.png");
    EXPECT_EQ(fixture.rgb_file(0), folder + "/frames/000000.rgb.png");
    // No frames.csv: frame i at i / 30 s.
    EXPECT_EQ(fixture.timestamp_us(0), 0u);
    EXPECT_EQ(fixture.timestamp_us(1), 33333u);
    EXPECT_EQ(fixture.timestamp_us(2), 66667u);
    EXPECT_GE(fixture.largest_file_bytes(), std::size_t(std::filesystem::file_size(fixture.rgb_file(0))));
}

TEST_F(FixtureFolderTest, TakesTimesFromFramesCsvWithAnyLineEndAndCountsFramesWithoutFrameCount) {
    write_meta("");
    test::write_text(folder + "/frames.csv", "index,time_s\r\n0,0.500000\r\n1,0.533000\r\n2,0.600000\r\n");
    FixtureFolder fixture;
    std::string why;
    ASSERT_TRUE(fixture.open(folder, why)) << why;
    ASSERT_EQ(fixture.frame_count(), 3u);
    EXPECT_EQ(fixture.timestamp_us(0), 500000u);
    EXPECT_EQ(fixture.timestamp_us(1), 533000u);
    EXPECT_EQ(fixture.timestamp_us(2), 600000u);
}

TEST_F(FixtureFolderTest, AMissingFolderOrMetaIsNamed) {
    std::filesystem::remove(folder + "/meta.json");
    EXPECT_EQ(open_error(), folder + "/meta.json: missing");
    FixtureFolder fixture;
    std::string why;
    EXPECT_FALSE(fixture.open(folder + "/nowhere", why));
    EXPECT_EQ(why, "the fixture folder " + folder + "/nowhere does not exist");
}

TEST_F(FixtureFolderTest, BadMetaFieldsAreNamed) {
    test::write_text(folder + "/meta.json", "{ not json");
    EXPECT_EQ(open_error(), folder + "/meta.json: not a JSON object");
    test::write_text(folder + "/meta.json", R"({"schema_version": 2, "camera": {}})");
    EXPECT_EQ(open_error(), folder + "/meta.json: schema_version must be 1");
    write_meta("", R"("width": 8, "height": 6, "fy": 5.5, "cx": 3.5, "cy": 2.5)");
    EXPECT_EQ(open_error(), folder + "/meta.json: camera.fx must be a positive number");
    write_meta("", R"("width": 7, "height": 6, "fx": 5, "fy": 5.5, "cx": 3.5, "cy": 2.5)");
    EXPECT_EQ(open_error(), folder + "/meta.json: camera.width must be a positive even integer of at most 4096");
    write_meta(R"("frame_count": -1)");
    EXPECT_EQ(open_error(), folder + "/meta.json: frame_count must be a non-negative integer");
}

TEST_F(FixtureFolderTest, MissingOrMismatchedFramesAreNamed) {
    write_meta(R"("frame_count": 4)");
    EXPECT_NE(open_error().find(folder + "/frames/000003.depth.png: "), std::string::npos);
    write_meta(R"("frame_count": 3)");
    write_frame(1, 10, 6);
    EXPECT_EQ(open_error(), folder + "/frames/000001.depth.png: 10x6 pixels, but meta.json says 8x6");
    write_frame(1, kWidth, kHeight);
    std::filesystem::copy_file(folder + "/frames/000001.depth.png", folder + "/frames/000002.rgb.png",
                               std::filesystem::copy_options::overwrite_existing);
    EXPECT_EQ(open_error(), folder + "/frames/000002.rgb.png: expected 8-bit RGB colour (bit depth 8, colour type "
                                     "2), found bit depth 16, colour type 0");
    test::write_text(folder + "/frames/000002.rgb.png", "garbage that is long enough to hold a header");
    EXPECT_EQ(open_error(), folder + "/frames/000002.rgb.png: not a PNG file");
}

TEST_F(FixtureFolderTest, WhatIsNotAFileOrTooLargeIsRefusedNotFollowed) {
    // meta.json a folder (the stream would throw), a camera of 60000 pixels a side or 2^32 + 640 (truncated
    // to 640 as an int), a frame that is a FIFO (opening it would block for ever), a frame file larger than
    // any PNG of the camera's size (the driver's read buffer is sized from the largest file).
    std::filesystem::remove(folder + "/meta.json");
    std::filesystem::create_directory(folder + "/meta.json");
    EXPECT_EQ(open_error(), folder + "/meta.json: not a regular file");
    std::filesystem::remove(folder + "/meta.json");
    write_meta("", R"("width": 60000, "height": 60000, "fx": 5, "fy": 5, "cx": 3, "cy": 2)");
    EXPECT_EQ(open_error(), folder + "/meta.json: camera.width must be a positive even integer of at most 4096");
    write_meta("", R"("width": 4294967936, "height": 6, "fx": 5, "fy": 5, "cx": 3, "cy": 2)");
    EXPECT_EQ(open_error(), folder + "/meta.json: camera.width must be a positive even integer of at most 4096");
    write_meta(R"("frame_count": 3)");
    std::filesystem::remove(folder + "/frames/000001.rgb.png");
    ASSERT_EQ(::mkfifo((folder + "/frames/000001.rgb.png").c_str(), 0600), 0);
    EXPECT_EQ(open_error(), folder + "/frames/000001.rgb.png: not a regular file");
    std::filesystem::remove(folder + "/frames/000001.rgb.png");
    write_frame(1, kWidth, kHeight);
    std::filesystem::resize_file(folder + "/frames/000002.depth.png", std::uintmax_t(1) << 34);  // sparse, 16 GiB
    const std::string huge = open_error();
    EXPECT_NE(huge.find(folder + "/frames/000002.depth.png: 17179869184 bytes, more than a PNG of 8x6 pixels holds"),
              std::string::npos) << huge;
    std::filesystem::create_directory(folder + "/frames.csv");
    write_frame(2, kWidth, kHeight);
    EXPECT_EQ(open_error(), folder + "/frames.csv: not a regular file");
}

TEST_F(FixtureFolderTest, BadFramesCsvIsNamed) {
    test::write_text(folder + "/frames.csv", "time,index\n");
    EXPECT_EQ(open_error(), folder + "/frames.csv: the first line must be 'index,time_s'");
    test::write_text(folder + "/frames.csv", "index,time_s\n0,0.0\n1,0.033\n");
    EXPECT_EQ(open_error(), folder + "/frames.csv: 2 rows for 3 frames");
    test::write_text(folder + "/frames.csv", "index,time_s\n0,0.0\n1,0.033\n2,0.033\n");
    EXPECT_EQ(open_error(), folder + "/frames.csv line 4: the time does not increase");
    test::write_text(folder + "/frames.csv", "index,time_s\n0,0.0\n2,0.033\n");
    EXPECT_EQ(open_error(), folder + "/frames.csv line 3: index 2, expected 1");
    test::write_text(folder + "/frames.csv", "index,time_s\n0,zero\n");
    EXPECT_EQ(open_error(), folder + "/frames.csv line 2: expected 'index,time_s' with a time of at least 0 s");
}

}  // namespace
}  // namespace amb::openni2
