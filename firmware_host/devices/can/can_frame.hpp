// can_frame.hpp: one classical CAN frame (CAN 2.0A/B, up to 8 data bytes) and its SocketCAN identifier word.
#pragma once

#include <array>
#include <cstdint>

namespace amb::host::can {

struct CanFrame {
    std::uint32_t id = 0;       // 11-bit (standard) or 29-bit (extended) identifier, without flags
    bool extended = false;
    bool rtr = false;           // remote transmission request
    bool error = false;         // a controller error report (SocketCAN error frame), see error_frame.hpp
    std::uint8_t len = 0;       // data bytes, 0..8
    std::array<std::uint8_t, 8> data{};
    double time_s = 0.0;        // receive time (seconds since the Unix epoch); 0 for a frame not received
};

// SocketCAN's 32-bit identifier word: the identifier plus its flags in the top three bits.
inline constexpr std::uint32_t id_word_extended_flag = 0x80000000u;
inline constexpr std::uint32_t id_word_rtr_flag = 0x40000000u;
inline constexpr std::uint32_t id_word_error_flag = 0x20000000u;

inline std::uint32_t id_word(const CanFrame &frame) {
    return (frame.extended ? (frame.id & 0x1FFFFFFFu) | id_word_extended_flag : frame.id & 0x7FFu) |
           (frame.rtr ? id_word_rtr_flag : 0u) | (frame.error ? id_word_error_flag : 0u);
}

inline void set_id_word(CanFrame &frame, std::uint32_t word) {
    frame.extended = (word & id_word_extended_flag) != 0;
    frame.rtr = (word & id_word_rtr_flag) != 0;
    frame.error = (word & id_word_error_flag) != 0;
    frame.id = word & (frame.extended || frame.error ? 0x1FFFFFFFu : 0x7FFu);
}

// Builds a standard data frame.
inline CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
    CanFrame frame;
    frame.id = id;
    for (std::uint8_t b : bytes) {
        if (frame.len == 8) break;
        frame.data[frame.len++] = b;
    }
    return frame;
}

}  // namespace amb::host::can
