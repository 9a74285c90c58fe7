// fuzz_input.hpp: what the fuzz targets share: reading a fuzzer's bytes as text, as parts split at NUL
// bytes, and as CAN frames; and failing loudly when a property of a parser does not hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <string>
#include <vector>

#include "devices/can/can_frame.hpp"

namespace amb::fuzz {

inline std::string text(const std::uint8_t *data, std::size_t size) {
    return std::string(reinterpret_cast<const char *>(data), size);
}

// The input split at its first `parts - 1` NUL bytes (missing parts are empty).
inline std::vector<std::string> parts(const std::uint8_t *data, std::size_t size, std::size_t count) {
    std::vector<std::string> out(count);
    std::size_t part = 0;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0 && part + 1 < count) {
            ++part;
            continue;
        }
        out[part].push_back(static_cast<char>(data[i]));
    }
    return out;
}

// The input as `count` parts, each but the last led by its length (2 bytes, little-endian; cut short at
// the input's end): for parts that may hold NUL bytes themselves (PNGs).
inline std::vector<std::string> sized_parts(const std::uint8_t *data, std::size_t size, std::size_t count) {
    std::vector<std::string> out(count);
    std::size_t at = 0;
    for (std::size_t part = 0; part < count && at < size; ++part) {
        std::size_t length = size - at;
        if (part + 1 < count) {
            length = at + 2 <= size ? std::size_t(data[at]) | std::size_t(data[at + 1]) << 8 : 0;
            at = std::min(at + 2, size);
            length = std::min(length, size - at);
        }
        out[part].assign(reinterpret_cast<const char *>(data + at), length);
        at += length;
    }
    return out;
}

// Reads CAN frames off the input, 13 bytes each: the SocketCAN identifier word (little-endian), the
// length byte (any value: a decoder must not trust it beyond 8) and 8 data bytes.
class FrameReader {
public:
    FrameReader(const std::uint8_t *data, std::size_t size) : data_(data), size_(size) {}
    bool next(host::can::CanFrame &frame) {
        if (size_ - at_ < kFrameBytes) return false;
        const std::uint8_t *p = data_ + at_;
        host::can::set_id_word(frame, std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
                                          std::uint32_t(p[3]) << 24);
        frame.len = p[4];
        for (int i = 0; i < 8; ++i) frame.data[i] = p[5 + i];
        at_ += kFrameBytes;
        return true;
    }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }

private:
    static constexpr std::size_t kFrameBytes = 13;
    const std::uint8_t *data_;
    std::size_t size_, at_ = 0;
};

// A property of a parser that failed: the fuzzer saves the input as a crash.
[[noreturn]] inline void property_failed(const char *target, const char *what) {
    std::fprintf(stderr, "fuzz %s: property failed: %s\n", target, what);
    std::abort();
}

}  // namespace amb::fuzz
