// simulated_epos.cpp: the simulated EPOS's object dictionary, services and drive.
#include "devices/epos/simulated_epos.hpp"

#include <cmath>
#include <cstring>

#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/emcy.hpp"
#include "devices/canopen/301/pdo_mapping.hpp"
#include "devices/canopen/301/sdo_abort.hpp"

namespace amb::host::epos {

using namespace canopen;
namespace c402 = canopen::cia402;

namespace {
constexpr std::uint32_t epos_device_type = 0x00020192;  // CiA 402 servo drive, as the real EPOS reports
constexpr char device_name[] = "EPOS 24/5 (simulated)";
constexpr std::uint16_t od_controlword = 0x6040, od_statusword = 0x6041, od_mode = 0x6060, od_mode_display = 0x6061,
                        od_position_actual = 0x6064, od_target = 0x607A, od_profile_velocity = 0x6081,
                        od_profile_acceleration = 0x6083, od_profile_deceleration = 0x6084,
                        od_quick_stop_deceleration = 0x6085, od_error_code = 0x603F, od_error_register = 0x1001;
}  // namespace

void SimulatedEpos::init(const SimulatedEposConfig &config, double now_s) {
    config_ = config;
    own_motor_ = ProfileMotor(config.true_position_ticks, now_s);
    motor().advance_to(now_s);
    silent_ = false;
    sdo_delay_s_ = 0.0;
    refused_index_ = 0;
    nmt_ = NmtState::boot_up;
    next_heartbeat_s_ = 1e300;
    // The own motor's encoder reads zero at power-on; an outside motor's positions are already the
    // encoder's count since power-on (the joint model knows where that zero is).
    zero_ticks_ = config.motor ? 0.0 : motor().position_ticks();
    target_ticks_ = motor().position_ticks();
    build_object_dictionary();
    state_ = c402::DriveState::not_ready_to_switch_on;
}

void SimulatedEpos::build_object_dictionary() {
    const int id = config_.node;
    od_.clear();
    od_.add(0x1000, 0, 4, Access::read_only, epos_device_type);
    od_.add(od_error_register, 0, 1, Access::read_only, 0);
    std::memcpy(device_name_, device_name, sizeof device_name - 1);
    od_.add_string(0x1008, 0, Access::read_only, device_name_, sizeof device_name - 1, sizeof device_name_);
    od_.add(0x1017, 0, 2, Access::read_write, 0);
    od_.add(0x1018, 0, 1, Access::read_only, 4);
    od_.add(0x1018, 1, 4, Access::read_only, 0x000000FB);  // vendor: Maxon motor
    od_.add(0x1018, 2, 4, Access::read_only, 0x20000000);
    od_.add(0x1018, 3, 4, Access::read_only, 0x00010000);
    od_.add(0x1018, 4, 4, Access::read_only, 0x00000000u + static_cast<std::uint32_t>(id));
    for (int n = 0; n < 4; ++n) {
        const auto rx = static_cast<std::uint16_t>(0x1400 + n), rx_map = static_cast<std::uint16_t>(0x1600 + n);
        const auto tx = static_cast<std::uint16_t>(0x1800 + n), tx_map = static_cast<std::uint16_t>(0x1A00 + n);
        od_.add(rx, 0, 1, Access::read_only, 2);
        od_.add(rx, 1, 4, Access::read_write, rpdo_cob(n + 1, id) | (n == 0 ? 0 : pdo_cob_invalid));
        od_.add(rx, 2, 1, Access::read_write, pdo_event_driven);
        od_.add(tx, 0, 1, Access::read_only, 5);
        od_.add(tx, 1, 4, Access::read_write, tpdo_cob(n + 1, id) | (n == 0 ? 0 : pdo_cob_invalid));
        od_.add(tx, 2, 1, Access::read_write, n == 0 ? pdo_every_sync : pdo_event_driven);
        od_.add(tx, 3, 2, Access::read_write, 0);
        od_.add(tx, 5, 2, Access::read_write, 0);
        for (const std::uint16_t map : {rx_map, tx_map}) {
            OdEntry *count = od_.add(map, 0, 1, Access::read_write, 0);
            count->check = check_pdo_mapping, count->check_context = this;
            for (std::uint8_t s = 1; s <= 8; ++s) {
                OdEntry *e = od_.add(map, s, 4, Access::read_write, 0);
                e->check = check_pdo_mapping, e->check_context = this;
            }
        }
    }
    // Default mappings: RPDO1 controlword, TPDO1 statusword (EPOS factory settings map more).
    od_.set(0x1600, 1, 0x60400010), od_.set(0x1600, 0, 1);
    od_.set(0x1A00, 1, 0x60410010), od_.set(0x1A00, 0, 1);
    od_.add(od_error_code, 0, 2, Access::read_only, 0);
    od_.add(od_controlword, 0, 2, Access::read_write, 0, true);
    od_.add(od_statusword, 0, 2, Access::read_only, 0, true);
    OdEntry *mode = od_.add(od_mode, 0, 1, Access::read_write, 0, true);
    mode->check = check_mode, mode->check_context = this;
    od_.add(od_mode_display, 0, 1, Access::read_only, 0, true);
    od_.add(od_position_actual, 0, 4, Access::read_only, 0, true);
    od_.add(0x6065, 0, 4, Access::read_write, 2000);  // following error window
    od_.add(0x6067, 0, 4, Access::read_write, static_cast<std::uint32_t>(config_.position_window_ticks));
    od_.add(od_target, 0, 4, Access::read_write, 0, true);
    od_.add(od_profile_velocity, 0, 4, Access::read_write, 1000, true);
    od_.add(od_profile_acceleration, 0, 4, Access::read_write, 10000, true);
    od_.add(od_profile_deceleration, 0, 4, Access::read_write, 10000, true);
    od_.add(od_quick_stop_deceleration, 0, 4, Access::read_write, 10000, true);
    od_.add(0x6502, 0, 4, Access::read_only, 0x00000001);  // supported drive modes: profile position
    sdo_.init(od_, config_.node);
}

std::uint32_t SimulatedEpos::check_mode(void *, const OdEntry &, std::uint32_t value) {
    return static_cast<std::int8_t>(value) == c402::mode_profile_position ? 0 : sdo_abort_value_range;
}

std::uint32_t SimulatedEpos::check_pdo_mapping(void *self_pointer, const OdEntry &entry, std::uint32_t value) {
    auto *self = static_cast<SimulatedEpos *>(self_pointer);
    const bool transmit = entry.index >= 0x1A00;
    const std::uint16_t communication = static_cast<std::uint16_t>(entry.index - (transmit ? 0x1A00 : 0x1600) +
                                                                   (transmit ? 0x1800 : 0x1400));
    // Sec. 7.5.2.35: a mapping may change only while its PDO is invalid.
    if (!(self->od_.get(communication, 1) & pdo_cob_invalid)) return sdo_abort_unsupported_access;
    if (entry.sub == 0) {
        if (value > 8) return sdo_abort_value_high;
        int bits = 0;
        for (std::uint8_t s = 1; s <= value; ++s) bits += self->od_.get(entry.index, s) & 0xFF;
        return bits > 64 ? sdo_abort_pdo_length : 0;
    }
    const OdEntry *mapped = self->od_.find(static_cast<std::uint16_t>(value >> 16), (value >> 8) & 0xFF);
    if (!mapped || !mapped->mappable || mapped->bytes * 8u != (value & 0xFF)) return sdo_abort_not_mappable;
    return 0;
}

std::int32_t SimulatedEpos::position_actual() const {
    return static_cast<std::int32_t>(std::lround(motor().position_ticks() - zero_ticks_));
}

std::uint16_t SimulatedEpos::statusword() const {
    std::uint16_t sw = c402::statusword_bits(state_) | c402::sw_remote;
    if (target_reached_) sw |= c402::sw_target_reached;
    if (set_point_acknowledged_) sw |= c402::sw_set_point_acknowledge;
    if (following_error_) sw |= c402::sw_following_error;
    return sw;
}

void SimulatedEpos::send(const can::CanFrame &frame, double now_s, FrameOutbox &out, double extra_delay_s) {
    if (!silent_) out.push(frame, now_s + config_.response_time_s + extra_delay_s);
}

void SimulatedEpos::boot(double now_s, FrameOutbox &out, Reset reset) {
    if (reset != Reset::communication) {
        build_object_dictionary();
        state_ = c402::DriveState::switch_on_disabled;  // after the automatic transitions 0 and 1
        moving_ = false;
        motor().hold();
        // Incremental encoder: after a reset counting restarts from zero where the motor is (at power-on
        // the zero is where init() put it).
        if (reset == Reset::application) zero_ticks_ = motor().position_ticks();
        target_ticks_ = motor().position_ticks();
        target_reached_ = true, set_point_acknowledged_ = false, following_error_ = false;
        last_controlword_ = 0;
    } else {
        // Communication reset: the communication objects return to their defaults.
        const std::uint32_t heartbeat = 0;
        od_.set(0x1017, 0, heartbeat);
        for (int n = 0; n < 4; ++n) {
            od_.set(static_cast<std::uint16_t>(0x1400 + n), 1, rpdo_cob(n + 1, config_.node) | (n == 0 ? 0 : pdo_cob_invalid));
            od_.set(static_cast<std::uint16_t>(0x1800 + n), 1, tpdo_cob(n + 1, config_.node) | (n == 0 ? 0 : pdo_cob_invalid));
        }
    }
    nmt_ = NmtState::pre_operational;
    for (int &c : sync_counter_) c = 0;
    next_heartbeat_s_ = 1e300;
    send(can::make_frame(cob_heartbeat + config_.node, {0x00}), now_s, out);  // boot-up
}

void SimulatedEpos::reboot(double now_s, FrameOutbox &out) { boot(now_s, out, Reset::application); }

void SimulatedEpos::on_nmt(const can::CanFrame &f, double now_s, FrameOutbox &out) {
    if (f.len != 2 || (f.data[1] != 0 && f.data[1] != config_.node)) return;
    switch (static_cast<NmtCommand>(f.data[0])) {
    case NmtCommand::start: nmt_ = NmtState::operational; break;
    case NmtCommand::stop: nmt_ = NmtState::stopped; break;
    case NmtCommand::enter_pre_operational: nmt_ = NmtState::pre_operational; break;
    case NmtCommand::reset_node: boot(now_s, out, Reset::application); break;
    case NmtCommand::reset_communication: boot(now_s, out, Reset::communication); break;
    }
}

void SimulatedEpos::on_sync(double now_s, FrameOutbox &out) {
    if (nmt_ != NmtState::operational) return;
    od_.set(od_statusword, 0, statusword());
    od_.set(od_position_actual, 0, static_cast<std::uint32_t>(position_actual()));
    for (int n = 0; n < 4; ++n) {
        const std::uint32_t cob = od_.get(static_cast<std::uint16_t>(0x1800 + n), 1);
        const std::uint32_t type = od_.get(static_cast<std::uint16_t>(0x1800 + n), 2);
        if ((cob & pdo_cob_invalid) || type == 0 || type > 240) continue;
        if (++sync_counter_[n] < static_cast<int>(type)) continue;
        sync_counter_[n] = 0;
        PdoMapping m;
        m.cob_id = cob & 0x7FF;
        const auto map = static_cast<std::uint16_t>(0x1A00 + n);
        m.entry_count = static_cast<int>(od_.get(map, 0));
        std::uint32_t values[8];
        for (int i = 0; i < m.entry_count; ++i) {
            const std::uint32_t e = od_.get(map, static_cast<std::uint8_t>(i + 1));
            m.entries[i] = {static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8), static_cast<std::uint8_t>(e)};
            values[i] = od_.get(m.entries[i].index, m.entries[i].sub);
        }
        send(pack_pdo(m, values), now_s, out);
    }
}

