// epos.cpp: the EPOS path for the harness's simulated robot (Sec. 3.2.1): EposRobot, the CANopen master,
// drives one simulated EPOS per joint over a socketpair in simulated time, and the nodes' motors are the
// joints of a joint model written in Python (the MuJoCo world: harness/amb_harness/sim/epos_robot.py).
//
// A joint model has positions_at(time_s) -> angles (one per joint, radians, the encoder's frame) and
// move(joint, target_rad, speed_rad_s); see firmware_host/devices/epos/joint_model_motors.hpp for when each
// takes effect. An exception in the model is kept, and every later call of the robot fails with it.
//
// SimulatedEposRobot is an amb_core.Robot: the behaviours of host.cpp drive it as the C++ Robot it is.
// SimulatedDrives are the nodes alone, for a master in another process (amb-host run --lockstep): the
// harness answers the master's clock requests by advancing them (runs/devices.py).
// Everything runs with the GIL held, since the bus calls back into the model every simulated step.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "amb/host/robot.hpp"
#include "config/robot_config.hpp"
#include "devices/epos/simulated_drives.hpp"
#include "devices/epos/simulated_epos_robot.hpp"
#include "status.hpp"

namespace py = pybind11;

namespace amb::py {
namespace {

using host::Status;

class PythonJointModel : public host::epos::JointModel {
public:
    PythonJointModel(::py::object impl, std::size_t joints) : impl_(std::move(impl)), joints_(joints) {}

    bool positions_at(double time_s, double *angles_rad) override {
        if (!error_.empty()) return false;
        try {
            const auto angles = impl_.attr("positions_at")(time_s).cast<std::vector<double>>();
            if (angles.size() != joints_) {
                error_ = "positions_at gave " + std::to_string(angles.size()) + " angles for " + std::to_string(joints_) + " joints";
                return false;
            }
            std::copy(angles.begin(), angles.end(), angles_rad);
        } catch (const ::py::error_already_set &e) {
            error_ = std::string("positions_at: ") + e.what();
            return false;
        } catch (const ::py::cast_error &e) {
            error_ = std::string("positions_at must give a sequence of floats: ") + e.what();
            return false;
        }
        return true;
    }

    bool move(std::size_t joint, double target_rad, double speed_rad_s) override {
        if (!error_.empty()) return false;
        try {
            impl_.attr("move")(joint, target_rad, speed_rad_s);
        } catch (const ::py::error_already_set &e) {
            error_ = std::string("move: ") + e.what();
            return false;
        }
        return true;
    }

    const std::string &error() const { return error_; }

private:
    ::py::object impl_;
    std::size_t joints_;
    std::string error_;  // the first failure of the model
};

host::RobotConfig robot_config(const std::string &description) {
    host::RobotConfig config;
    raise(host::load_robot_config(description, config));
    return config;
}

// EposRobot over simulated nodes driving the model's joints; every call fails once the model has failed.
class SimulatedEposRobot : public host::Robot {
public:
    SimulatedEposRobot(const host::RobotConfig &config, ::py::object joint_model)
        : model_(std::move(joint_model), config.joints.size()) {
        host::epos::SimulatedEposRobotOptions options;
        options.joint_model = &model_;
        raise(host::epos::SimulatedEposRobot::create(config, options, rig_));
    }

    Status start() { return checked(rig_->robot->start()); }
    Status recover() { return checked(rig_->robot->recover()); }
    Status run_until(double time_s) {
        rig_->robot->run_until(time_s);
        return checked(Status::ok());
    }
    double now_s() { return rig_->now_s(); }
    host::epos::EposRobot &epos() { return *rig_->robot; }
    // The joint's node falls silent (no heartbeat, no PDO, no SDO answer), as a node lost from the bus.
    void lose_node(std::size_t joint) { rig_->nodes.at(joint).set_silent(true); }

