// hand_tracker_allocations: counts the heap allocations of HandTracker::track (the colour path included)
// and HandTracker::merge on a bench's frames, with the tracker the chain's hand_model layer left in a models
// folder (its robot description's settings, box and hand frame). Not a test: a program amb bench icp runs.
//
//   hand_tracker_allocations ROBOT_FILE MODELS_FOLDER SURFELS_PLY FRAMES
// SURFELS_PLY: the model to track with (the bench's cut of the folder's). FRAMES: int32 width, int32 height,
// int32 count, then per frame width x height uint16 depth (mm), width x height x 3 uint8 rgb, 16 double
// T_cam_model to start from (row-major). Every frame starts from SURFELS_PLY again.
// Prints {"frames": n, "allocations": a, "merge_allocations": m} for the frames after the first.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "config/robot_config.hpp"
#include "behaviour_settings.hpp"
#include "hand_tracker.hpp"
#include "layer_configs.hpp"
#include "layers.hpp"
#include "models_folder.hpp"
#include "point_cloud_ply.hpp"

namespace {

template <class T>
bool read(std::ifstream &in, T *out, std::size_t count) {
    return static_cast<bool>(in.read(reinterpret_cast<char *>(out), static_cast<std::streamsize>(sizeof(T) * count)));
}

int fail(const std::string &what) {
    std::fprintf(stderr, "hand_tracker_allocations: %s\n", what.c_str());
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    using namespace amb::host;
    if (argc != 5) return fail("usage: hand_tracker_allocations ROBOT_FILE MODELS_FOLDER SURFELS_PLY FRAMES");
    RobotConfig robot;
    BehaviourSettings settings;
    ModelsFolder folder;
    LayerRecord record;
    SurfelModelData surfels;
    if (Status s = load_robot_config(argv[1], robot); !s) return fail(s.message());
    if (Status s = read_behaviour_settings(robot, "", settings); !s) return fail(s.message());
    if (Status s = folder.open(argv[2], true); !s) return fail(s.message());
    if (Status s = folder.finished("hand_model", record); !s) return fail(s.message());
    if (Status s = read_surfel_ply(argv[3], surfels); !s) return fail(s.message());
    const CameraConfig &k = robot.camera;
    const amb_intrinsics camera{k.fx, k.fy, k.cx, k.cy, k.width, k.height};
    std::unique_ptr<HandTracker> tracker;
    if (Status s = load_hand_tracker(folder, record, hand_tracker_config(robot, camera, settings.hand_model), tracker); !s)
        return fail(s.message());

    std::ifstream frames_file(argv[4], std::ios::binary);
    int32_t width = 0, height = 0, count = 0;
    if (!read(frames_file, &width, 1) || !read(frames_file, &height, 1) || !read(frames_file, &count, 1) || count < 2)
        return fail("cannot read the frames' header");
    if (width != camera.width || height != camera.height) return fail("the frames are not the camera's size");
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    std::vector<uint16_t> depth(pixels);
    std::vector<uint8_t> rgb(3 * pixels);
    HandTrackerPose pose = tracker->pose();
    std::size_t allocations = 0, merge_allocations = 0;
    for (int32_t index = 0; index < count; ++index) {
        if (!read(frames_file, depth.data(), depth.size()) || !read(frames_file, rgb.data(), rgb.size()) ||
            !read(frames_file, pose.T_cam_model.data(), 16))
            return fail("the frames are truncated");
        if (Status s = tracker->restore(surfels, pose); !s) return fail(s.message());
        const Frame frame{depth.data(), rgb.data(), width, height, 0.0, static_cast<std::uint64_t>(index)};
        HandObservation observation;
        {
            amb::test::CountAllocations scope;  // the first frame warms up, like every later one
            if (Status s = tracker->track(frame, observation); !s) return fail(s.message());
            if (index > 0) allocations += scope.count();
        }
        {
            amb::test::CountAllocations scope;
            if (Status s = tracker->merge(); !s) return fail(s.message());
            if (index > 0) merge_allocations += scope.count();
        }
    }
    std::printf("{\"frames\": %d, \"allocations\": %zu, \"merge_allocations\": %zu}\n", count - 1, allocations,
                merge_allocations);
    return 0;
}
