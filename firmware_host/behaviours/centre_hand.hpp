// centre_hand.hpp: Algorithm 1 (Sec. 4.2.2): locate the hand with a wave, then until it is within
// epsilon_hand of the image centre x_c: BuildJacobian, step delta_theta = k J^+ (x_c - x) (Eq. 4.7),
// LocateHandWithWave again.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "centring_step.hpp"
#include "image_jacobian.hpp"
#include "locate_hand_with_wave.hpp"

namespace amb::host {

struct CentreHandConfig {
    LocateHandConfig locate;
    ImageJacobianConfig jacobian;       // its joints are the ones that centre the hand
    double gain = 1.0;                  // k of Eq. 4.7
    double epsilon_hand_px = 5.0;       // |x_c - x| at which the hand is centred
    int max_iterations = 3;             // steps of Algorithm 1's loop at most
    double max_step_rad = 0.5;          // no joint moves further in one step
};

// One pass of Algorithm 1's loop.
struct CentringIteration {
    double u = 0.0, v = 0.0;            // x before the step (after the exploratory moves), pixels
    ImageJacobian jacobian;
    CentringStepResult step;
};

struct CentringResult {
    bool centred = false;               // |x_c - x| <= epsilon_hand at the end
    std::string reason;                 // why it stopped
    std::vector<HandLocation> locations;  // every LocateHandWithWave, in order: the centring path
    std::vector<CentringIteration> iterations;
};

class CentreHand {
public:
    static Status create(const CentreHandConfig &config, std::unique_ptr<CentreHand> &out);
    // located: the hand's location at the robot's current pose when it is known already (the chain's
    // find_hand layer); otherwise the loop starts with LocateHandWithWave, as Algorithm 1 does.
    Status run(Robot &robot, Camera &camera, CentringResult &result, const HandLocation *located = nullptr);
    // Its libcore components' memory: its own wave episode's and the Jacobian's template tracker.
    std::vector<ComponentMemory> memory() const;

private:
    explicit CentreHand(const CentreHandConfig &config) : config_(config) {}
    CentreHandConfig config_;
    std::unique_ptr<LocateHandWithWave> locate_;
    std::unique_ptr<BuildJacobian> build_jacobian_;
};

}  // namespace amb::host
