// pdo_mapping.cpp: PDO set-up writes and little-endian packing of mapped values.
#include "devices/canopen/301/pdo_mapping.hpp"

namespace amb::host::canopen {

int PdoMapping::byte_count() const {
    int bits = 0;
    for (int i = 0; i < entry_count; ++i) bits += entries[i].bits;
    return bits / 8;
}

std::size_t pdo_setup_writes(const PdoMapping &m, SdoWrite *writes, std::size_t capacity) {
    const std::uint16_t communication = static_cast<std::uint16_t>((m.transmit ? 0x1800 : 0x1400) + m.number - 1);
    const std::uint16_t mapping = static_cast<std::uint16_t>((m.transmit ? 0x1A00 : 0x1600) + m.number - 1);
    std::size_t n = 0;
    auto add = [&](std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t bytes) {
        if (n < capacity) writes[n++] = {index, sub, value, bytes};
    };
    add(communication, 1, m.cob_id | pdo_cob_invalid, 4);
    if (!m.enabled) return n;
    add(communication, 2, m.transmission_type, 1);
    add(mapping, 0, 0, 1);
    for (int i = 0; i < m.entry_count; ++i)
        add(mapping, static_cast<std::uint8_t>(i + 1),
            static_cast<std::uint32_t>(m.entries[i].index) << 16 | static_cast<std::uint32_t>(m.entries[i].sub) << 8 |
                m.entries[i].bits,
            4);
    add(mapping, 0, static_cast<std::uint32_t>(m.entry_count), 1);
    add(communication, 1, m.cob_id, 4);
    return n;
}

can::CanFrame pack_pdo(const PdoMapping &m, const std::uint32_t *values) {
    can::CanFrame frame;
    frame.id = m.cob_id;
    int at = 0;
    for (int i = 0; i < m.entry_count; ++i) {
        for (int b = 0; b < m.entries[i].bits / 8 && at < 8; ++b) frame.data[at++] = (values[i] >> (8 * b)) & 0xFF;
    }
    frame.len = static_cast<std::uint8_t>(at);
    return frame;
}

bool unpack_pdo(const PdoMapping &m, const can::CanFrame &frame, std::uint32_t *values) {
    if (frame.len != m.byte_count()) return false;
    int at = 0;
    for (int i = 0; i < m.entry_count; ++i) {
        std::uint32_t v = 0;
        for (int b = 0; b < m.entries[i].bits / 8; ++b) v |= static_cast<std::uint32_t>(frame.data[at++]) << (8 * b);
        values[i] = v;
    }
    return true;
}

}  // namespace amb::host::canopen
