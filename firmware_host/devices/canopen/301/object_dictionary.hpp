// object_dictionary.hpp: a node's object dictionary (CiA 301 Sec. 7.4), as a slave such as the
// simulated EPOS keeps it: a fixed table of entries, each an unsigned value of 1, 2 or 4 bytes or a
// byte string in caller memory, with its access rights and an optional check on every write.
#pragma once

#include <cstddef>
#include <cstdint>

namespace amb::host::canopen {

enum class Access : std::uint8_t { read_only, read_write, write_only };

struct OdEntry;
// Decides whether value may be written to entry: 0 to accept, or an SDO abort code to refuse.
using OdWriteCheck = std::uint32_t (*)(void *context, const OdEntry &entry, std::uint32_t value);

struct OdEntry {
    std::uint16_t index = 0;
    std::uint8_t sub = 0;
    std::uint8_t bytes = 4;          // 1, 2 or 4; 0 for a byte string
    Access access = Access::read_write;
    bool mappable = false;           // may be mapped into a PDO
    std::uint32_t value = 0;
    std::uint8_t *string = nullptr;  // byte strings: caller memory of string_capacity bytes
    std::size_t string_size = 0, string_capacity = 0;
    OdWriteCheck check = nullptr;
    void *check_context = nullptr;
};

class ObjectDictionary {
public:
    static constexpr std::size_t capacity = 160;

    // Adds an entry (returns it to adjust further), or nullptr when the table is full.
    OdEntry *add(std::uint16_t index, std::uint8_t sub, std::uint8_t bytes, Access access, std::uint32_t value,
                 bool mappable = false);
    OdEntry *add_string(std::uint16_t index, std::uint8_t sub, Access access, std::uint8_t *buffer,
                        std::size_t size, std::size_t capacity);

    OdEntry *find(std::uint16_t index, std::uint8_t sub);
    const OdEntry *find(std::uint16_t index, std::uint8_t sub) const;
    bool has_index(std::uint16_t index) const;

    std::uint32_t get(std::uint16_t index, std::uint8_t sub) const;
    // Sets a value without access or range checks (the device's own side).
    void set(std::uint16_t index, std::uint8_t sub, std::uint32_t value);

    // SDO access: 0 or the abort code. read copies at most capacity bytes (size gets the full size).
    std::uint32_t read(std::uint16_t index, std::uint8_t sub, std::uint8_t *out, std::size_t capacity,
                       std::size_t &size) const;
    std::uint32_t write(std::uint16_t index, std::uint8_t sub, const std::uint8_t *data, std::size_t size);

    void clear() { count_ = 0; }

private:
    OdEntry entries_[capacity];
    std::size_t count_ = 0;
};

}  // namespace amb::host::canopen