    std::size_t joint_count() const override { return rig_->robot->joint_count(); }
    std::string joint_name(std::size_t joint) const override { return rig_->robot->joint_name(joint); }
    Status command_positions(const double *targets_rad, const double *max_speeds_rad_s) override {
        return checked(rig_->robot->command_positions(targets_rad, max_speeds_rad_s));
    }
    Status read_positions(double *positions_rad, double *time_s) override {
        return checked(rig_->robot->read_positions(positions_rad, time_s));
    }
    Status wait_until_settled(double timeout_s) override { return checked(rig_->robot->wait_until_settled(timeout_s)); }

private:
    Status checked(Status status) const {
        if (!model_.error().empty())
            return Status::error(Status::Code::device_error, "the simulated robot's joint model failed: " + model_.error());
        return status;
    }

    PythonJointModel model_;
    std::unique_ptr<host::epos::SimulatedEposRobot> rig_;
};

// The drives of a robot description on the node end of a CAN socket, their motors a Python joint model.
class SimulatedDrives {
public:
    SimulatedDrives(const host::RobotConfig &config, ::py::object joint_model, host::can::CanBus bus)
        : model_(std::move(joint_model), config.joints.size()),
          drives_(host::epos::SimulatedDrives::create(config, model_, std::move(bus))) {}

