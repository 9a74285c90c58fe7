// epos_robot.cpp: the CANopen master cycle, set-up and safety reactions of the EPOS robot.
#include "devices/epos/epos_robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "devices/can/error_frame.hpp"
#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/emcy.hpp"
#include "devices/canopen/301/nmt.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/402/drive_state.hpp"

namespace amb::host::epos {

using namespace canopen;
namespace c402 = canopen::cia402;

namespace {
constexpr std::uint16_t od_device_type = 0x1000, od_heartbeat = 0x1017, od_mode = 0x6060, od_mode_display = 0x6061,
                        od_profile_velocity = 0x6081, od_profile_acceleration = 0x6083,
                        od_profile_deceleration = 0x6084, od_quick_stop_deceleration = 0x6085;

PdoMapping mapping(bool transmit, int number, int node, std::uint8_t type, std::initializer_list<PdoEntry> entries) {
    PdoMapping m;
    m.transmit = transmit;
    m.number = number;
    m.cob_id = transmit ? tpdo_cob(number, node) : rpdo_cob(number, node);
    m.transmission_type = type;
    for (const PdoEntry &e : entries) m.entries[m.entry_count++] = e;
    return m;
}
}  // namespace

EposRobot::EposRobot(const RobotConfig &robot, can::CanBus &bus, can::BusClock &clock, const EposRobotConfig &config)
    : joints_(robot.joints), bus_(bus), clock_(clock), config_(config), safety_(robot.joints), drives_(robot.joints.size()) {
    std::fill(std::begin(drive_of_node_), std::end(drive_of_node_), -1);
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        units_.emplace_back(joints_[i]);
        Drive &d = drives_[i];
        d.node = joints_[i].can_node_id;
        drive_of_node_[d.node] = static_cast<int>(i);
        d.sdo.init(bus_, {d.node, config_.sdo_timeout_s, config_.sdo_retries});
        d.rpdo1 = mapping(false, 1, d.node, pdo_event_driven, {{0x6040, 0, 16}, {0x607A, 0, 32}});
        d.rpdo2 = mapping(false, 2, d.node, pdo_event_driven, {{0x6081, 0, 32}});
        d.tpdo1 = mapping(true, 1, d.node, pdo_every_sync, {{0x6041, 0, 16}, {0x6064, 0, 32}});
    }
}

std::string EposRobot::joint_label(std::size_t joint) const {
    return "joint " + std::to_string(joint) + " (" + joints_[joint].name + ", node " +
           std::to_string(drives_[joint].node) + ")";
}

Status EposRobot::fail(Status::Code code, const std::string &message) { return Status::error(code, message); }

bool EposRobot::send(const can::CanFrame &frame) {
    if (bus_.try_write(frame)) {
        ++stats_.frames_sent;
        return true;
    }
    ++stats_.send_failures;
    return false;
}

// ---- the cycle -------------------------------------------------------------------------------------

void EposRobot::service() { cycle(clock_.now_s()); }

void EposRobot::run_until(double until_s) {
    for (;;) {
        const double now = clock_.now_s();
        cycle(now);
        if (now >= until_s) return;
        clock_.wait_until(bus_, std::min(until_s, operational_ ? sync_.next_s() : now + 0.001));
    }
}

void EposRobot::cycle(double now) {
    ++stats_.cycles;
    can::CanFrame frame;
    for (;;) {
        const can::ReadResult r = bus_.read(frame);
        if (r == can::ReadResult::frame) on_frame(frame, now);
        else if (r == can::ReadResult::malformed) ++stats_.malformed_frames;  // dropped; the protocol copes
        else break;
    }
    for (Drive &d : drives_) d.sdo.process(now);
    int node = 0;
    if (heartbeat_.process(now, node) == HeartbeatEvent::lost && drive_of_node_[node] >= 0) {
        char text[160];
        std::snprintf(text, sizeof text, ": heartbeat lost (none for %.0f ms)", config_.heartbeat_timeout_s * 1e3);
        halt(joint_label(static_cast<std::size_t>(drive_of_node_[node])) + text);
    }
    if (operational_ && sync_.process(now)) {
        ++stats_.syncs;
        ++stats_.frames_sent;
        after_sync(now);
    }
}

