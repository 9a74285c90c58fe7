// simulated_epos.hpp: a Maxon EPOS as the bus sees it, for tests and the simulated robot: a CiA 301
// slave (object dictionary, SDO server, NMT, heartbeat producer 0x1017, PDOs on SYNC, EMCY) with a
// CiA 402 drive in profile position mode driving a motor (simulated_motor.hpp).
//
// Faults can be injected the way they happen on a real bus: a drive fault with its EMCY, a following
// error, a reboot (boot-up message, configuration and encoder count lost), silence (heartbeat loss),
// late SDO answers, a refused object (SDO abort).
//
// Positions are encoder ticks. The encoder is incremental: position actual (0x6064) is the motor's true
// position minus where it was at power-on, and a reboot moves that zero to where the motor is then.
// The motor is the drive's own trapezoidal profile (ProfileMotor) unless the configuration hands it
// another (the joints of the harness's simulated world, through JointModelMotors), whose positions are
// already counted from the encoder's power-on zero.
#pragma once

#include <cstdint>

#include "devices/can/can_frame.hpp"
#include "devices/canopen/301/nmt.hpp"
#include "devices/canopen/301/object_dictionary.hpp"
#include "devices/canopen/301/sdo_server.hpp"
#include "devices/canopen/402/drive_state.hpp"
#include "devices/epos/frame_outbox.hpp"
#include "devices/epos/profile_motor.hpp"
#include "devices/epos/simulated_motor.hpp"

namespace amb::host::epos {

struct SimulatedEposConfig {
    int node = 1;
    std::int64_t encoder_counts_per_rev = 2000;  // converts rpm to ticks per second
    double true_position_ticks = 0.0;            // the own motor's position at power-on
    // The motor behind the drive (it outlives the drive), whose positions are encoder counts since
    // power-on; null: the drive's own ProfileMotor.
    SimulatedMotor *motor = nullptr;
    double response_time_s = 0.0002;             // how long the node takes to answer a frame
    std::int32_t position_window_ticks = 20;     // 0x6067: target reached within this
};

class SimulatedEpos {
public:
    void init(const SimulatedEposConfig &config, double now_s);

    // A frame from the bus (the node's own frames are not echoed back to it).
    void on_frame(const can::CanFrame &frame, double now_s, FrameOutbox &out);
    // Motion, state machine and heartbeat up to now_s.
    void process(double now_s, FrameOutbox &out);

    // ---- injectable faults -------------------------------------------------------------------
    // The drive detects an error: fault reaction, statusword fault bit, 0x603F, an EMCY.
    void inject_fault(std::uint16_t error_code, double now_s, FrameOutbox &out);
    // Power cycle or watchdog reset: boot-up message, default configuration, encoder zero moves.
    void reboot(double now_s, FrameOutbox &out);
    // A silent node sends nothing (cable cut, power loss); a talking one resumes.
    void set_silent(bool silent) { silent_ = silent; }
    // Extra delay of every SDO answer.
    void set_sdo_delay(double delay_s) { sdo_delay_s_ = delay_s; }
    // SDO reads and writes of this object are refused with abort_code (0 clears).
    void refuse_object(std::uint16_t index, std::uint32_t abort_code) { refused_index_ = index, refused_code_ = abort_code; }

    // ---- what the motor does (ground truth) ----------------------------------------------------
    int node() const { return config_.node; }
    double true_position_ticks() const { return motor().position_ticks(); }
    double velocity_ticks_s() const { return motor().velocity_ticks_s(); }
    std::int32_t position_actual() const;
    canopen::cia402::DriveState drive_state() const { return state_; }
    canopen::NmtState nmt_state() const { return nmt_; }
    std::uint16_t statusword() const;
    canopen::ObjectDictionary &object_dictionary() { return od_; }

private:
    void build_object_dictionary();
    void send(const can::CanFrame &frame, double now_s, FrameOutbox &out, double extra_delay_s = 0.0);
    void on_nmt(const can::CanFrame &frame, double now_s, FrameOutbox &out);
    void on_sync(double now_s, FrameOutbox &out);
    void on_rpdo(const can::CanFrame &frame);
    enum class Reset { power_on, application, communication };
    void boot(double now_s, FrameOutbox &out, Reset reset);
    void apply_controlword(double now_s, FrameOutbox &out);
    void enter_fault(std::uint16_t error_code, double now_s, FrameOutbox &out);
    static std::uint32_t check_pdo_mapping(void *self, const canopen::OdEntry &entry, std::uint32_t value);
    static std::uint32_t check_mode(void *self, const canopen::OdEntry &entry, std::uint32_t value);
    double ticks_per_s_per_rpm() const { return config_.encoder_counts_per_rev / 60.0; }
    SimulatedMotor &motor() { return config_.motor ? *config_.motor : static_cast<SimulatedMotor &>(own_motor_); }
    const SimulatedMotor &motor() const {
        return config_.motor ? *config_.motor : static_cast<const SimulatedMotor &>(own_motor_);
    }

    SimulatedEposConfig config_;
    canopen::ObjectDictionary od_;
    canopen::SdoServer sdo_;
    canopen::NmtState nmt_ = canopen::NmtState::boot_up;
    canopen::cia402::DriveState state_ = canopen::cia402::DriveState::not_ready_to_switch_on;
    ProfileMotor own_motor_;
    double zero_ticks_ = 0.0;       // true position where the encoder read zero
    double target_ticks_ = 0.0;     // the set-point being approached (true position)
    bool moving_ = false;
    bool target_reached_ = true;
    bool set_point_acknowledged_ = false;
    bool following_error_ = false;
    std::uint16_t last_controlword_ = 0;
    double next_heartbeat_s_ = 0.0;
    int sync_counter_[4] = {};
    bool silent_ = false;
    double sdo_delay_s_ = 0.0;
    std::uint16_t refused_index_ = 0;
    std::uint32_t refused_code_ = 0;
    std::uint8_t device_name_[32] = {};
};

}  // namespace amb::host::epos
