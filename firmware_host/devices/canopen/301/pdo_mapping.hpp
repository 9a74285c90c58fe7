// pdo_mapping.hpp: process data objects (CiA 301 Sec. 7.2.2): which objects a PDO carries, the SDO
// writes that set a PDO up on a node (communication 0x1400/0x1800 + n - 1, mapping 0x1600/0x1A00 + n - 1,
// in the order Sec. 7.5.2.35 prescribes), and packing of the mapped values into the frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include "devices/can/can_frame.hpp"

namespace amb::host::canopen {

struct PdoEntry {
    std::uint16_t index = 0;
    std::uint8_t sub = 0;
    std::uint8_t bits = 0;   // 8, 16 or 32
};

// Transmission types (0x1800 sub 2): 1..240 = every n-th SYNC, 254/255 = event-driven.
inline constexpr std::uint8_t pdo_every_sync = 1;
inline constexpr std::uint8_t pdo_event_driven = 255;
inline constexpr std::uint32_t pdo_cob_invalid = 0x80000000u;  // COB-ID bit 31: PDO does not exist

struct PdoMapping {
    bool transmit = false;        // TPDO (node sends) or RPDO (node receives)
    int number = 1;               // 1..4
    std::uint32_t cob_id = 0;
    std::uint8_t transmission_type = pdo_event_driven;
    PdoEntry entries[8] = {};
    int entry_count = 0;          // 0 with enabled = false switches the PDO off
    bool enabled = true;

    int byte_count() const;
};

// One SDO expedited write of up to 4 bytes.
struct SdoWrite {
    std::uint16_t index = 0;
    std::uint8_t sub = 0;
    std::uint32_t value = 0;
    std::uint8_t bytes = 0;
};

inline constexpr std::size_t max_pdo_setup_writes = 14;

// The writes that configure mapping on a node: invalidate the PDO, set the transmission type, clear
// the mapping count, write each entry, set the count, then the valid COB-ID. Returns the number written.
std::size_t pdo_setup_writes(const PdoMapping &mapping, SdoWrite *writes, std::size_t capacity);

// Packs values (one per entry, in order) into a frame on mapping.cob_id.
can::CanFrame pack_pdo(const PdoMapping &mapping, const std::uint32_t *values);
// Unpacks a frame into values; false when its length differs from the mapping's.
bool unpack_pdo(const PdoMapping &mapping, const can::CanFrame &frame, std::uint32_t *values);

}  // namespace amb::host::canopen