void EposRobot::on_frame(const can::CanFrame &f, double now) {
    ++stats_.frames_received;
    if (f.error) {
        ++stats_.error_frames;
        if (can::is_bus_off(f)) {
            char text[120];
            can::describe_error_frame(f, text, sizeof text);
            halt(std::string("CAN bus error: ") + text);
        }
        return;
    }
    if (f.extended) return;
    const std::uint32_t function = f.id & 0x780;
    const int node = static_cast<int>(f.id & 0x7F);
    const int joint = node ? drive_of_node_[node] : -1;
    if (joint < 0) return;
    Drive &d = drives_[static_cast<std::size_t>(joint)];
    if (function == cob_heartbeat) {
        int from = 0;
        if (heartbeat_.on_frame(f, now, from) == HeartbeatEvent::boot_up) {
            if (started_) {
                d.rebooted = true;
                d.have_feedback = false;
                safety_.clear_homing();
                halt(joint_label(static_cast<std::size_t>(joint)) +
                     ": node rebooted (boot-up message); its configuration and encoder zero are lost, home again");
            }
            d.booted = true;
        }
    } else if (function == cob_sdo_tx) {
        d.sdo.on_frame(f, now);
    } else if (f.id == d.tpdo1.cob_id) {
        on_tpdo(d, static_cast<std::size_t>(joint), f, now);
    } else if (function == cob_emcy) {
        Emergency e;
        if (decode_emergency(f, e) && e.error_code != 0) {
            ++stats_.emergencies;
            char text[200];
            std::snprintf(text, sizeof text, ": EMCY 0x%04X (%s), error register 0x%02X", e.error_code,
                          emcy_error_text(e.error_code), e.error_register);
            if (!recovering_) halt(joint_label(static_cast<std::size_t>(joint)) + text);
        }
    }
}

void EposRobot::on_tpdo(Drive &d, std::size_t joint, const can::CanFrame &f, double now) {
    std::uint32_t values[2];
    if (!unpack_pdo(d.tpdo1, f, values)) return;  // wrong length: ignored, the next SYNC brings another
    d.statusword = static_cast<std::uint16_t>(values[0]);
    d.position_ticks = static_cast<std::int32_t>(values[1]);
    if (!d.have_feedback) hold_where_it_is(d, joint);
    d.have_feedback = true;
    d.feedback_s = now;
    const bool acknowledged = d.statusword & c402::sw_set_point_acknowledge;
    if (d.handshake == Handshake::requested && acknowledged) d.handshake = Handshake::acknowledged;
    else if (d.handshake == Handshake::acknowledged && !acknowledged) d.handshake = Handshake::idle;
    if (!started_ || recovering_) return;
    char text[160];
    if (d.statusword & c402::sw_fault) {
        std::snprintf(text, sizeof text, ": drive fault (statusword 0x%04X)", d.statusword);
        halt(joint_label(joint) + text);
    } else if (d.statusword & c402::sw_following_error) {
        std::snprintf(text, sizeof text, ": following error (statusword 0x%04X)", d.statusword);
        halt(joint_label(joint) + text);
    }
}

void EposRobot::hold_where_it_is(Drive &d, std::size_t joint) {
    // The set-point on the bus when nothing is commanded: the present position, brought inside the
    // allowed range (a target the safety layer always accepts).
    const JointRange range = safety_.allowed_range(joint);
    const double here = std::clamp(safety_.robot_rad_from_ticks(joint, d.position_ticks), range.lower_rad, range.upper_rad);
    d.target_ticks = safety_.ticks_from_robot_rad(joint, here);
    d.velocity_rpm = units_[joint].motor_rpm_from_rad_s(joints_[joint].max_speed_rad_s);
}

