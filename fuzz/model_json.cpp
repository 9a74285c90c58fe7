// Fuzz target: a kinematic model's JSON. A model that reads writes back to JSON that reads to the same
// text again.
#include "fuzz_input.hpp"
#include "model_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    amb::host::KinematicModel model, again;
    if (!amb::host::model_from_json(amb::fuzz::text(data, size), "fuzz.json", model)) return 0;
    const std::string written = amb::host::model_to_json(model);
    if (!amb::host::model_from_json(written, "written.json", again))
        amb::fuzz::property_failed("model_json", "a model read does not read back once written");
    if (amb::host::model_to_json(again) != written) amb::fuzz::property_failed("model_json", "a model written reads back different");
    return 0;
}
