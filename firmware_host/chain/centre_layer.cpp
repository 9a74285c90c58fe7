// centre_layer.cpp: CentreHand (Algorithm 1, Sec. 4.2.2) from the hand's location by find_hand when there
// is one. The layer fails only when the hand is lost; a hand still beyond epsilon_hand after max_iterations
// is in view and goes on, with its distance in the figures.
#include <cmath>

#include "hand_location_file.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"

namespace amb::host {
namespace {

class CentreLayer : public Layer {
public:
    std::string name() const override { return "centre"; }
    std::string missing_input(const ChainProducts &) const override { return ""; }

    Status run(LayerContext &c, LayerRecord &record) override {
        const amb_intrinsics k = c.camera.intrinsics();
        std::unique_ptr<CentreHand> centre;
        if (Status s = CentreHand::create(centre_hand_config(c.robot_config, k, c.settings), centre); !s) return s;
        c.set_step("centring the hand");
        CentringResult result;
        const HandLocation *located = c.products.hand ? &*c.products.hand : nullptr;
        if (Status s = centre->run(c.robot, c.camera, result, located); !s) return s;
        const HandLocation &last = result.locations.back();
        nlohmann::json path = nlohmann::json::array();
        for (const HandLocation &l : result.locations)
            path.push_back(l.outcome == HandLocationOutcome::found ? nlohmann::json{l.x, l.y} : nlohmann::json(nullptr));
        // Each step of Algorithm 1: which joints' image Jacobian columns were measured (the hand's template
        // found again after the joint's exploratory move), the step of Eq. 4.7, and whether a limit cut it.
        nlohmann::json steps = nlohmann::json::array();
        for (const CentringIteration &pass : result.iterations) {
            std::vector<bool> measured(pass.jacobian.measured.begin(), pass.jacobian.measured.end());
            steps.push_back({{"measured", measured}, {"step_rad", pass.step.step_rad}, {"limited", pass.step.limited}});
        }
        record.figures = {{"centred", result.centred}, {"iterations", result.iterations.size()}, {"path_px", path},
                          {"steps", steps}, {"located", hand_location_figures(last)}};
        if (last.outcome != HandLocationOutcome::found) return Status::error(Status::Code::not_found, result.reason);
        record.figures["error_px"] = std::hypot(last.x - k.cx, last.y - k.cy);
        std::vector<double> readings;
        if (Status s = read_readings(c.robot, readings); !s) return s;
        if (Status s = write_hand_location(c.folder, name(), last, k.width, k.height, readings, record); !s) return s;
        record.reason = result.reason;
        c.products.hand = last;
        c.products.hand_readings = readings;
        c.products.centred = result.centred;
        return Status::ok();
    }

    Status load(LayerContext &c, const LayerRecord &record) override {
        c.products.centred = record.figures.value("centred", false);
        return load_hand_location(c, name(), record);
    }
};

}  // namespace

std::unique_ptr<Layer> make_centre_layer() { return std::make_unique<CentreLayer>(); }

}  // namespace amb::host
