// fixture_folder.cpp: reading and checking a fixture folder (see fixture_folder.hpp).
#include "fixture_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace amb::openni2 {

namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr int kPngHeaderBytes = 26;  // signature, IHDR length and type, width, height, bit depth, colour type
// The largest camera a fixture may describe (a Kinect-class sensor is 640x480; its colour at most 1280x1024).
constexpr std::int64_t kMaxSide = 4096;

// A PNG of a frame holds at most its raw pixels (bytes each) and zlib's and PNG's overheads: a file larger
// than this is not one of a frame of this size, and the driver sizes its read buffer from the largest.
std::size_t largest_png_bytes(const FixtureCamera &camera, int bytes_per_pixel) {
    const std::size_t raw = (std::size_t(camera.width) * bytes_per_pixel + 1) * std::size_t(camera.height);
    return raw + raw / 100 + (1 << 16);
}

// Opens path for reading if it is a regular file (a FIFO or a device would block or never end); -1 and why.
int open_regular_file(const std::string &path, std::string &why) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        why = path + ": " + std::strerror(errno);
        return -1;
    }
    struct stat s {};
    if (::fstat(fd, &s) != 0 || !S_ISREG(s.st_mode)) {
        ::close(fd);
        why = path + ": not a regular file";
        return -1;
    }
    return fd;
}