void EposRobot::after_sync(double now) {
    const double stale_s = config_.stale_sync_periods * config_.sync_period_s;
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        Drive &d = drives_[j];
        if (started_ && !recovering_ && !safety_.halted() && now - d.feedback_s > stale_s) {
            char text[120];
            std::snprintf(text, sizeof text, ": no position for %.0f ms (%d SYNC periods)", (now - d.feedback_s) * 1e3,
                          config_.stale_sync_periods);
            halt(joint_label(j) + text);
        }
    }
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        Drive &d = drives_[j];
        const bool enabled = c402::state_from_statusword(d.statusword) == c402::DriveState::operation_enabled;
        const bool ack = d.statusword & c402::sw_set_point_acknowledge;
        if (!safety_.halted() && d.pending && enabled && d.handshake == Handshake::idle && !ack) {
            d.target_ticks = d.pending_ticks;
            d.velocity_rpm = d.pending_rpm;
            d.pending = false;
            d.handshake = Handshake::requested;
        }
        send_rpdos(d, j);
    }
}

std::uint16_t EposRobot::controlword(const Drive &d) const {
    if (safety_.halted() && !recovering_) return c402::cw_quick_stop;
    if (!started_ && !recovering_ && !d.reset_fault) return c402::cw_disable_voltage;
    const c402::DriveState state = c402::state_from_statusword(d.statusword);
    if (state == c402::DriveState::fault || state == c402::DriveState::fault_reaction_active) {
        // Sec. 6.2 of CiA 402-2: only a rising edge of bit 7 resets a fault, and only when asked to.
        if (!d.reset_fault) return c402::cw_disable_voltage;
        return (d.last_controlword & c402::cw_fault_reset) ? c402::cw_disable_voltage : c402::cw_fault_reset;
    }
    if (state == c402::DriveState::operation_enabled) {
        std::uint16_t cw = c402::cw_enable_operation;
        if (d.handshake == Handshake::requested) cw |= c402::cw_new_set_point | c402::cw_change_immediately;
        return cw;
    }
    return c402::controlword_towards_enabled(state);
}

void EposRobot::send_rpdos(Drive &d, std::size_t joint) {
    if (!d.have_feedback) return;  // no set-point can be chosen before the position is known
    if (!safety_.target_allowed(joint, d.target_ticks)) {
        // Never reached by a correct caller: the target on the bus is always an allowed one.
        ++stats_.refused_targets;
        hold_where_it_is(d, joint);
        d.handshake = Handshake::idle;
        halt(joint_label(joint) + ": refused a target outside the allowed range at the bus");
    }
    const std::uint16_t cw = controlword(d);
    if (d.handshake == Handshake::requested) {
        const std::uint32_t velocity[1] = {d.velocity_rpm};
        send(pack_pdo(d.rpdo2, velocity));
    }
    const std::uint32_t values[2] = {cw, static_cast<std::uint32_t>(d.target_ticks)};
    send(pack_pdo(d.rpdo1, values));
    d.last_controlword = cw;
}

void EposRobot::halt(const std::string &reason) {
    if (safety_.halted() || recovering_) return;
    safety_.halt(reason);
    // Quick stop every joint at once rather than at the next SYNC.
    if (!operational_) return;
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        drives_[j].pending = false;
        drives_[j].handshake = Handshake::idle;
        send_rpdos(drives_[j], j);
    }
}

// ---- blocking helpers ----------------------------------------------------------------------------

template <class Done>
Status EposRobot::serve_until(Done done, double timeout_s, const char *what) {
    const double deadline = clock_.now_s() + timeout_s;
    for (;;) {
        const double now = clock_.now_s();
        cycle(now);
        if (done()) return Status::ok();
        if (now >= deadline) return fail(Status::Code::timeout, std::string(what));
        clock_.wait_until(bus_, std::min(deadline, operational_ ? std::min(sync_.next_s(), now + 0.001) : now + 0.001));
    }
}

