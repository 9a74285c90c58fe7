// served_camera.hpp: the head camera of a program that drives an EposRobot: waiting for a frame serves the
// robot's bus (epos_robot.hpp: the CANopen master cycle runs only inside the robot's calls).
//
// grab() polls the camera without waiting and, between polls, serves the bus until the next SYNC period,
// on the robot's clock, until a frame comes or the timeout passes. A robot that has halted (a lost node, a
// fault, a quick stop) fails the grab at once with the halt's reason, so a behaviour waiting for frames
// stops with it.
#pragma once

#include "amb/host/camera.hpp"
#include "can/bus_clock.hpp"
#include "epos/epos_robot.hpp"

namespace amb::host::app {

class ServedCamera : public Camera {
public:
    ServedCamera(Camera &camera, epos::EposRobot &robot, can::BusClock &clock, double slice_s = 0.01)
        : camera_(camera), robot_(robot), clock_(clock), slice_s_(slice_s) {}

    amb_intrinsics intrinsics() const override { return camera_.intrinsics(); }
    std::uint64_t dropped_frames() const override { return camera_.dropped_frames(); }
    Status grab(Frame &frame, double timeout_s) override;

private:
    Camera &camera_;
    epos::EposRobot &robot_;
    can::BusClock &clock_;
    double slice_s_;
};

}  // namespace amb::host::app
