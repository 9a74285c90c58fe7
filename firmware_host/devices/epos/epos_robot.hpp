// epos_robot.hpp: the robot's joints as Maxon EPOS drives on a CAN bus (thesis Sec. 3.2.1): set target
// positions and speeds, read the positions back at 100 Hz.
//
// The master is CiA 301 + 402 over one CanBus:
//   start()   NMT reset communication, boot-up of every node, per node by SDO: device type (0x1000),
//             heartbeat producer (0x1017), profile position mode (0x6060 = 1, read back from 0x6061),
//             profile velocity/acceleration/deceleration and quick stop deceleration (0x6081, 0x6083,
//             0x6084, 0x6085), the PDOs (RPDO1: controlword + target position; RPDO2: profile velocity;
//             TPDO1 on every SYNC: statusword + position actual; the others off); then NMT start and the
//             402 state machine (shutdown 0x06, switch on 0x07, enable operation 0x0F).
//   a cycle   every SYNC period (10 ms): SYNC, then per node RPDO2 (while a set-point is being handed
//             over) and RPDO1. A new target is handed over with the new-set-point handshake
//             (controlword bit 4 up, wait for statusword bit 12, bit 4 down, wait for bit 12 down).
//   safety    see SafetyLayer: targets outside the limits never reach the bus; stale positions (no
//             TPDO for stale_sync_periods), an EMCY, a drive fault, a lost heartbeat, a reboot or a
//             bus-off halt every joint with a quick stop, and nothing moves again until recover().
//
// The master runs on a BusClock. Every call first catches up with the bus (service()); the blocking
// calls (start, recover, wait_until_settled) wait on the clock, so with a SimulatedNetwork as the clock
// they run in simulated time. After start() a cycle allocates no memory.
//
// Who runs the cycle: the caller. EposRobot has no thread; its master cycle (SYNC, set-points, TPDOs,
// watchdogs) runs inside its calls, in the caller's thread, one thread at a time. A program driving the
// robot calls into it at least once per SYNC period: its blocking calls serve the bus while they wait,
// and wherever the program waits for something else (a camera frame) it waits in short slices between
// run_until() calls (grab with a zero timeout, run_until the next SYNC, again). Left unserved, SYNCs and
// hand-overs are late; the drives carry on to the set-point they have (always inside the limits), and
// the next call finds the positions stale and halts every joint with the reason. One thread and one
// clock keep the same code exactly repeatable in simulated time, in the tests and the harness's
// simulated robot (whose camera waits for frames with run_until).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/joint_units.hpp"
#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "devices/can/bus_clock.hpp"
#include "devices/can/can_bus.hpp"
#include "devices/canopen/301/heartbeat_consumer.hpp"
#include "devices/canopen/301/pdo_mapping.hpp"
#include "devices/canopen/301/sdo_client.hpp"
#include "devices/canopen/301/sync_producer.hpp"
#include "devices/epos/safety_layer.hpp"

namespace amb::host::epos {

struct EposRobotConfig {
    double sync_period_s = 0.01;         // 100 Hz position read-back
    double heartbeat_period_s = 0.02;    // written to each node's 0x1017
    double heartbeat_timeout_s = 0.06;   // consumer time: three heartbeats missed
    int stale_sync_periods = 5;          // no TPDO for this many SYNC periods halts
    double sdo_timeout_s = 0.05;
    int sdo_retries = 2;
    double boot_timeout_s = 1.0;
    double enable_timeout_s = 0.5;
    double quick_stop_deceleration_factor = 2.0;  // quick stop deceleration = factor x max acceleration
};

// Counts of what the master has done, for logs and the bench.
struct EposRobotStatistics {
    std::uint64_t cycles = 0, syncs = 0, frames_sent = 0, frames_received = 0, malformed_frames = 0,
                  error_frames = 0, emergencies = 0, refused_targets = 0, send_failures = 0;
};

class EposRobot : public Robot {
public:
    EposRobot(const RobotConfig &robot, can::CanBus &bus, can::BusClock &clock, const EposRobotConfig &config = {});