Status EposRobot::sdo_wait(Drive &d) {
    const double limit = (config_.sdo_retries + 1) * config_.sdo_timeout_s + 0.1;
    Status waited = serve_until([&] { return !d.sdo.busy(); }, limit, "SDO transfer did not end");
    if (!waited) return waited;
    char text[200];
    switch (d.sdo.result()) {
    case SdoResult::done: return Status::ok();
    case SdoResult::aborted:
        std::snprintf(text, sizeof text, "node %d: SDO 0x%04X:%02X aborted with 0x%08X (%s)", d.node, d.sdo.index(),
                      d.sdo.sub(), d.sdo.abort_code(), sdo_abort_text(d.sdo.abort_code()));
        return fail(Status::Code::device_error, text);
    case SdoResult::timed_out:
        std::snprintf(text, sizeof text, "node %d: SDO 0x%04X:%02X timed out after %d attempts of %.0f ms", d.node,
                      d.sdo.index(), d.sdo.sub(), d.sdo.attempts(), config_.sdo_timeout_s * 1e3);
        return fail(Status::Code::timeout, text);
    default:
        std::snprintf(text, sizeof text, "node %d: SDO 0x%04X:%02X failed: %s", d.node, d.sdo.index(), d.sdo.sub(),
                      sdo_result_name(d.sdo.result()));
        return fail(Status::Code::device_error, text);
    }
}

Status EposRobot::sdo_upload(std::size_t joint, std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer,
                             std::size_t capacity, std::size_t &size) {
    Drive &d = drives_[joint];
    if (!d.sdo.start_upload(index, sub, buffer, capacity, clock_.now_s()))
        return fail(Status::Code::device_error, joint_label(joint) + ": SDO channel busy");
    Status status = sdo_wait(d);
    size = d.sdo.size();
    return status;
}

Status EposRobot::sdo_download(std::size_t joint, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                               std::size_t bytes) {
    Drive &d = drives_[joint];
    std::uint8_t data[4];
    put_u32(data, value);
    if (!d.sdo.start_download(index, sub, data, bytes, clock_.now_s()))
        return fail(Status::Code::device_error, joint_label(joint) + ": SDO channel busy");
    return sdo_wait(d);
}

// ---- start, configure, enable, recover ------------------------------------------------------------