void SimulatedEpos::on_rpdo(const can::CanFrame &f) {
    if (nmt_ != NmtState::operational) return;
    for (int n = 0; n < 4; ++n) {
        const std::uint32_t cob = od_.get(static_cast<std::uint16_t>(0x1400 + n), 1);
        if ((cob & pdo_cob_invalid) || (cob & 0x7FF) != f.id) continue;
        PdoMapping m;
        const auto map = static_cast<std::uint16_t>(0x1600 + n);
        m.entry_count = static_cast<int>(od_.get(map, 0));
        for (int i = 0; i < m.entry_count; ++i) {
            const std::uint32_t e = od_.get(map, static_cast<std::uint8_t>(i + 1));
            m.entries[i] = {static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8), static_cast<std::uint8_t>(e)};
        }
        std::uint32_t values[8];
        if (!unpack_pdo(m, f, values)) return;  // a PDO of the wrong length is ignored (EMCY 0x8210 on EPOS)
        for (int i = 0; i < m.entry_count; ++i) od_.set(m.entries[i].index, m.entries[i].sub, values[i]);
    }
}

void SimulatedEpos::on_frame(const can::CanFrame &f, double now_s, FrameOutbox &out) {
    if (silent_ || f.extended || f.error) return;
    if (f.id == cob_nmt) return on_nmt(f, now_s, out);
    if (nmt_ == NmtState::boot_up) return;
    if (f.id == cob_sync) return on_sync(now_s, out);
    if (f.id == cob_sdo_rx + static_cast<std::uint32_t>(config_.node)) {
        if (nmt_ == NmtState::stopped) return;
        const std::uint16_t index = get_u16(f.data.data() + 1);
        can::CanFrame response;
        if (refused_code_ && index == refused_index_ && f.len == 8 && (f.data[0] >> 5) != 4) {
            response = can::make_frame(cob_sdo_tx + config_.node, {0x80, f.data[1], f.data[2], f.data[3], 0, 0, 0, 0});
            put_u32(response.data.data() + 4, refused_code_);
            return send(response, now_s, out, sdo_delay_s_);
        }
        if (sdo_.on_request(f, response)) send(response, now_s, out, sdo_delay_s_);
        return;
    }
    on_rpdo(f);
}

