// hand_location_file.cpp: the location as JSON, the rest frame as binary PGM (P5, 8 bits).
#include "hand_location_file.hpp"

#include <cstdio>

namespace amb::host {
namespace {

const char *outcome_name(HandLocationOutcome outcome) {
    switch (outcome) {
    case HandLocationOutcome::found: return "found";
    case HandLocationOutcome::ambiguous: return "ambiguous";
    default: return "not_found";
    }
}

std::string pgm(const std::vector<std::uint8_t> &grey, int width, int height) {
    char header[64];
    std::snprintf(header, sizeof header, "P5\n%d %d\n255\n", width, height);
    return std::string(header) + std::string(grey.begin(), grey.end());
}

// The pixels of a P5 PGM of exactly width x height and maxval 255.
bool pgm_pixels(const std::string &bytes, int width, int height, std::vector<std::uint8_t> &grey) {
    char header[64];
    std::snprintf(header, sizeof header, "P5\n%d %d\n255\n", width, height);
    const std::string expected = header;
    if (bytes.compare(0, expected.size(), expected) != 0) return false;
    if (bytes.size() != expected.size() + static_cast<std::size_t>(width) * height) return false;
    grey.assign(bytes.begin() + static_cast<std::ptrdiff_t>(expected.size()), bytes.end());
    return true;
}

}  // namespace

nlohmann::json hand_location_figures(const HandLocation &location) {
    nlohmann::json episodes = nlohmann::json::array();
    for (const WaveEpisodeResult &e : location.episodes)
        episodes.push_back({{"frequency_hz", e.motion.frequency_hz}, {"amplitude_rad", e.motion.amplitude_rad},
                            {"frames", e.frames}, {"matching_sets", e.components.size()}});
    return {{"outcome", outcome_name(location.outcome)},
            {"box", {location.box.x, location.box.y, location.box.width, location.box.height}},
            {"centre_px", {location.x, location.y}},
            {"blocks", location.blocks},
            {"episodes", episodes}};
}

Status write_hand_location(ModelsFolder &folder, const std::string &name, const HandLocation &location, int width,
                           int height, const std::vector<double> &readings, LayerRecord &record) {
    if (location.outcome != HandLocationOutcome::found || location.episodes.empty())
        return Status::error(Status::Code::invalid_argument, name + ": only a found hand is written");
    const WaveEpisodeResult &episode = location.episodes.back();
    std::string mask;
    for (std::uint8_t b : location.block_mask) mask += b ? '1' : '0';
    nlohmann::json json = hand_location_figures(location);
    json["reason"] = location.reason;
    json["blocks_x"] = episode.blocks_x;
    json["blocks_y"] = episode.blocks_y;
    json["block_mask"] = mask;
    json["rest_time_s"] = episode.rest_time_s;
    json["readings"] = readings;
    if (episode.rest_image.size() != static_cast<std::size_t>(width) * height)
        return Status::error(Status::Code::invalid_argument, name + ": the rest frame is not the camera's size");
    if (Status s = folder.write(name + ".json", json.dump(2) + "\n", record); !s) return s;
    return folder.write(name + "_rest.pgm", pgm(episode.rest_image, width, height), record);
}

Status read_hand_location(const ModelsFolder &folder, const std::string &name, const LayerRecord &record, int width,
                          int height, HandLocation &location, std::vector<double> &readings) {
    std::string text, image;
    if (Status s = folder.read(name + ".json", record, text); !s) return s;
    if (Status s = folder.read(name + "_rest.pgm", record, image); !s) return s;
    const std::string where = folder.file(name + ".json");
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    location = HandLocation{};
    WaveEpisodeResult episode;
    try {
        if (j.at("outcome").get<std::string>() != "found")
            return Status::error(Status::Code::invalid_argument, where + ": the hand was not found");
        const auto box = j.at("box").get<std::vector<int>>();
        const auto centre = j.at("centre_px").get<std::vector<double>>();
        if (box.size() != 4 || centre.size() != 2)
            return Status::error(Status::Code::invalid_argument, where + ": box must be 4 numbers, centre_px 2");
        location.outcome = HandLocationOutcome::found;
        location.reason = j.at("reason").get<std::string>();
        location.box = {box[0], box[1], box[2], box[3]};
        location.x = centre[0];
        location.y = centre[1];
        location.blocks = j.at("blocks").get<int>();
        episode.blocks_x = j.at("blocks_x").get<int>();
        episode.blocks_y = j.at("blocks_y").get<int>();
        episode.rest_time_s = j.at("rest_time_s").get<double>();
        const std::string mask = j.at("block_mask").get<std::string>();
        if (episode.blocks_x <= 0 || episode.blocks_y <= 0 ||
            mask.size() != static_cast<std::size_t>(episode.blocks_x) * episode.blocks_y ||
            mask.find_first_not_of("01") != std::string::npos)
            return Status::error(Status::Code::invalid_argument, where + ": block_mask must be blocks_x x blocks_y of 0 and 1");
        for (char c : mask) location.block_mask.push_back(c == '1');
        readings = j.at("readings").get<std::vector<double>>();
    } catch (const nlohmann::json::exception &e) {
        return Status::error(Status::Code::invalid_argument, where + ": not a hand location: " + e.what());
    }
    if (!pgm_pixels(image, width, height, episode.rest_image))
        return Status::error(Status::Code::invalid_argument,
                             folder.file(name + "_rest.pgm") + ": not a " + std::to_string(width) + "x" +
                                 std::to_string(height) + " 8-bit PGM");
    location.episodes.push_back(std::move(episode));
    return Status::ok();
}

Status load_hand_location(LayerContext &c, const std::string &name, const LayerRecord &record) {
    const amb_intrinsics k = c.camera.intrinsics();
    HandLocation location;
    if (Status s = read_hand_location(c.folder, name, record, k.width, k.height, location, c.products.hand_readings); !s)
        return s;
    c.products.hand = std::move(location);
    return Status::ok();
}

}  // namespace amb::host
