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

}  // namespace amb::host
