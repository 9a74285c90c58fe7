// icp_allocations: counts the heap allocations of tracking frames with a surfel model (cloud + ICP, and
// a merge per frame) in the HandTracker's configuration, for amb bench icp. Not a test: a program the bench
// runs on its own frames.
//
//   libcore_icp_allocations MODEL FRAMES
// MODEL: int32 count, then count x (3 float position, 3 float normal, float radius).
// FRAMES: int32 width, int32 height, int32 count, then per frame width x height uint16 depth (mm),
// 16 double T_cam_box, 3 double box half sizes, 16 double T_guess (row-major).
// Prints {"frames": n, "allocations": a, "merge_allocations": m} for the frames after the first.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "component_memory.hpp"
#include "hand_tracker.hpp"

namespace {

template <class T>
bool read(std::ifstream &in, T *out, std::size_t count) {
    return static_cast<bool>(in.read(reinterpret_cast<char *>(out), static_cast<std::streamsize>(sizeof(T) * count)));
}

int fail(const char *what) {
    std::fprintf(stderr, "libcore_icp_allocations: %s\n", what);
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 3) return fail("usage: libcore_icp_allocations MODEL FRAMES");
    std::ifstream model_file(argv[1], std::ios::binary), frames_file(argv[2], std::ios::binary);
    int32_t surfels = 0, width = 0, height = 0, count = 0;
    if (!read(model_file, &surfels, 1) || surfels <= 0) return fail("cannot read the model");
    std::vector<float> record(7 * static_cast<std::size_t>(surfels));
    if (!read(model_file, record.data(), record.size())) return fail("the model is truncated");
    std::vector<float> positions, normals, radii;
    for (int32_t i = 0; i < surfels; ++i) {
        positions.insert(positions.end(), &record[7 * i], &record[7 * i + 3]);
        normals.insert(normals.end(), &record[7 * i + 3], &record[7 * i + 6]);
        radii.push_back(record[7 * i + 6]);
    }
    if (!read(frames_file, &width, 1) || !read(frames_file, &height, 1) || !read(frames_file, &count, 1) || count < 2)
        return fail("cannot read the frames' header");
    amb_intrinsics camera = amb::test::kinect_camera();
    if (camera.width != width || camera.height != height) return fail("the frames are not 640x480");

    const amb::host::HandTrackerConfig config = amb::host::hand_tracker_defaults(camera, 0.4, 4.0);
    auto cloud = amb::test::make_cloud(config.cloud);
    auto icp = amb::test::make_icp(config.icp);
    auto model = amb::test::make_surfel_model(config.surfels);
    if (cloud.status || icp.status || model.status) return fail("cannot create the components");
    std::vector<uint16_t> depth(static_cast<std::size_t>(width) * height);
    std::size_t allocations = 0, merge_allocations = 0;
    for (int32_t frame = 0; frame < count; ++frame) {
        amb_cloud_box box;
        double guess[16];
        if (!read(frames_file, depth.data(), depth.size()) || !read(frames_file, box.T_cam_box, 16) ||
            !read(frames_file, box.half_size_m, 3) || !read(frames_file, guess, 16))
            return fail("the frames are truncated");
        if (amb_surfel_model_set(model, surfels, positions.data(), normals.data(), radii.data(), nullptr, nullptr))
            return fail(amb_surfel_model_last_error(model));
        const amb_depth_image image{depth.data(), width, height, width};
        amb_icp_result result;
        const amb_oriented_points view = amb_surfel_model_points(model);
        {
            amb::test::CountAllocations scope;  // the first frame warms up, like every later one
            if (amb_cloud_from_frame(cloud, &image, nullptr, &box)) return fail(amb_cloud_last_error(cloud));
            amb_icp_align(icp, &view, cloud, guess, &result);
            if (frame > 0) allocations += scope.count();
        }
        {
            amb::test::CountAllocations scope;
            if (amb_surfel_model_merge(model, cloud, result.T_cam_model, nullptr)) return fail(amb_surfel_model_last_error(model));
            if (frame > 0) merge_allocations += scope.count();
        }
    }
    std::printf("{\"frames\": %d, \"allocations\": %zu, \"merge_allocations\": %zu}\n", count - 1, allocations,
                merge_allocations);
    return 0;
}
