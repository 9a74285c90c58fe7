// record_command.cpp: amb-host record URI OUT.oni: depth and colour of an OpenNI2 device into an .oni file
// with openni::Recorder, to be played back through OpenNI2's own file driver (OniFile).
//
// Depth is recorded losslessly (OpenNI2's 16z codec); colour uncompressed, or as JPEG with --lossy-colour.
// Recordings and fixtures are read one frame per grab, so none is missed; recording stops at their end,
// after --frames N frames, or when a live device sends nothing for two seconds.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "commands.hpp"
#include "openni2_camera.hpp"

namespace amb::host::app {

namespace {

constexpr double kFrameTimeoutS = 2.0;

int usage() {
    std::fprintf(stderr, "usage: amb-host record URI OUT.oni [--frames N] [--lossy-colour]\n"
                         "  URI: an OpenNI2 device URI, \"\" for the first device, a recording (.oni) or\n"
                         "       amb-fixture:FOLDER (the project's driver must be installed, see its README)\n");
    return exit_usage;
}

}  // namespace

int run_record(int argc, char **argv) {
    if (argc < 3) return usage();
    OpenNI2CameraConfig config;
    config.uri = argv[1];
    config.playback_speed = -1.0f;
    const std::string out = argv[2];
    long frames_wanted = 0;
    bool lossy_colour = false;
    for (int i = 3; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--lossy-colour")) {
            lossy_colour = true;
        } else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) {
            char *end = nullptr;
            frames_wanted = std::strtol(argv[++i], &end, 10);
            if (*end || frames_wanted <= 0) {
                std::fprintf(stderr, "amb-host record: --frames needs a positive whole number, not '%s'\n", argv[i]);
                return exit_usage;
            }
        } else {
            std::fprintf(stderr, "amb-host record: unknown argument '%s'\n", argv[i]);
            return usage();
        }
    }

    std::unique_ptr<OpenNI2Camera> camera;
    Status status = OpenNI2Camera::open(config, camera);
    if (!status) {
        std::fprintf(stderr, "amb-host record: %s\n", status.message().c_str());
        return exit_failure;
    }
    openni::Recorder recorder;
    if (recorder.create(out.c_str()) != openni::STATUS_OK ||
        recorder.attach(camera->depth_stream(), false) != openni::STATUS_OK ||
        recorder.attach(camera->colour_stream(), lossy_colour) != openni::STATUS_OK ||
        recorder.start() != openni::STATUS_OK) {
        std::fprintf(stderr, "amb-host record: cannot record into %s: %s\n", out.c_str(),
                     openni::OpenNI::getExtendedError());
        return exit_failure;
    }
    long recorded = 0;
    Frame frame;
    while (frames_wanted == 0 || recorded < frames_wanted) {
        status = camera->grab(frame, kFrameTimeoutS);
        if (!status) break;
        ++recorded;
    }
    recorder.stop();
    recorder.destroy();
    // The end of a recording or fixture, or a live device falling silent, ends a recording without a count.
    const bool ended = status.code() == Status::Code::not_found ||
                       (frames_wanted == 0 && status.code() == Status::Code::timeout && recorded > 0);
    if (!status && !ended) {
        std::fprintf(stderr, "amb-host record: %s (%ld frames recorded into %s)\n", status.message().c_str(),
                     recorded, out.c_str());
        return exit_failure;
    }
    std::printf("recorded %ld frames (%llu dropped) into %s\n", recorded,
                static_cast<unsigned long long>(camera->dropped_frames()), out.c_str());
    return recorded > 0 ? exit_ok : exit_failure;
}

}  // namespace amb::host::app
