// served_camera.hpp: the head camera of a program that drives an EposRobot: waiting for a frame serves the
// robot's bus (epos_robot.hpp: the CANopen master cycle runs only inside the robot's calls).
//
// grab() polls the camera without waiting and, between polls, serves the bus until the next slice on the
// robot's clock, until a frame comes or the timeout passes. A robot that has halted (a lost node, a fault,
// a quick stop) fails the grab at once with the halt's reason, so a behaviour waiting for frames stops
// with it.
//
// In lock-step (can/lockstep_clock.hpp) the clock says which frames the simulator has sent: a frame sent
// but not yet read is on its way through the OpenNI2 driver in real time, so grab() waits for it (in real
// time, frame_wait_s at most) rather than moving the clock on past it.
#pragma once

#include "amb/host/camera.hpp"
#include "devices/can/bus_clock.hpp"
#include "devices/can/lockstep_clock.hpp"
#include "devices/epos/epos_robot.hpp"

namespace amb::host::app {

class ServedCamera : public Camera {
public:
    ServedCamera(Camera &camera, epos::EposRobot &robot, can::BusClock &clock,
                 const can::LockstepClock *lockstep = nullptr, double slice_s = 0.01, double frame_wait_s = 10.0)
        : camera_(camera), robot_(robot), clock_(clock), lockstep_(lockstep), slice_s_(slice_s),
          frame_wait_s_(frame_wait_s) {}

    amb_intrinsics intrinsics() const override { return camera_.intrinsics(); }
    std::uint64_t dropped_frames() const override { return camera_.dropped_frames(); }
    Status grab(Frame &frame, double timeout_s) override;

private:
    Camera &camera_;
    epos::EposRobot &robot_;
    can::BusClock &clock_;
    const can::LockstepClock *lockstep_;
    double slice_s_, frame_wait_s_;
    std::uint64_t last_index_ = 0;  // of the last frame returned
};

}  // namespace amb::host::app
