// layers.hpp: the chain's layers (chain.hpp), one file each.
#pragma once

#include <memory>

#include "chain.hpp"

namespace amb::host {

std::unique_ptr<Layer> make_find_hand_layer();
std::unique_ptr<Layer> make_centre_layer();
std::unique_ptr<Layer> make_hand_model_layer();
std::unique_ptr<Layer> make_kinematics_layer();

// The joints' readings now.
Status read_readings(Robot &robot, std::vector<double> &readings);

// The hand_model layer's files of a finished record read back: a tracker of config with the saved model,
// carrying on from the saved pose (the joints must be where the layer ended).
Status load_hand_tracker(const ModelsFolder &folder, const LayerRecord &record, const HandTrackerConfig &config,
                         std::unique_ptr<HandTracker> &out);

}  // namespace amb::host
