// drive_state.cpp: statusword decoding and controlword transitions of the CiA 402 state machine.
#include "devices/canopen/402/drive_state.hpp"

namespace amb::host::canopen::cia402 {

const char *drive_state_name(DriveState state) {
    switch (state) {
    case DriveState::not_ready_to_switch_on: return "not ready to switch on";
    case DriveState::switch_on_disabled: return "switch on disabled";
    case DriveState::ready_to_switch_on: return "ready to switch on";
    case DriveState::switched_on: return "switched on";
    case DriveState::operation_enabled: return "operation enabled";
    case DriveState::quick_stop_active: return "quick stop active";
    case DriveState::fault_reaction_active: return "fault reaction active";
    case DriveState::fault: return "fault";
    default: return "unknown";
    }
}

DriveState state_from_statusword(std::uint16_t sw) {
    if ((sw & 0x4F) == 0x00) return DriveState::not_ready_to_switch_on;
    if ((sw & 0x4F) == 0x40) return DriveState::switch_on_disabled;
    if ((sw & 0x6F) == 0x21) return DriveState::ready_to_switch_on;
    if ((sw & 0x6F) == 0x23) return DriveState::switched_on;
    if ((sw & 0x6F) == 0x27) return DriveState::operation_enabled;
    if ((sw & 0x6F) == 0x07) return DriveState::quick_stop_active;
    if ((sw & 0x4F) == 0x0F) return DriveState::fault_reaction_active;
    if ((sw & 0x4F) == 0x08) return DriveState::fault;
    return DriveState::unknown;
}

std::uint16_t statusword_bits(DriveState state) {
    switch (state) {
    case DriveState::not_ready_to_switch_on: return 0x0000;
    case DriveState::switch_on_disabled: return 0x0040;
    case DriveState::ready_to_switch_on: return 0x0021;
    case DriveState::switched_on: return 0x0023;
    case DriveState::operation_enabled: return 0x0027;
    case DriveState::quick_stop_active: return 0x0007;
    case DriveState::fault_reaction_active: return 0x000F;
    case DriveState::fault: return 0x0008;
    default: return 0x0000;
    }
}

std::uint16_t controlword_towards_enabled(DriveState state) {
    switch (state) {
    case DriveState::switch_on_disabled: return cw_shutdown;         // transition 2
    case DriveState::ready_to_switch_on: return cw_switch_on;        // transition 3
    case DriveState::switched_on: return cw_enable_operation;        // transition 4
    case DriveState::operation_enabled: return cw_enable_operation;  // stay
    case DriveState::quick_stop_active: return cw_disable_voltage;   // transition 12, then 2..4
    default: return cw_disable_voltage;                              // wait (fault: needs a reset)
    }
}

DriveState next_state(DriveState state, std::uint16_t cw, bool fault_reset_edge) {
    const bool enable_voltage = cw & 0x0002, quick_stop = cw & 0x0004, switch_on = cw & 0x0001,
               enable_operation = cw & 0x0008;
    const bool shutdown = enable_voltage && quick_stop && !switch_on;
    const bool switch_on_cmd = enable_voltage && quick_stop && switch_on && !enable_operation;
    const bool enable_cmd = enable_voltage && quick_stop && switch_on && enable_operation;
    const bool quick_stop_cmd = enable_voltage && !quick_stop;
    switch (state) {
    case DriveState::not_ready_to_switch_on: return DriveState::switch_on_disabled;  // transition 1
    case DriveState::switch_on_disabled:
        return shutdown ? DriveState::ready_to_switch_on : state;  // 2
    case DriveState::ready_to_switch_on:
        if (!enable_voltage || quick_stop_cmd) return DriveState::switch_on_disabled;  // 7
        if (switch_on_cmd || enable_cmd) return DriveState::switched_on;             // 3
        return state;
    case DriveState::switched_on:
        if (!enable_voltage || quick_stop_cmd) return DriveState::switch_on_disabled;  // 10
        if (shutdown) return DriveState::ready_to_switch_on;                          // 6
        if (enable_cmd) return DriveState::operation_enabled;                         // 4
        return state;
    case DriveState::operation_enabled:
        if (!enable_voltage) return DriveState::switch_on_disabled;  // 9
        if (quick_stop_cmd) return DriveState::quick_stop_active;    // 11
        if (shutdown) return DriveState::ready_to_switch_on;         // 8
        if (switch_on_cmd) return DriveState::switched_on;           // 5
        return state;
    case DriveState::quick_stop_active:
        if (!enable_voltage) return DriveState::switch_on_disabled;  // 12
        return state;
    case DriveState::fault_reaction_active: return DriveState::fault;  // 14
    case DriveState::fault:
        return fault_reset_edge ? DriveState::switch_on_disabled : state;  // 15
    default: return state;
    }
}

}  // namespace amb::host::canopen::cia402
