// pcapng_reader.cpp: walks the blocks of a pcapng file and decodes its SocketCAN packets.
#include "devices/can/pcapng_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace amb::host::can {

namespace {

constexpr std::uint32_t section_header_block = 0x0A0D0D0Au;
constexpr std::uint32_t interface_description_block = 1;
constexpr std::uint32_t simple_packet_block = 3;
constexpr std::uint32_t enhanced_packet_block = 6;
constexpr std::uint32_t byte_order_magic = 0x1A2B3C4Du;
constexpr std::uint16_t linktype_can_socketcan = 227;
constexpr std::uint16_t option_end = 0;
constexpr std::uint16_t option_if_tsresol = 9;

struct Interface {
    std::uint16_t link_type = 0;
    double seconds_per_tick = 1e-6;  // pcapng's default resolution: microseconds
};

class Reader {
public:
    Reader(const std::string &bytes, const std::string &file) : b_(bytes), file_(file) {}

    Status run(std::vector<CanFrame> &frames) {
        std::size_t at = 0;
        while (at < b_.size()) {
            if (b_.size() - at < 12) return fail(at, "truncated block header");
            const std::uint32_t raw_type = raw32(at);
            if (raw_type == section_header_block) {
                const std::uint32_t magic = raw32(at + 8);
                if (magic == byte_order_magic) swap_ = false;
                else if (magic == __builtin_bswap32(byte_order_magic)) swap_ = true;
                else return fail(at, "section header with an unknown byte-order magic");
                interfaces_.clear();
            } else if (!seen_section_) {
                return fail(at, "not a pcapng file (no section header block first)");
            }
            seen_section_ = true;
            const std::uint32_t type = u32(at), length = u32(at + 4);
            if (length < 12 || length % 4 || length > b_.size() - at) return fail(at, "bad block length");
            if (u32(at + length - 4) != length) return fail(at, "block length at its end differs");
            Status status;
            if (type == interface_description_block) status = interface(at, length);
            else if (type == enhanced_packet_block) status = enhanced_packet(at, length, frames);
            else if (type == simple_packet_block) status = simple_packet(at, length, frames);
            if (!status) return status;
            at += length;
        }
        if (!seen_section_) return fail(0, "empty file");
        return Status::ok();
    }

private:
    std::uint32_t raw32(std::size_t at) const {
        std::uint32_t v;
        std::memcpy(&v, b_.data() + at, 4);
        return v;
    }
    std::uint32_t u32(std::size_t at) const { return swap_ ? __builtin_bswap32(raw32(at)) : raw32(at); }
    std::uint16_t u16(std::size_t at) const {
        std::uint16_t v;
        std::memcpy(&v, b_.data() + at, 2);
        return swap_ ? __builtin_bswap16(v) : v;
    }
    std::uint8_t u8(std::size_t at) const { return static_cast<std::uint8_t>(b_[at]); }

    Status fail(std::size_t at, const std::string &what) const {
        return Status::error(Status::Code::invalid_argument, file_ + ": block at byte " + std::to_string(at) + ": " + what);
    }

    Status interface(std::size_t at, std::uint32_t length) {
        if (length < 20) return fail(at, "interface description too short");
        Interface i;
        i.link_type = u16(at + 8);
        for (std::size_t o = at + 16; o + 4 <= at + length - 4;) {
            const std::uint16_t code = u16(o), size = u16(o + 2);
            if (code == option_end) break;
            if (o + 4 + size > at + length - 4) return fail(at, "interface option runs past the block");
            if (code == option_if_tsresol && size >= 1) {
                const std::uint8_t r = u8(o + 4);
                i.seconds_per_tick = (r & 0x80) ? std::pow(2.0, -(r & 0x7F)) : std::pow(10.0, -(r & 0x7F));
            }
            o += 4 + (size + 3u) / 4u * 4u;
        }
        interfaces_.push_back(i);
        return Status::ok();
    }

    Status packet(std::size_t at, std::size_t data, std::uint32_t captured, const Interface &i, double time_s,
                  std::vector<CanFrame> &frames) {
        if (i.link_type != linktype_can_socketcan)
            return fail(at, "link type " + std::to_string(i.link_type) + " is not SocketCAN (227)");
        if (captured < 8) return fail(at, "packet of " + std::to_string(captured) + " bytes is not a can_frame");
        CanFrame frame;
        const std::uint32_t word = static_cast<std::uint32_t>(u8(data)) << 24 | static_cast<std::uint32_t>(u8(data + 1)) << 16 |
                                   static_cast<std::uint32_t>(u8(data + 2)) << 8 | u8(data + 3);  // big-endian
        set_id_word(frame, word);
        frame.len = u8(data + 4);
        if (frame.len > 8 || captured < 8u + frame.len)
            return fail(at, "can_frame with length " + std::to_string(frame.len) + " in " + std::to_string(captured) +
                                " captured bytes");
        for (int k = 0; k < frame.len; ++k) frame.data[k] = u8(data + 8 + k);
        frame.time_s = time_s;
        frames.push_back(frame);
        return Status::ok();
    }

    Status enhanced_packet(std::size_t at, std::uint32_t length, std::vector<CanFrame> &frames) {
        if (length < 32) return fail(at, "enhanced packet block too short");
        const std::uint32_t id = u32(at + 8);
        if (id >= interfaces_.size()) return fail(at, "packet of undeclared interface " + std::to_string(id));
        const std::uint64_t ticks = static_cast<std::uint64_t>(u32(at + 12)) << 32 | u32(at + 16);
        const std::uint32_t captured = u32(at + 20);
        if (std::uint64_t{28} + captured + 4 > length) return fail(at, "captured length runs past the block");
        return packet(at, at + 28, captured, interfaces_[id], ticks * interfaces_[id].seconds_per_tick, frames);
    }

    Status simple_packet(std::size_t at, std::uint32_t length, std::vector<CanFrame> &frames) {
        if (interfaces_.empty()) return fail(at, "simple packet before any interface description");
        if (length < 16) return fail(at, "simple packet block too short");
        const std::uint32_t captured = std::min<std::uint32_t>(u32(at + 8), length - 16);
        return packet(at, at + 12, captured, interfaces_[0], 0.0, frames);
    }

    const std::string &b_;
    const std::string &file_;
    bool swap_ = false;
    bool seen_section_ = false;
    std::vector<Interface> interfaces_;
};

}  // namespace

Status parse_pcapng_can(const std::string &bytes, const std::string &file, std::vector<CanFrame> &frames) {
    return Reader(bytes, file).run(frames);
}

Status read_pcapng_can(const std::string &path, std::vector<CanFrame> &frames) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Status::error(Status::Code::io_error, path + ": cannot be read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parse_pcapng_can(bytes.str(), path, frames);
}

}  // namespace amb::host::can