    Status start();
    // After a halt: reconfigures rebooted nodes, resets faults (a rising edge of controlword bit 7),
    // enables every drive again and clears the halt. The only way to move after a fault.
    Status recover();
    // Homing done: true = encoder + offset (one per joint); the full joint limits apply from now on.
    void set_homing_offsets(const std::vector<double> &offsets_rad) { safety_.set_homed(offsets_rad); }
    bool homed() const { return safety_.homed(); }

    // Halts every joint with a quick stop now, as a fault does (a stop request, a signal); nothing moves
    // again until recover().
    void quick_stop(const std::string &reason) { halt(reason); }
    bool halted() const { return safety_.halted(); }
    const std::string &halt_reason() const { return safety_.halt_reason(); }
    const EposRobotStatistics &statistics() const { return stats_; }
    const SafetyLayer &safety() const { return safety_; }

    // Handles every frame waiting on the bus and every timer due now (SYNC, timeouts); what the other
    // calls do first. Call it at least every SYNC period when nothing else runs.
    void service();
    // Serves the bus until the clock reaches until_s.
    void run_until(double until_s);

    // Robot
    std::size_t joint_count() const override { return drives_.size(); }
    std::string joint_name(std::size_t joint) const override { return joints_[joint].name; }
    Status command_positions(const double *targets_rad, const double *max_speeds_rad_s) override;
    Status read_positions(double *positions_rad, double *time_s) override;
    Status wait_until_settled(double timeout_s) override;

    // SDO access to a joint's drive, blocking on the clock (setup, diagnostics).
    Status sdo_upload(std::size_t joint, std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer,
                      std::size_t capacity, std::size_t &size);
    Status sdo_download(std::size_t joint, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                        std::size_t bytes);

private:
    enum class Handshake { idle, requested, acknowledged };
    struct Drive {
        int node = 0;
        canopen::SdoClient sdo;
        canopen::PdoMapping rpdo1, rpdo2, tpdo1;
        bool booted = false;           // boot-up seen since the last reset
        bool rebooted = false;         // booted while in use: configuration and encoder zero lost
        bool have_feedback = false;
        double feedback_s = 0.0;
        std::uint16_t statusword = 0;
        std::int32_t position_ticks = 0;
        std::uint16_t last_controlword = 0;
        std::int32_t target_ticks = 0;     // the set-point on the bus (always allowed by the safety layer)
        std::uint32_t velocity_rpm = 0;
        bool pending = false;              // a commanded set-point waiting for the handshake
        std::int32_t pending_ticks = 0;
        std::uint32_t pending_rpm = 0;
        Handshake handshake = Handshake::idle;
        bool reset_fault = false;
    };

    Status fail(Status::Code code, const std::string &message);
    void cycle(double now_s);
    void on_frame(const can::CanFrame &frame, double now_s);
    void on_tpdo(Drive &drive, std::size_t joint, const can::CanFrame &frame, double now_s);
    void after_sync(double now_s);
    std::uint16_t controlword(const Drive &drive) const;
    void send_rpdos(Drive &drive, std::size_t joint);
    bool send(const can::CanFrame &frame);
    void halt(const std::string &reason);
    void hold_where_it_is(Drive &drive, std::size_t joint);
    std::string joint_label(std::size_t joint) const;
    bool settled(const Drive &drive) const;
    template <class Done> Status serve_until(Done done, double timeout_s, const char *what);
    Status sdo_wait(Drive &drive);
    Status configure(std::size_t joint);
    Status enable_all();

    std::vector<JointConfig> joints_;
    std::vector<JointUnits> units_;
    can::CanBus &bus_;
    can::BusClock &clock_;
    EposRobotConfig config_;
    SafetyLayer safety_;
    std::vector<Drive> drives_;
    int drive_of_node_[128];
    canopen::SyncProducer sync_;
    canopen::HeartbeatConsumer heartbeat_;
    bool operational_ = false;
    bool started_ = false;
    bool recovering_ = false;
    EposRobotStatistics stats_;
};

}  // namespace amb::host::epos
