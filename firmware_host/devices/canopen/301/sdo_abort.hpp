// sdo_abort.hpp: SDO abort codes (CiA 301 Sec. 7.2.4.3.17) and what they mean.
#pragma once

#include <cstdint>

namespace amb::host::canopen {

inline constexpr std::uint32_t sdo_abort_toggle = 0x05030000;
inline constexpr std::uint32_t sdo_abort_timeout = 0x05040000;
inline constexpr std::uint32_t sdo_abort_command = 0x05040001;
inline constexpr std::uint32_t sdo_abort_out_of_memory = 0x05040005;
inline constexpr std::uint32_t sdo_abort_unsupported_access = 0x06010000;
inline constexpr std::uint32_t sdo_abort_write_only = 0x06010001;
inline constexpr std::uint32_t sdo_abort_read_only = 0x06010002;
inline constexpr std::uint32_t sdo_abort_no_object = 0x06020000;
inline constexpr std::uint32_t sdo_abort_not_mappable = 0x06040041;
inline constexpr std::uint32_t sdo_abort_pdo_length = 0x06040042;
inline constexpr std::uint32_t sdo_abort_hardware = 0x06060000;
inline constexpr std::uint32_t sdo_abort_length = 0x06070010;
inline constexpr std::uint32_t sdo_abort_length_high = 0x06070012;
inline constexpr std::uint32_t sdo_abort_length_low = 0x06070013;
inline constexpr std::uint32_t sdo_abort_no_subindex = 0x06090011;
inline constexpr std::uint32_t sdo_abort_value_range = 0x06090030;
inline constexpr std::uint32_t sdo_abort_value_high = 0x06090031;
inline constexpr std::uint32_t sdo_abort_value_low = 0x06090032;
inline constexpr std::uint32_t sdo_abort_general = 0x08000000;
inline constexpr std::uint32_t sdo_abort_device_state = 0x08000022;

// The specification's meaning of an abort code, e.g. "object does not exist in the object dictionary";
// "unknown abort code" for codes it does not list.
const char *sdo_abort_text(std::uint32_t code);

}  // namespace amb::host::canopen