Status EposRobot::configure(std::size_t j) {
    Drive &d = drives_[j];
    const JointUnits &u = units_[j];
    const JointConfig &joint = joints_[j];
    std::uint8_t bytes[4] = {};
    std::size_t size = 0;
    Status s = sdo_upload(j, od_device_type, 0, bytes, sizeof bytes, size);
    if (!s) return fail(s.code(), joint_label(j) + ": reading the device type: " + s.message());
    const std::uint32_t device_type = get_u32(bytes);
    if ((device_type & 0xFFFF) != 402) {
        char text[120];
        std::snprintf(text, sizeof text, ": device type 0x%08X is not a CiA 402 drive", device_type);
        return fail(Status::Code::device_error, joint_label(j) + text);
    }
    const std::uint32_t accel = u.motor_rpm_from_rad_s(joint.max_accel_rad_s2);  // rpm/s from rad/s^2
    const std::uint32_t quick = u.motor_rpm_from_rad_s(joint.max_accel_rad_s2 * config_.quick_stop_deceleration_factor);
    SdoWrite writes[32];
    std::size_t n = 0;
    writes[n++] = {od_heartbeat, 0, static_cast<std::uint32_t>(std::lround(config_.heartbeat_period_s * 1e3)), 2};
    writes[n++] = {od_mode, 0, static_cast<std::uint32_t>(c402::mode_profile_position), 1};
    writes[n++] = {od_profile_velocity, 0, u.motor_rpm_from_rad_s(joint.max_speed_rad_s), 4};
    writes[n++] = {od_profile_acceleration, 0, accel, 4};
    writes[n++] = {od_profile_deceleration, 0, accel, 4};
    writes[n++] = {od_quick_stop_deceleration, 0, quick, 4};
    for (const PdoMapping *m : {&d.rpdo1, &d.rpdo2, &d.tpdo1}) n += pdo_setup_writes(*m, writes + n, 32 - n);
    for (int off = 2; off <= 4; ++off) {
        writes[n++] = {static_cast<std::uint16_t>(0x1800 + off - 1), 1, tpdo_cob(off, d.node) | pdo_cob_invalid, 4};
        if (off >= 3) writes[n++] = {static_cast<std::uint16_t>(0x1400 + off - 1), 1, rpdo_cob(off, d.node) | pdo_cob_invalid, 4};
    }
    for (std::size_t i = 0; i < n; ++i) {
        s = sdo_download(j, writes[i].index, writes[i].sub, writes[i].value, writes[i].bytes);
        if (!s) return fail(s.code(), joint_label(j) + ": configuring: " + s.message());
    }
    // Sec. 6.3.2 of CiA 402-2: the mode in effect is the one 0x6061 shows.
    for (int attempt = 0;; ++attempt) {
        s = sdo_upload(j, od_mode_display, 0, bytes, sizeof bytes, size);
        if (!s) return fail(s.code(), joint_label(j) + ": reading the mode: " + s.message());
        if (static_cast<std::int8_t>(bytes[0]) == c402::mode_profile_position) break;
        if (attempt == 5)
            return fail(Status::Code::device_error,
                        joint_label(j) + ": 0x6061 shows mode " + std::to_string(static_cast<std::int8_t>(bytes[0])) +
                            ", not profile position (1)");
        run_until(clock_.now_s() + config_.sync_period_s);
    }
    heartbeat_.watch(d.node, config_.heartbeat_timeout_s, clock_.now_s());
    d.rebooted = false;
    return Status::ok();
}

Status EposRobot::enable_all() {
    const Status s = serve_until(
        [&] {
            for (const Drive &d : drives_)
                if (!d.have_feedback || c402::state_from_statusword(d.statusword) != c402::DriveState::operation_enabled)
                    return false;
            return true;
        },
        config_.enable_timeout_s, "");
    if (s) return s;
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        const Drive &d = drives_[j];
        if (!d.have_feedback) return fail(Status::Code::timeout, joint_label(j) + ": no TPDO after NMT start");
        const c402::DriveState state = c402::state_from_statusword(d.statusword);
        if (state != c402::DriveState::operation_enabled)
            return fail(Status::Code::timeout, joint_label(j) + ": stays in state '" + c402::drive_state_name(state) +
                                                   "', not operation enabled");
    }
    return s;
}

Status EposRobot::start() {
    if (started_) return Status::ok();
    Status s = bus_.set_error_mask(can::error_classes_of_interest());
    if (!s) return s;
    for (Drive &d : drives_) d.booted = false;
    // CiA 301 Sec. 7.3.2: after a communication reset every node announces itself with boot-up.
    send(nmt_frame(NmtCommand::reset_communication, 0));
    s = serve_until([&] { return std::all_of(drives_.begin(), drives_.end(), [](const Drive &d) { return d.booted; }); },
                    config_.boot_timeout_s, "");
    if (!s) {
        for (std::size_t j = 0; j < drives_.size(); ++j)
            if (!drives_[j].booted)
                return fail(Status::Code::timeout, joint_label(j) + ": no boot-up message within " +
                                                       std::to_string(config_.boot_timeout_s) + " s");
    }
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        s = configure(j);
        if (!s) return s;
    }
    send(nmt_frame(NmtCommand::start, 0));
    operational_ = true;
    sync_.init(bus_, config_.sync_period_s, clock_.now_s());
    recovering_ = true;  // the state machine runs, faults are not yet reasons to halt
    for (Drive &d : drives_) d.reset_fault = false;
    s = enable_all();
    recovering_ = false;
    if (!s) return s;
    started_ = true;
    for (Drive &d : drives_) d.feedback_s = clock_.now_s();
    return Status::ok();
}

