// drive_state.hpp: the CiA 402 drive state machine (CiA 402-2 Sec. 6.2): the states a statusword
// (0x6041) shows, the controlword (0x6040) commands that move between them, and the profile position
// bits both words carry.
#pragma once

#include <cstdint>

namespace amb::host::canopen::cia402 {

enum class DriveState {
    not_ready_to_switch_on,
    switch_on_disabled,
    ready_to_switch_on,
    switched_on,
    operation_enabled,
    quick_stop_active,
    fault_reaction_active,
    fault,
    unknown,
};

const char *drive_state_name(DriveState state);

// Statusword bits 0..3, 5, 6 identify the state (Table 30 of CiA 402-2).
DriveState state_from_statusword(std::uint16_t statusword);
// The statusword bits of a state (as a drive reports it).
std::uint16_t statusword_bits(DriveState state);

// Controlword commands (bits 0..3 and 7).
inline constexpr std::uint16_t cw_disable_voltage = 0x0000;
inline constexpr std::uint16_t cw_quick_stop = 0x0002;
inline constexpr std::uint16_t cw_shutdown = 0x0006;
inline constexpr std::uint16_t cw_switch_on = 0x0007;
inline constexpr std::uint16_t cw_enable_operation = 0x000F;
inline constexpr std::uint16_t cw_fault_reset = 0x0080;   // acts on its rising edge

// Profile position mode (0x6060 = 1) bits.
inline constexpr std::int8_t mode_profile_position = 1;
inline constexpr std::uint16_t cw_new_set_point = 0x0010;       // bit 4: take the target (rising edge)
inline constexpr std::uint16_t cw_change_immediately = 0x0020;  // bit 5: replace the set-point in progress
inline constexpr std::uint16_t cw_relative = 0x0040;            // bit 6: target relative to the present one
inline constexpr std::uint16_t cw_halt = 0x0100;                // bit 8
inline constexpr std::uint16_t sw_fault = 0x0008;               // bit 3
inline constexpr std::uint16_t sw_warning = 0x0080;             // bit 7
inline constexpr std::uint16_t sw_remote = 0x0200;              // bit 9
inline constexpr std::uint16_t sw_target_reached = 0x0400;      // bit 10
inline constexpr std::uint16_t sw_set_point_acknowledge = 0x1000;  // bit 12
inline constexpr std::uint16_t sw_following_error = 0x2000;     // bit 13

// The command a master sends from state to get one step nearer operation enabled; a fault needs a
// fault reset (a rising edge of cw_fault_reset) first, which this never sends.
std::uint16_t controlword_towards_enabled(DriveState state);

// Applies a controlword to a drive in state (what the drive does, transitions 2..16); fault states are
// left only by a rising edge of bit 7, which the caller detects.
DriveState next_state(DriveState state, std::uint16_t controlword, bool fault_reset_edge);

}  // namespace amb::host::canopen::cia402
