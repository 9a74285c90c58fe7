// centre_hand.cpp: the loop of Algorithm 1 over LocateHandWithWave, BuildJacobian and Eq. 4.7.
#include "centre_hand.hpp"

#include <cmath>

#include "unidirectional_move.hpp"

namespace amb::host {

Status CentreHand::create(const CentreHandConfig &config, std::unique_ptr<CentreHand> &out) {
    if (!(config.gain > 0) || !(config.epsilon_hand_px > 0) || config.max_iterations < 0 || !(config.max_step_rad > 0))
        return Status::error(Status::Code::invalid_argument,
                             "centre hand: gain, epsilon_hand_px and max_step_rad must be > 0, max_iterations >= 0");
    std::unique_ptr<CentreHand> made(new CentreHand(config));
    if (Status s = LocateHandWithWave::create(config.locate, made->locate_); !s) return s;
    if (Status s = BuildJacobian::create(config.jacobian, made->build_jacobian_); !s) return s;
    out = std::move(made);
    return Status::ok();
}

std::vector<ComponentMemory> CentreHand::memory() const {
    std::vector<ComponentMemory> memory = locate_->memory();
    for (const ComponentMemory &m : build_jacobian_->memory()) memory.push_back(m);
    return memory;
}

Status CentreHand::run(Robot &robot, Camera &camera, CentringResult &result, const HandLocation *located) {
    result = CentringResult();
    const amb_intrinsics &k = config_.jacobian.camera;
    const double centre_u = k.cx, centre_v = k.cy;  // x_c
    HandLocation location;
    if (located) location = *located;
    else if (Status s = locate_->locate(robot, camera, location); !s) return s;
    result.locations.push_back(location);
    for (int iteration = 0;; ++iteration) {
        if (location.outcome != HandLocationOutcome::found) {
            result.reason = "the hand was not found: " + location.reason;
            return Status::ok();
        }
        const double distance = std::hypot(centre_u - location.x, centre_v - location.y);
        if (distance <= config_.epsilon_hand_px) {
            result.centred = true;
            result.reason = "the hand is within epsilon_hand of the centre";
            return Status::ok();
        }
        if (iteration == config_.max_iterations) {
            result.reason = "max_iterations reached";
            return Status::ok();
        }
        CentringIteration pass;
        if (Status s = build_jacobian_->build(robot, camera, location, pass.jacobian); !s) return s;
        pass.u = pass.jacobian.u;
        pass.v = pass.jacobian.v;

        std::vector<double> positions(robot.joint_count());
        double now;
        if (Status s = robot.read_positions(positions.data(), &now); !s) return s;
        CentringStepInput input;
        input.jacobian = pass.jacobian.columns;
        input.error_u = centre_u - pass.u;
        input.error_v = centre_v - pass.v;
        input.gain = config_.gain;
        input.max_step_rad = config_.max_step_rad;
        for (std::size_t j : config_.jacobian.joints) {
            input.positions.push_back(positions[j]);
            input.limits.push_back(config_.jacobian.limits[j]);
        }
        pass.step = centring_step(input);
        // Each joint arrives from the side its exploratory move went, so its play sits where J was measured.
        UnidirectionalMove step{positions, {}, {}, config_.jacobian.take_up_rad};
        for (std::size_t i = 0; i < config_.jacobian.joints.size(); ++i) {
            step.targets[config_.jacobian.joints[i]] = pass.step.target_rad[i];
            if (pass.jacobian.directions[i] == 0) continue;
            step.joints.push_back(config_.jacobian.joints[i]);
            step.directions.push_back(pass.jacobian.directions[i]);
        }
        // A target outside the limits is refused before anything moves.
        if (Status s = move_unidirectionally(robot, step, config_.jacobian.limits, config_.jacobian.max_speeds_rad_s, 20.0); !s)
            return s;
        // The arm rings after the step: the wave waits until the hand is still where the step aimed it.
        if (Status s = build_jacobian_->wait_until_still(camera, centre_u, centre_v); !s) return s;
        result.iterations.push_back(pass);

        if (Status s = locate_->locate(robot, camera, location); !s) return s;
        result.locations.push_back(location);
    }
}

}  // namespace amb::host