bool regular_file(const std::string &path) {
    struct stat s {};
    return ::stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

std::string frame_file(const std::string &folder, std::size_t frame, const char *kind) {
    char name[40];
    std::snprintf(name, sizeof name, "/frames/%06zu.%s.png", frame, kind);
    return folder + name;
}

std::uint32_t big_endian_32(const std::uint8_t *p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Checks the start of a frame's PNG: the signature, then an IHDR with the fixture's size and format.
bool check_png_header(const std::string &path, const FixtureCamera &camera, int bit_depth, int colour_type,
                      const char *format, std::size_t &file_bytes, std::string &why) {
    std::uint8_t header[kPngHeaderBytes];
    const int fd = open_regular_file(path, why);
    if (fd < 0) return false;
    struct stat s {};
    ::fstat(fd, &s);
    file_bytes = std::size_t(s.st_size);
    const std::size_t most = largest_png_bytes(camera, (bit_depth / 8) * (colour_type == 2 ? 3 : 1));
    if (file_bytes > most) {
        ::close(fd);
        why = path + ": " + std::to_string(file_bytes) + " bytes, more than a PNG of " + std::to_string(camera.width) +
              "x" + std::to_string(camera.height) + " pixels holds (" + std::to_string(most) + ")";
        return false;
    }
    ssize_t got = ::read(fd, header, sizeof header);
    ::close(fd);
    if (got != kPngHeaderBytes || std::memcmp(header, kPngSignature, 8) != 0 ||
        std::memcmp(header + 12, "IHDR", 4) != 0) {
        why = path + ": not a PNG file";
        return false;
    }
    const std::uint32_t width = big_endian_32(header + 16), height = big_endian_32(header + 20);
    if (width != std::uint32_t(camera.width) || height != std::uint32_t(camera.height)) {
        why = path + ": " + std::to_string(width) + "x" + std::to_string(height) + " pixels, but meta.json says " +
              std::to_string(camera.width) + "x" + std::to_string(camera.height);
        return false;
    }
    if (header[24] != bit_depth || header[25] != colour_type) {
        why = path + ": expected " + format + " (bit depth " + std::to_string(bit_depth) + ", colour type " +
              std::to_string(colour_type) + "), found bit depth " + std::to_string(header[24]) +
              ", colour type " + std::to_string(header[25]);
        return false;
    }
    return true;
}

bool positive_number(const nlohmann::json &object, const char *key, double &value, std::string &why) {
    if (!object.contains(key) || !object[key].is_number() || !(object[key].get<double>() > 0.0)) {
        why = std::string("meta.json: camera.") + key + " must be a positive number";
        return false;
    }
    value = object[key].get<double>();
    return true;
}

}  // namespace

bool FixtureFolder::open(const std::string &path, std::string &why) {
    path_ = path;
    while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
    struct stat s {};
    if (::stat(path_.c_str(), &s) != 0 || !S_ISDIR(s.st_mode)) {
        why = "the fixture folder " + path_ + " does not exist";
        return false;
    }
    if (!read_meta(why)) {
        why = path_ + "/" + why;
        return false;
    }
    return read_times(why);
}

bool FixtureFolder::read_meta(std::string &why) {
    struct stat s {};
    if (::stat((path_ + "/meta.json").c_str(), &s) != 0) {
        why = "meta.json: missing";
        return false;
    }
    std::ifstream file(path_ + "/meta.json");
    if (!S_ISREG(s.st_mode) || !file) {
        why = "meta.json: not a regular file";
        return false;
    }
    nlohmann::json meta = nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
    if (meta.is_discarded() || !meta.is_object()) {
        why = "meta.json: not a JSON object";
        return false;
    }
    if (!meta.contains("schema_version") || meta["schema_version"] != 1) {
        why = "meta.json: schema_version must be 1";
        return false;
    }
    if (!meta.contains("camera") || !meta["camera"].is_object()) {
        why = "meta.json: no camera object";
        return false;
    }
    const nlohmann::json &camera = meta["camera"];
    for (const char *key : {"width", "height"}) {
        if (!camera.contains(key) || !camera[key].is_number_integer() || camera[key].get<std::int64_t>() <= 0 ||
            camera[key].get<std::int64_t>() > kMaxSide || camera[key].get<std::int64_t>() % 2 != 0) {
            why = std::string("meta.json: camera.") + key + " must be a positive even integer of at most " +
                  std::to_string(kMaxSide);
            return false;
        }
    }
    camera_.width = camera["width"].get<int>();
    camera_.height = camera["height"].get<int>();
    if (!positive_number(camera, "fx", camera_.fx, why) || !positive_number(camera, "fy", camera_.fy, why))
        return false;
    for (const char *key : {"cx", "cy"}) {
        if (!camera.contains(key) || !camera[key].is_number()) {
            why = std::string("meta.json: camera.") + key + " must be a number";
            return false;
        }
    }
    camera_.cx = camera["cx"].get<double>();
    camera_.cy = camera["cy"].get<double>();
    if (camera.contains("rate_hz") && !positive_number(camera, "rate_hz", camera_.rate_hz, why)) return false;

    std::size_t declared = 0;
    if (meta.contains("frame_count")) {
        if (!meta["frame_count"].is_number_unsigned()) {
            why = "meta.json: frame_count must be a non-negative integer";
            return false;
        }
        declared = meta["frame_count"].get<std::size_t>();
    }
    return find_frames(declared, why);
}

bool FixtureFolder::find_frames(std::size_t declared_count, std::string &why) {
    std::size_t count = declared_count;
    if (count == 0)
        while (regular_file(frame_file(path_, count, "depth"))) ++count;
    if (count == 0) {
        why = "frames/000000.depth.png: missing (a fixture needs at least one frame)";
        return false;
    }
    depth_files_.clear();
    rgb_files_.clear();
    largest_file_bytes_ = 0;
    for (std::size_t i = 0; i < count; ++i) {
        std::size_t depth_bytes = 0, rgb_bytes = 0;
        depth_files_.push_back(frame_file(path_, i, "depth"));
        rgb_files_.push_back(frame_file(path_, i, "rgb"));
        if (!check_png_header(depth_files_.back(), camera_, 16, 0, "16-bit greyscale depth", depth_bytes, why) ||
            !check_png_header(rgb_files_.back(), camera_, 8, 2, "8-bit RGB colour", rgb_bytes, why)) {
            why = why.substr(path_.size() + 1);  // the caller puts the folder in front
            return false;
        }
        largest_file_bytes_ = std::max({largest_file_bytes_, depth_bytes, rgb_bytes});
    }
    return true;
}

bool FixtureFolder::read_times(std::string &why) {
    const std::size_t count = depth_files_.size();
    times_us_.clear();
    struct stat s {};
    if (::stat((path_ + "/frames.csv").c_str(), &s) == 0 && !S_ISREG(s.st_mode)) {
        why = path_ + "/frames.csv: not a regular file";
        return false;
    }
    std::ifstream file(path_ + "/frames.csv");
    if (!file) {
        for (std::size_t i = 0; i < count; ++i) times_us_.push_back(std::llround(double(i) / camera_.rate_hz * 1e6));
        return true;
    }
    std::string line;
    // Python's csv module ends lines with "\r\n".
    const auto next_line = [&file, &line] {
        if (!std::getline(file, line)) return false;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return true;
    };
    if (!next_line() || line != "index,time_s") {
        why = path_ + "/frames.csv: the first line must be 'index,time_s'";
        return false;
    }
    for (std::size_t row = 0; next_line(); ++row) {
        if (line.empty()) continue;
        std::istringstream fields(line);
        long long index = -1;
        double time_s = -1.0;
        char comma = 0;
        const std::string where = path_ + "/frames.csv line " + std::to_string(row + 2);
        if (!(fields >> index >> comma >> time_s) || comma != ',' || !std::isfinite(time_s) || time_s < 0.0) {
            why = where + ": expected 'index,time_s' with a time of at least 0 s";
            return false;
        }
        if (index != static_cast<long long>(row)) {
            why = where + ": index " + std::to_string(index) + ", expected " + std::to_string(row);
            return false;
        }
        const std::uint64_t t_us = std::uint64_t(std::llround(time_s * 1e6));
        if (!times_us_.empty() && t_us <= times_us_.back()) {
            why = where + ": the time does not increase";
            return false;
        }
        times_us_.push_back(t_us);
    }
    if (times_us_.size() != count) {
        why = path_ + "/frames.csv: " + std::to_string(times_us_.size()) + " rows for " + std::to_string(count) +
              " frames";
        return false;
    }
    return true;
}

bool read_whole_file(const std::string &path, std::uint8_t *buffer, std::size_t capacity, std::size_t &size,
                     std::string &why) {
    const int fd = open_regular_file(path, why);
    if (fd < 0) return false;
    size = 0;
    for (;;) {
        if (size == capacity) {
            char probe;
            if (::read(fd, &probe, 1) == 0) break;
            ::close(fd);
            why = path + ": larger than when the fixture was opened";
            return false;
        }
        ssize_t got = ::read(fd, buffer + size, capacity - size);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            why = path + ": " + std::strerror(errno);
            ::close(fd);
            return false;
        }
        if (got == 0) break;
        size += std::size_t(got);
    }
    ::close(fd);
    return true;
}

}  // namespace amb::openni2
