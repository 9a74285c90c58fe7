// box_frame_allocations: counts the heap allocations per frame of the box tracker's loop for `amb bench box`:
// the frame preparation (OpenCV: smoothing, Sobel, Canny, hue-saturation) and libcore's tracking, planar and
// full, each counted on its own over recorded colour frames.
//
//     box_frame_allocations SCENE
// SCENE is a text file: "width height fx fy cx cy", the edge-point count and one "x y" per edge point, the
// hinge "first second", T_cam_box (16 numbers, row-major) and the hinge angle of the first frame, the path
// of a raw file of R G B frames (width * height * 3 bytes each) and their count, then the planar and the full
// step's options, each "mode planar_hinge max_translation_m max_rotation_rad max_hinge_change_rad
// max_evaluations" (amb_box_track_options). Prints one JSON object.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "amb/amb.h"
#include "frame_preparation.hpp"
#include "amb/host/libcore_component.hpp"

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s SCENE\n", argv[0]);
        return 2;
    }
    std::ifstream scene(argv[1]);
    amb_intrinsics camera{};
    int points = 0;
    scene >> camera.width >> camera.height >> camera.fx >> camera.fy >> camera.cx >> camera.cy >> points;
    std::vector<double> outline(2 * static_cast<std::size_t>(points));
    for (double &v : outline) scene >> v;
    int32_t hinge[2];
    amb_box_state state{};
    std::string frames_path;
    int frame_count = 0;
    scene >> hinge[0] >> hinge[1];
    for (double &v : state.T_cam_box) scene >> v;
    scene >> state.hinge_angles_rad[0] >> frames_path >> frame_count;
    amb_box_track_options steps[2]{};  // planar, full
    for (amb_box_track_options &o : steps)
        scene >> o.mode >> o.planar_hinge >> o.max_translation_m >> o.max_rotation_rad >> o.max_hinge_change_rad >>
            o.max_evaluations;
    if (!scene) {
        std::fprintf(stderr, "%s: the scene file is incomplete\n", argv[1]);
        return 2;
    }
    std::ifstream raw(frames_path, std::ios::binary);
    const std::size_t frame_bytes = 3 * static_cast<std::size_t>(camera.width) * camera.height;
    std::vector<std::uint8_t> frames(frame_bytes * frame_count);
    if (!raw.read(reinterpret_cast<char *>(frames.data()), static_cast<std::streamsize>(frames.size()))) {
        std::fprintf(stderr, "%s: fewer than %d frames\n", frames_path.c_str(), frame_count);
        return 2;
    }

    amb::host::LibcoreComponent<amb_box_model> model;
    amb::host::LibcoreComponent<amb_box_tracker> tracker;
    const amb_box_model_config model_config{points, 4, 400, 0.01};
    amb_box_tracker_config tracker_config{camera, 16, 16, 0.025, 1, 0.3, 1.5, 2000, 3, 10};
    if (!model.create(model_config, amb_box_model_check_config, amb_box_model_bytes_required, amb_box_model_init, "model") ||
        !tracker.create(tracker_config, amb_box_tracker_check_config, amb_box_tracker_bytes_required, amb_box_tracker_init,
                        "tracker") ||
        amb_box_model_set_outline(model.handle, outline.data(), points, nullptr) != AMB_OK ||
        amb_box_model_set_hinges(model.handle, hinge, 1) != AMB_OK) {
        std::fprintf(stderr, "the model or the tracker refused the scene\n");
        return 1;
    }
    amb::host::BoxFramePreparer preparer(camera.width, camera.height, amb::host::EdgeSettings{});
    preparer.prepare(frames.data(), 3 * camera.width);
    amb_box_frame frame = preparer.frame();
    amb_box_tracker_learn_colour(tracker.handle, model.handle, &frame, &state);
    std::size_t prepare_allocations = 0, track_allocations[2] = {0, 0};
    for (int step = 0; step < 2; ++step) {
        amb_box_state tracked = state;
        for (int i = 0; i < frame_count; ++i) {
            {
                amb::test::CountAllocations scope;
                preparer.prepare(frames.data() + frame_bytes * i, 3 * camera.width);
                if (step == 0) prepare_allocations += scope.count();
            }
            frame = preparer.frame();
            amb_box_track_result result{};
            amb::test::CountAllocations scope;
            amb_box_tracker_track(tracker.handle, model.handle, &frame, &tracked, &steps[step], &result);
            track_allocations[step] += scope.count();
        }
    }
    std::printf("{\"frames\": %d, \"prepare_allocations\": %zu, \"track_allocations\": %zu, "
                "\"full_track_allocations\": %zu}\n",
                frame_count, prepare_allocations, track_allocations[0], track_allocations[1]);
    return 0;
}