Status EposRobot::recover() {
    if (!started_) return start();
    if (!safety_.halted()) return Status::ok();
    const std::string reason = safety_.halt_reason();
    recovering_ = true;
    Status s;
    for (std::size_t j = 0; j < drives_.size() && s; ++j) {
        Drive &d = drives_[j];
        d.pending = false;
        d.handshake = Handshake::idle;
        if (d.rebooted || heartbeat_.is_lost(d.node)) {
            s = configure(j);
            if (s) send(nmt_frame(NmtCommand::start, d.node));
        }
        d.reset_fault = true;
        d.have_feedback = false;
    }
    if (s) s = enable_all();
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        drives_[j].reset_fault = false;
        drives_[j].feedback_s = clock_.now_s();
    }
    recovering_ = false;
    if (!s) return fail(s.code(), "recovery from '" + reason + "' failed: " + s.message());
    safety_.clear_halt();
    return Status::ok();
}

// ---- Robot -----------------------------------------------------------------------------------------

Status EposRobot::command_positions(const double *targets_rad, const double *max_speeds_rad_s) {
    service();
    if (!started_) return fail(Status::Code::device_error, "the EPOS robot is not started (start())");
    if (safety_.halted())
        return fail(Status::Code::fault, "robot halted: " + safety_.halt_reason() + "; call recover() to move again");
    Status s = safety_.check_command(targets_rad, max_speeds_rad_s);
    if (!s) return s;
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        Drive &d = drives_[j];
        const double speed = std::min(max_speeds_rad_s ? max_speeds_rad_s[j] : joints_[j].max_speed_rad_s,
                                      joints_[j].max_speed_rad_s);
        d.pending_ticks = safety_.ticks_from_robot_rad(j, targets_rad[j]);
        d.pending_rpm = units_[j].motor_rpm_from_rad_s(speed);
        d.pending = true;
    }
    return Status::ok();
}

Status EposRobot::read_positions(double *positions_rad, double *time_s) {
    service();
    double oldest = 1e300;
    for (std::size_t j = 0; j < drives_.size(); ++j) {
        const Drive &d = drives_[j];
        if (!d.have_feedback) return fail(Status::Code::device_error, joint_label(j) + ": no position received yet");
        positions_rad[j] = safety_.robot_rad_from_ticks(j, d.position_ticks);
        oldest = std::min(oldest, d.feedback_s);
    }
    if (time_s) *time_s = oldest;
    return Status::ok();
}

bool EposRobot::settled(const Drive &d) const {
    return !d.pending && d.handshake == Handshake::idle && (d.statusword & c402::sw_target_reached) &&
           c402::state_from_statusword(d.statusword) == c402::DriveState::operation_enabled;
}

Status EposRobot::wait_until_settled(double timeout_s) {
    if (!started_) return fail(Status::Code::device_error, "the EPOS robot is not started (start())");
    const Status s = serve_until(
        [&] { return safety_.halted() || std::all_of(drives_.begin(), drives_.end(), [&](const Drive &d) { return settled(d); }); },
        timeout_s, "");
    if (safety_.halted())
        return fail(Status::Code::fault, "robot halted: " + safety_.halt_reason() + "; call recover() to move again");
    if (!s) {
        std::string moving;
        for (std::size_t j = 0; j < drives_.size(); ++j)
            if (!settled(drives_[j])) moving += (moving.empty() ? "" : ", ") + joints_[j].name;
        return fail(Status::Code::timeout, "not settled within " + std::to_string(timeout_s) + " s: " + moving);
    }
    return s;
}

}  // namespace amb::host::epos