void SimulatedEpos::enter_fault(std::uint16_t error_code, double now_s, FrameOutbox &out) {
    state_ = c402::DriveState::fault;
    moving_ = false;
    motor().hold();
    od_.set(od_error_code, 0, error_code);
    od_.set(od_error_register, 0, 0x01 | ((error_code >> 12) == 2 ? 0x02 : 0) | ((error_code >> 12) == 3 ? 0x04 : 0));
    Emergency e;
    e.node = config_.node;
    e.error_code = error_code;
    e.error_register = static_cast<std::uint8_t>(od_.get(od_error_register, 0));
    if (nmt_ != NmtState::stopped) send(emergency_frame(e), now_s, out);
}

void SimulatedEpos::inject_fault(std::uint16_t error_code, double now_s, FrameOutbox &out) {
    if (error_code == 0x8611) following_error_ = true;
    enter_fault(error_code, now_s, out);
}

void SimulatedEpos::apply_controlword(double now_s, FrameOutbox &out) {
    const auto cw = static_cast<std::uint16_t>(od_.get(od_controlword, 0));
    const bool reset_edge = (cw & c402::cw_fault_reset) && !(last_controlword_ & c402::cw_fault_reset);
    const c402::DriveState before = state_;
    state_ = c402::next_state(state_, cw, reset_edge);
    if (before == c402::DriveState::fault && state_ != c402::DriveState::fault) {
        od_.set(od_error_code, 0, 0);
        od_.set(od_error_register, 0, 0);
        following_error_ = false;
        Emergency e;
        e.node = config_.node;  // error reset
        send(emergency_frame(e), now_s, out);
    }
    if (state_ == c402::DriveState::operation_enabled && static_cast<std::int8_t>(od_.get(od_mode_display, 0)) ==
                                                             c402::mode_profile_position) {
        const bool new_set_point = (cw & c402::cw_new_set_point) && !(last_controlword_ & c402::cw_new_set_point);
        if (new_set_point && !set_point_acknowledged_) {
            const auto target = static_cast<std::int32_t>(od_.get(od_target, 0));
            target_ticks_ = (cw & c402::cw_relative) ? target_ticks_ + target : zero_ticks_ + target;
            moving_ = true;
            target_reached_ = false;
            set_point_acknowledged_ = true;
        }
    }
    if (!(cw & c402::cw_new_set_point)) set_point_acknowledged_ = false;
    last_controlword_ = cw;
}

