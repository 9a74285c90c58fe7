// find_hand_layer.cpp: the chain's first look at the hand: LocateHandWithWave (Sec. 4.2.1), one episode
// or, when the first is inconclusive, a second at another frequency.
#include "hand_location_file.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"

namespace amb::host {
namespace {

class FindHandLayer : public Layer {
public:
    std::string name() const override { return "find_hand"; }
    std::string missing_input(const ChainProducts &) const override { return ""; }

    Status run(LayerContext &c, LayerRecord &record) override {
        const amb_intrinsics k = c.camera.intrinsics();
        std::unique_ptr<LocateHandWithWave> locate;
        if (Status s = LocateHandWithWave::create(locate_hand_config(c.robot_config, k, c.settings.find_hand), locate); !s)
            return s;
        c.set_step("waving " + c.settings.find_hand.wave_joint);
        HandLocation location;
        if (Status s = locate->locate(c.robot, c.camera, location); !s) return s;
        record.figures = hand_location_figures(location);
        if (location.outcome != HandLocationOutcome::found)
            return Status::error(Status::Code::not_found, "the hand was not found: " + location.reason);
        std::vector<double> readings;
        if (Status s = read_readings(c.robot, readings); !s) return s;
        if (Status s = write_hand_location(c.folder, name(), location, k.width, k.height, readings, record); !s) return s;
        record.reason = location.reason;
        c.products.hand = std::move(location);
        c.products.hand_readings = readings;
        return Status::ok();
    }

    Status load(LayerContext &c, const LayerRecord &record) override { return load_hand_location(c, name(), record); }
};

}  // namespace

std::unique_ptr<Layer> make_find_hand_layer() { return std::make_unique<FindHandLayer>(); }

}  // namespace amb::host
