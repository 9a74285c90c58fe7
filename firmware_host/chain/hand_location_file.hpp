// hand_location_file.hpp: the hand's location by its wave as files of the models folder, so that a later
// layer can start from it after --resume: NAME.json (the outcome, the box and its centre, the block mask
// of the final episode) and NAME_rest.pgm (that episode's last grey frame, the hand at rest, which
// BuildJacobian's template comes from).
#pragma once

#include <string>
#include <vector>

#include "chain.hpp"
#include "locate_hand_with_wave.hpp"
#include "models_folder.hpp"

namespace amb::host {

// The location's figures for run.jsonl (outcome, box, centre, blocks, episodes).
nlohmann::json hand_location_figures(const HandLocation &location);

// width and height: the camera's image, the rest frame's size.
Status write_hand_location(ModelsFolder &folder, const std::string &name, const HandLocation &location, int width,
                           int height, const std::vector<double> &readings, LayerRecord &record);
Status read_hand_location(const ModelsFolder &folder, const std::string &name, const LayerRecord &record, int width,
                          int height, HandLocation &location, std::vector<double> &readings);
// The same into the chain's products, for the camera's image size (a layer's load(), --resume).
Status load_hand_location(LayerContext &context, const std::string &name, const LayerRecord &record);

}  // namespace amb::host