void SimulatedEpos::process(double now_s, FrameOutbox &out) {
    motor().advance_to(now_s);
    if (nmt_ == NmtState::boot_up) {
        boot(now_s, out, Reset::power_on);  // initialisation ends with the boot-up message
        return;
    }
    od_.set(od_mode_display, 0, od_.get(od_mode, 0));
    apply_controlword(now_s, out);
    const bool enabled = state_ == c402::DriveState::operation_enabled;
    const bool halted = od_.get(od_controlword, 0) & c402::cw_halt;
    if (enabled && moving_ && !halted) {
        motor().move_to(target_ticks_, od_.get(od_profile_velocity, 0) * ticks_per_s_per_rpm(),
                        od_.get(od_profile_acceleration, 0) * ticks_per_s_per_rpm(),
                        od_.get(od_profile_deceleration, 0) * ticks_per_s_per_rpm());
        if (motor().at_rest()) moving_ = false;
    } else if (enabled && moving_) {
        motor().brake(od_.get(od_profile_deceleration, 0) * ticks_per_s_per_rpm());  // halt: resumes when bit 8 falls
    } else if (state_ == c402::DriveState::quick_stop_active) {
        motor().brake(od_.get(od_quick_stop_deceleration, 0) * ticks_per_s_per_rpm());
        moving_ = false;
    } else if (!enabled) {
        motor().hold();  // power stage off: the harmonic drive holds the joint
        moving_ = false;
    }
    const double window = od_.get(0x6067, 0);
    target_reached_ = !moving_ && motor().at_rest() &&
                      (std::fabs(target_ticks_ - motor().position_ticks()) <= window || !enabled);
    od_.set(od_statusword, 0, statusword());
    od_.set(od_position_actual, 0, static_cast<std::uint32_t>(position_actual()));
    const double period = od_.get(0x1017, 0) * 1e-3;
    if (period > 0) {
        if (next_heartbeat_s_ > now_s + period) next_heartbeat_s_ = now_s + period;
        if (now_s >= next_heartbeat_s_) {
            send(can::make_frame(cob_heartbeat + config_.node, {static_cast<std::uint8_t>(nmt_)}), now_s, out);
            next_heartbeat_s_ += period * std::floor((now_s - next_heartbeat_s_) / period + 1.0);
        }
    } else {
        next_heartbeat_s_ = 1e300;
    }
}

}  // namespace amb::host::epos
