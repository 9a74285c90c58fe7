// Fuzz target: PLY point clouds and surfel models (ASCII and binary of either byte order). A surfel model
// that reads writes back to bytes that read to the same bytes again; every point read is finite.
#include <cmath>

#include "fuzz_input.hpp"
#include "point_cloud_ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string input = amb::fuzz::text(data, size);
    amb::host::PointCloud cloud;
    if (amb::host::parse_point_cloud_ply(input, "fuzz.ply", cloud)) {
        for (float v : cloud.points)
            if (!std::isfinite(v)) amb::fuzz::property_failed("ply", "a point that is not finite");
        if (!cloud.normals.empty() && cloud.normals.size() != cloud.points.size())
            amb::fuzz::property_failed("ply", "normals for some points only");
    }
    amb::host::SurfelModelData model, again;
    if (!amb::host::parse_surfel_ply(input, "fuzz.ply", model)) return 0;
    std::string written, rewritten;
    if (!amb::host::surfel_ply_bytes(model, "the model", written) ||
        !amb::host::parse_surfel_ply(written, "written.ply", again) ||
        !amb::host::surfel_ply_bytes(again, "the model", rewritten))
        amb::fuzz::property_failed("ply", "a surfel model read does not read back once written");
    if (rewritten != written) amb::fuzz::property_failed("ply", "a surfel model written reads back different");
    return 0;
}
