// sdo_protocol.hpp: the command byte of SDO frames (CiA 301 Sec. 7.2.4.3), shared by client, server and
// decoder. Byte 0 holds the command specifier in bits 7..5; the meaning of bits 4..0 depends on it.
#pragma once

#include <cstdint>

namespace amb::host::canopen::sdo {

// Client command specifiers (master to node).
inline constexpr std::uint8_t ccs_download_segment = 0;
inline constexpr std::uint8_t ccs_initiate_download = 1;
inline constexpr std::uint8_t ccs_initiate_upload = 2;
inline constexpr std::uint8_t ccs_upload_segment = 3;
// Server command specifiers (node to master).
inline constexpr std::uint8_t scs_upload_segment = 0;
inline constexpr std::uint8_t scs_download_segment = 1;
inline constexpr std::uint8_t scs_initiate_upload = 2;
inline constexpr std::uint8_t scs_initiate_download = 3;
// Either direction.
inline constexpr std::uint8_t cs_abort = 4;

inline std::uint8_t specifier(std::uint8_t command) { return command >> 5; }
inline constexpr std::uint8_t toggle_bit = 0x10;
// Initiate: e (expedited), s (size indicated), n (unused bytes of an expedited transfer, bits 3..2).
inline constexpr std::uint8_t expedited_bit = 0x02;
inline constexpr std::uint8_t size_bit = 0x01;
inline int expedited_unused(std::uint8_t command) { return (command >> 2) & 3; }
// Segment: n (unused bytes of the 7, bits 3..1), c (last segment, bit 0).
inline int segment_unused(std::uint8_t command) { return (command >> 1) & 7; }
inline constexpr std::uint8_t last_segment_bit = 0x01;

}  // namespace amb::host::canopen::sdo
