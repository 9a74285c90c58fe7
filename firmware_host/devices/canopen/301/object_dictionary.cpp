// object_dictionary.cpp: lookup, access rights and size checks of SDO reads and writes.
#include "devices/canopen/301/object_dictionary.hpp"

#include <cstring>

#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/sdo_abort.hpp"

namespace amb::host::canopen {

OdEntry *ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, std::uint8_t bytes, Access access,
                               std::uint32_t value, bool mappable) {
    if (count_ == capacity) return nullptr;
    OdEntry &e = entries_[count_++];
    e = OdEntry{};
    e.index = index, e.sub = sub, e.bytes = bytes, e.access = access, e.value = value, e.mappable = mappable;
    return &e;
}

OdEntry *ObjectDictionary::add_string(std::uint16_t index, std::uint8_t sub, Access access, std::uint8_t *buffer,
                                      std::size_t size, std::size_t capacity) {
    OdEntry *e = add(index, sub, 0, access, 0);
    if (e) e->string = buffer, e->string_size = size, e->string_capacity = capacity;
    return e;
}

OdEntry *ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) {
    for (std::size_t i = 0; i < count_; ++i)
        if (entries_[i].index == index && entries_[i].sub == sub) return &entries_[i];
    return nullptr;
}

const OdEntry *ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) const {
    return const_cast<ObjectDictionary *>(this)->find(index, sub);
}

bool ObjectDictionary::has_index(std::uint16_t index) const {
    for (std::size_t i = 0; i < count_; ++i)
        if (entries_[i].index == index) return true;
    return false;
}

std::uint32_t ObjectDictionary::get(std::uint16_t index, std::uint8_t sub) const {
    const OdEntry *e = find(index, sub);
    return e ? e->value : 0;
}

void ObjectDictionary::set(std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
    if (OdEntry *e = find(index, sub)) e->value = value;
}

std::uint32_t ObjectDictionary::read(std::uint16_t index, std::uint8_t sub, std::uint8_t *out, std::size_t capacity,
                                     std::size_t &size) const {
    const OdEntry *e = find(index, sub);
    if (!e) return has_index(index) ? sdo_abort_no_subindex : sdo_abort_no_object;
    if (e->access == Access::write_only) return sdo_abort_write_only;
    if (e->bytes == 0) {
        size = e->string_size;
        std::memcpy(out, e->string, size < capacity ? size : capacity);
        return 0;
    }
    size = e->bytes;
    std::uint8_t bytes[4];
    put_u32(bytes, e->value);
    std::memcpy(out, bytes, size < capacity ? size : capacity);
    return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t index, std::uint8_t sub, const std::uint8_t *data, std::size_t size) {
    OdEntry *e = find(index, sub);
    if (!e) return has_index(index) ? sdo_abort_no_subindex : sdo_abort_no_object;
    if (e->access == Access::read_only) return sdo_abort_read_only;
    if (e->bytes == 0) {
        if (size > e->string_capacity) return sdo_abort_length_high;
        std::memcpy(e->string, data, size);
        e->string_size = size;
        return 0;
    }
    if (size != e->bytes) return size > e->bytes ? sdo_abort_length_high : sdo_abort_length_low;
    std::uint8_t bytes[4] = {};
    std::memcpy(bytes, data, size);
    const std::uint32_t value = get_u32(bytes);
    if (e->check) {
        const std::uint32_t refused = e->check(e->check_context, *e, value);
        if (refused) return refused;
    }
    e->value = value;
    return 0;
}

}  // namespace amb::host::canopen
