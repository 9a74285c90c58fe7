// openni2_probe.cpp: reads a device through OpenNI2Camera (or, with --bare, through OpenNI2 alone) and
// prints one JSON object: per-frame index, time and CRC-32 of depth and colour, the dropped frames, how the
// stream ended, the copy time per frame and the heap allocations of the whole process from the end of a
// warm-up to the last frame (--bare: the same frames through OpenNI2 alone, what OpenNI2 and the driver
// allocate on their own).
// The tests and `amb eval openni` compare these against the fixture they made; --dump DIR also writes the
// raw pixels (DIR/NNNNNN.depth, DIR/NNNNNN.rgb) for exact comparisons.
//
//     openni2_probe URI [--speed S] [--frames N] [--dump DIR] [--bare]
#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <OpenNI.h>

#include "allocation_counter.hpp"
#include "openni2_camera.hpp"

namespace {

constexpr int kWarmUpFrames = 3;  // OpenNI2 fills its frame pools during the first frames
constexpr double kTimeoutS = 5.0;

struct FrameRecord {
    std::uint64_t index;
    double time_s;
    unsigned long depth_crc, rgb_crc;
};

struct Run {
    std::vector<FrameRecord> frames;
    std::uint64_t dropped = 0;
    std::size_t allocations = 0, counted_frames = 0;
    double copy_seconds = 0.0;
    std::string end_code = "ok", end_message;
    amb_intrinsics intrinsics{};
};

bool write_raw(const std::string &path, const void *data, std::size_t bytes) {
    int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return false;
    bool ok = ::write(fd, data, bytes) == ssize_t(bytes);
    return ::close(fd) == 0 && ok;
}

const char *code_name(amb::host::Status::Code code) {
    using Code = amb::host::Status::Code;
    switch (code) {
    case Code::ok: return "ok";
    case Code::invalid_argument: return "invalid_argument";
    case Code::out_of_limits: return "out_of_limits";
    case Code::timeout: return "timeout";
    case Code::device_error: return "device_error";
    case Code::fault: return "fault";
    case Code::io_error: return "io_error";
    case Code::not_found: return "not_found";
    }
    return "unknown";
}

void note(Run &run, std::uint64_t index, double time_s, const void *depth, const void *rgb, std::size_t pixels,
          const std::string &dump) {
    run.frames.push_back({index, time_s, crc32(0, static_cast<const Bytef *>(depth), uInt(2 * pixels)),
                          crc32(0, static_cast<const Bytef *>(rgb), uInt(3 * pixels))});
    if (!dump.empty()) {
        char stem[32];
        std::snprintf(stem, sizeof stem, "/%06zu", run.frames.size() - 1);
        write_raw(dump + stem + ".depth", depth, 2 * pixels);
        write_raw(dump + stem + ".rgb", rgb, 3 * pixels);
    }
}

// OpenNI2Camera, frame after frame.
Run run_camera(const amb::host::OpenNI2CameraConfig &config, long max_frames, const std::string &dump) {
    Run run;
    run.frames.reserve(std::size_t(max_frames > 0 ? max_frames : 100000));
    std::unique_ptr<amb::host::OpenNI2Camera> camera;
    amb::host::Status status = amb::host::OpenNI2Camera::open(config, camera);
    if (!status) {
        run.end_code = code_name(status.code());
        run.end_message = status.message();
        return run;
    }
    run.intrinsics = camera->intrinsics();
    amb::host::Frame frame;
    amb::test::CountAllocations scope;
    std::size_t counting_from = 0;
    while (max_frames <= 0 || long(run.frames.size()) < max_frames) {
        if (run.frames.size() == kWarmUpFrames) counting_from = scope.count();
        status = camera->grab(frame, kTimeoutS);
        if (!status) break;
        if (run.frames.size() >= kWarmUpFrames) {
            run.allocations = scope.count() - counting_from;
            ++run.counted_frames;
        }
        note(run, frame.index, frame.time_s, frame.depth_mm, frame.rgb, std::size_t(frame.width) * frame.height, dump);
    }
    run.end_code = code_name(status.code());
    run.end_message = status.message();
    run.dropped = camera->dropped_frames();
    run.copy_seconds = camera->copy_seconds();
    return run;
}

// The same frames read through OpenNI2 directly, copied nowhere: what OpenNI2 itself allocates per frame.
Run run_bare(const amb::host::OpenNI2CameraConfig &config, long max_frames) {
    Run run;
    run.frames.reserve(std::size_t(max_frames > 0 ? max_frames : 100000));
    openni::OpenNI::initialize();
    openni::Device device;
    openni::VideoStream depth, colour;
    if (device.open(config.uri.c_str()) != openni::STATUS_OK || depth.create(device, openni::SENSOR_DEPTH) ||
        colour.create(device, openni::SENSOR_COLOR)) {
        run.end_code = "not_found";
        run.end_message = openni::OpenNI::getExtendedError();
        return run;
    }
    if (device.isFile()) {
        device.getPlaybackControl()->setRepeatEnabled(false);
        device.getPlaybackControl()->setSpeed(config.playback_speed);
    } else {
        device.setProperty(openni::DEVICE_PROPERTY_PLAYBACK_SPEED, config.playback_speed);
    }
    depth.start();
    colour.start();
    openni::VideoStream *streams[2] = {&depth, &colour};
    openni::VideoFrameRef refs[2];
    amb::test::CountAllocations scope;
    std::size_t counting_from = 0;
    while (max_frames <= 0 || long(run.frames.size()) < max_frames) {
        if (run.frames.size() == kWarmUpFrames && !refs[0].isValid() && !refs[1].isValid())
            counting_from = scope.count();
        int ready = -1;
        if (openni::OpenNI::waitForAnyStream(streams, 2, &ready, int(kTimeoutS * 1000)) != openni::STATUS_OK) break;
        streams[ready]->readFrame(&refs[ready]);
        if (!refs[0].isValid() || !refs[1].isValid()) continue;
        const std::uint64_t index = std::uint64_t(refs[0].getFrameIndex());
        const double time_s = double(refs[0].getTimestamp()) * 1e-6;
        refs[0].release();
        refs[1].release();
        if (run.frames.size() >= kWarmUpFrames) {
            run.allocations = scope.count() - counting_from;
            ++run.counted_frames;
        }
        run.frames.push_back({index, time_s, 0, 0});
    }
    depth.stop();
    colour.stop();
    depth.destroy();
    colour.destroy();
    device.close();
    openni::OpenNI::shutdown();
    return run;
}

void print_json_string(const std::string &text) {
    std::putchar('"');
    for (char c : text) {
        if (c == '"' || c == '\\') std::printf("\\%c", c);
        else if (static_cast<unsigned char>(c) < 0x20) std::printf("\\u%04x", c);
        else std::putchar(c);
    }
    std::putchar('"');
}

void print(const Run &run) {
    std::printf("{\"frames\": [");
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
        const FrameRecord &f = run.frames[i];
        std::printf("%s{\"index\": %llu, \"time_s\": %.6f, \"depth_crc\": %lu, \"rgb_crc\": %lu}", i ? ", " : "",
                    static_cast<unsigned long long>(f.index), f.time_s, f.depth_crc, f.rgb_crc);
    }
    const double frames = double(run.frames.size());
    std::printf("], \"dropped\": %llu, \"allocations\": %zu, \"counted_frames\": %zu, \"copy_ms_per_frame\": %.6f, "
                "\"intrinsics\": {\"fx\": %.9g, \"fy\": %.9g, \"cx\": %.9g, \"cy\": %.9g}, \"end_code\": \"%s\", "
                "\"end_message\": ",
                static_cast<unsigned long long>(run.dropped), run.allocations, run.counted_frames,
                frames > 0 ? 1e3 * run.copy_seconds / frames : 0.0, run.intrinsics.fx, run.intrinsics.fy,
                run.intrinsics.cx, run.intrinsics.cy, run.end_code.c_str());
    print_json_string(run.end_message);
    std::printf("}\n");
}

}  // namespace

int main(int argc, char **argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: openni2_probe URI [--speed S] [--frames N] [--dump DIR] [--bare]\n");
        return 2;
    }
    amb::host::OpenNI2CameraConfig config;
    config.uri = argv[1];
    config.playback_speed = -1.0f;
    long max_frames = 0;
    std::string dump;
    bool bare = false;
    for (int i = 2; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--speed") && i + 1 < argc) config.playback_speed = std::strtof(argv[++i], nullptr);
        else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) max_frames = std::strtol(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
        else if (!std::strcmp(argv[i], "--bare")) bare = true;
        else {
            std::fprintf(stderr, "openni2_probe: unknown argument '%s'\n", argv[i]);
            return 2;
        }
    }
    print(bare ? run_bare(config, max_frames) : run_camera(config, max_frames, dump));
    return 0;
}
