// cob_id.hpp: the CANopen predefined connection set (CiA 301 Sec. 7.3.3): which identifier carries
// which service for which node, and little-endian packing of object values into frames.
#pragma once

#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::canopen {

inline constexpr std::uint32_t cob_nmt = 0x000;
inline constexpr std::uint32_t cob_sync = 0x080;
inline constexpr std::uint32_t cob_emcy = 0x080;       // + node ID
inline constexpr std::uint32_t cob_tpdo1 = 0x180;      // + node ID; TPDO n at 0x180 + 0x100 (n - 1)
inline constexpr std::uint32_t cob_rpdo1 = 0x200;      // + node ID; RPDO n at 0x200 + 0x100 (n - 1)
inline constexpr std::uint32_t cob_sdo_tx = 0x580;     // + node ID: server (node) to client (master)
inline constexpr std::uint32_t cob_sdo_rx = 0x600;     // + node ID: client (master) to server (node)
inline constexpr std::uint32_t cob_heartbeat = 0x700;  // + node ID, also the boot-up message

inline constexpr int max_node_id = 127;

inline std::uint32_t tpdo_cob(int pdo_number, int node) { return cob_tpdo1 + 0x100u * (pdo_number - 1) + node; }
inline std::uint32_t rpdo_cob(int pdo_number, int node) { return cob_rpdo1 + 0x100u * (pdo_number - 1) + node; }

inline std::uint32_t get_u32(const std::uint8_t *p) {
    return p[0] | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
           static_cast<std::uint32_t>(p[3]) << 24;
}
inline std::uint16_t get_u16(const std::uint8_t *p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }
inline void put_u32(std::uint8_t *p, std::uint32_t v) {
    p[0] = v & 0xFF, p[1] = (v >> 8) & 0xFF, p[2] = (v >> 16) & 0xFF, p[3] = (v >> 24) & 0xFF;
}
inline void put_u16(std::uint8_t *p, std::uint16_t v) { p[0] = v & 0xFF, p[1] = v >> 8; }

}  // namespace amb::host::canopen
