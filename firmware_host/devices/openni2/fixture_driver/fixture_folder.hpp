// fixture_folder.hpp: a fixture folder as the project's OpenNI2 driver serves it.
//
// The format is the harness's (harness/amb_harness/fixtures): meta.json with schema_version 1 and the
// camera (width, height, fx, fy, cx, cy and optionally rate_hz), frames/NNNNNN.depth.png (16-bit
// millimetres) and frames/NNNNNN.rgb.png (8-bit RGB) from 000000 on, and frames.csv (index,time_s) with the
// capture time of every frame; without frames.csv frame i is taken at i / rate_hz (30 Hz by default).
// Opening checks all of it, down to the header of every PNG, and says exactly what is wrong.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace amb::openni2 {

struct FixtureCamera {
    std::int32_t width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
    double rate_hz = 30.0;
};

class FixtureFolder {
public:
    // Reads and checks the fixture at path; on failure returns false with the reason in why.
    bool open(const std::string &path, std::string &why);

    const std::string &path() const { return path_; }
    const FixtureCamera &camera() const { return camera_; }
    std::size_t frame_count() const { return times_us_.size(); }
    std::uint64_t timestamp_us(std::size_t frame) const { return times_us_[frame]; }
    const std::string &depth_file(std::size_t frame) const { return depth_files_[frame]; }
    const std::string &rgb_file(std::size_t frame) const { return rgb_files_[frame]; }
    // The size of the largest PNG, so that one buffer can hold any of them.
    std::size_t largest_file_bytes() const { return largest_file_bytes_; }

private:
    bool read_meta(std::string &why);
    bool find_frames(std::size_t declared_count, std::string &why);
    bool read_times(std::string &why);

    std::string path_;
    FixtureCamera camera_;
    std::vector<std::string> depth_files_, rgb_files_;
    std::vector<std::uint64_t> times_us_;
    std::size_t largest_file_bytes_ = 0;
};

// Reads the whole file at path into buffer (capacity bytes) with no allocation; size receives its length.
bool read_whole_file(const std::string &path, std::uint8_t *buffer, std::size_t capacity, std::size_t &size,
                     std::string &why);

}  // namespace amb::openni2