    bool advance_until(double until_s) {
        const bool wrote = drives_->network->advance_until(until_s);
        if (!model_.error().empty()) throw BindingError(ErrorKind::fault, "the simulated drives' joint model failed: " + model_.error());
        return wrote;
    }
    double now_s() { return drives_->network->now_s(); }
    void lose_node(std::size_t joint) { drives_->nodes.at(joint).set_silent(true); }
    std::vector<std::string> drive_states() const {
        std::vector<std::string> states;
        for (const auto &node : drives_->nodes) states.push_back(host::canopen::cia402::drive_state_name(node.drive_state()));
        return states;
    }

private:
    PythonJointModel model_;
    std::unique_ptr<host::epos::SimulatedDrives> drives_;
};

void check_per_joint(const host::Robot &robot, const std::vector<double> &values, const char *what) {
    if (values.size() != robot.joint_count())
        amb::py::invalid_argument(std::string(what) + ": expected " + std::to_string(robot.joint_count()) +
                                " values (one per joint), got " + std::to_string(values.size()));
}

::py::dict statistics_dict(const host::epos::EposRobotStatistics &s) {
    ::py::dict d;
    d["cycles"] = s.cycles, d["syncs"] = s.syncs, d["frames_sent"] = s.frames_sent;
    d["frames_received"] = s.frames_received, d["malformed_frames"] = s.malformed_frames;
    d["error_frames"] = s.error_frames, d["emergencies"] = s.emergencies;
    d["refused_targets"] = s.refused_targets, d["send_failures"] = s.send_failures;
    return d;
}

}  // namespace

void bind_epos(::py::module_ &m) {
    ::py::class_<host::Robot>(m, "Robot", "A robot implemented in C++ (firmware_host/include/amb/host/robot.hpp)");

    ::py::class_<SimulatedDrives>(
        m, "SimulatedDrives",
        "A robot's simulated EPOS nodes on the far end of a CAN socket, for a master in another process; the nodes' "
        "motors are the joints of joint_model, as SimulatedEposRobot's")
        .def(::py::init([](const std::string &description, ::py::object joint_model, int fd) {
                 return std::make_unique<SimulatedDrives>(robot_config(description), std::move(joint_model),
                                                          host::can::CanBus::adopt_socket(fd));
             }),
             ::py::arg("description"), ::py::arg("joint_model"), ::py::arg("fd"),
             "fd: the nodes' end of a SOCK_SEQPACKET socketpair carrying struct can_frame; the drives close it")
        .def_static("on_interface", [](const std::string &description, ::py::object joint_model, const std::string &interface) {
                 host::can::CanBus bus;
                 raise(host::can::CanBus::open_socketcan(interface, bus));
                 return std::make_unique<SimulatedDrives>(robot_config(description), std::move(joint_model), std::move(bus));
             },
             ::py::arg("description"), ::py::arg("joint_model"), ::py::arg("interface"),
             "the drives on a SocketCAN interface (vcan0), where the master opens the same interface")
        .def("advance_until", &SimulatedDrives::advance_until, ::py::arg("until_s"),
             "steps the nodes and the joint model towards until_s; True as soon as a node wrote a frame to the master")
        .def_property_readonly("now_s", &SimulatedDrives::now_s, "the drives' simulated time, seconds")
        .def("lose_node", &SimulatedDrives::lose_node, ::py::arg("joint"),
             "the joint's EPOS falls silent on the bus (no heartbeat, PDO or SDO answer), as a lost node")
        .def("drive_states", &SimulatedDrives::drive_states, "each node's CiA 402 state, in joint order");

    ::py::class_<SimulatedEposRobot, host::Robot>(
        m, "SimulatedEposRobot",
        "EposRobot (the CANopen master) over simulated EPOS nodes on a socketpair, in simulated time; the nodes' "
        "motors are the joints of joint_model (positions_at(time_s) -> angles, move(joint, target_rad, speed_rad_s))")
        .def(::py::init([](const std::string &description, ::py::object joint_model) {
                 return std::make_unique<SimulatedEposRobot>(robot_config(description), std::move(joint_model));
             }),
             ::py::arg("description"), ::py::arg("joint_model"),
             "description: the robot description (TOML) whose joints the nodes drive")
        .def("start", [](SimulatedEposRobot &r) { raise(r.start()); },
             "NMT, SDO configuration, PDOs and the CiA 402 state machine of every node; raises naming what failed")
        .def("recover", [](SimulatedEposRobot &r) { raise(r.recover()); }, "after a halt: reset faults, enable again")
        .def("run_until", [](SimulatedEposRobot &r, double time_s) { raise(r.run_until(time_s)); }, ::py::arg("time_s"),
             "serves the bus until simulated time reaches time_s (the joint model moves on with it)")
        .def("now_s", &SimulatedEposRobot::now_s, "the simulated time of the bus, seconds")
        .def("lose_node", &SimulatedEposRobot::lose_node, ::py::arg("joint"),
             "the joint's EPOS falls silent on the bus (no heartbeat, PDO or SDO answer), as a lost node")
        .def("joint_count", &SimulatedEposRobot::joint_count)
        .def("joint_name", &SimulatedEposRobot::joint_name, ::py::arg("joint"))
        .def("command_positions",
             [](SimulatedEposRobot &r, const std::vector<double> &targets, const std::vector<double> &speeds) {
                 check_per_joint(r, targets, "targets_rad");
                 check_per_joint(r, speeds, "max_speeds_rad_s");
                 raise(r.command_positions(targets.data(), speeds.data()));
             },
             ::py::arg("targets_rad"), ::py::arg("max_speeds_rad_s"),
             "starts a move of every joint; raises ValueError for a target outside the allowed range")
        .def("read_positions",
             [](SimulatedEposRobot &r) {
                 std::vector<double> positions(r.joint_count());
                 double time_s = 0.0;
                 raise(r.read_positions(positions.data(), &time_s));
                 return std::make_tuple(positions, time_s);
             },
             "(joint angles from the latest TPDOs, the time they were measured)")
        .def("wait_until_settled", [](SimulatedEposRobot &r, double timeout_s) { raise(r.wait_until_settled(timeout_s)); },
             ::py::arg("timeout_s"), "serves the bus until every joint has reached its target; raises on timeout or halt")
        .def_property_readonly("halted", [](SimulatedEposRobot &r) { return r.epos().halted(); })
        .def_property_readonly("halt_reason", [](SimulatedEposRobot &r) { return r.epos().halt_reason(); })
        .def("statistics", [](SimulatedEposRobot &r) { return statistics_dict(r.epos().statistics()); },
             "what the master has done: cycles, SYNCs, frames sent and received, ...");
}

}  // namespace amb::py
