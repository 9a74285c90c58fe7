// openni2_camera.cpp: opening, configuring and reading a device through OpenNI2 (see openni2_camera.hpp).
#include "openni2_camera.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "fixture_uri.hpp"

namespace amb::host {

namespace {

using Code = Status::Code;

// OpenNI2's reasons for the last failure, which it keeps one per line, each after a tab, as one line.
std::string openni_error() {
    const char *text = openni::OpenNI::getExtendedError();
    std::istringstream lines(text ? text : "");
    std::string joined, line;
    while (std::getline(lines, line)) {
        const std::size_t start = line.find_first_not_of(" \t"), end = line.find_last_not_of(" \t\r");
        if (start == std::string::npos) continue;
        joined += (joined.empty() ? "" : "; ") + line.substr(start, end - start + 1);
    }
    return joined.empty() ? "OpenNI2 gave no reason" : joined;
}

const char *format_name(openni::PixelFormat format) {
    switch (format) {
    case openni::PIXEL_FORMAT_DEPTH_1_MM: return "DEPTH_1_MM";
    case openni::PIXEL_FORMAT_DEPTH_100_UM: return "DEPTH_100_UM";
    case openni::PIXEL_FORMAT_SHIFT_9_2: return "SHIFT_9_2";
    case openni::PIXEL_FORMAT_SHIFT_9_3: return "SHIFT_9_3";
    case openni::PIXEL_FORMAT_RGB888: return "RGB888";
    case openni::PIXEL_FORMAT_YUV422: return "YUV422";
    case openni::PIXEL_FORMAT_GRAY8: return "GRAY8";
    case openni::PIXEL_FORMAT_GRAY16: return "GRAY16";
    case openni::PIXEL_FORMAT_JPEG: return "JPEG";
    case openni::PIXEL_FORMAT_YUYV: return "YUYV";
    default: return "an unknown format";
    }
}

std::string describe(const openni::VideoMode &mode) {
    return std::to_string(mode.getResolutionX()) + "x" + std::to_string(mode.getResolutionY()) + " at " +
           std::to_string(mode.getFps()) + " fps in " + format_name(mode.getPixelFormat());
}

bool same_mode(const openni::VideoMode &a, const openni::VideoMode &b) {
    return a.getPixelFormat() == b.getPixelFormat() && a.getResolutionX() == b.getResolutionX() &&
           a.getResolutionY() == b.getResolutionY() && a.getFps() == b.getFps();
}

// Pinhole intrinsics of a camera with the given fields of view: tan(fov / 2) = (n / 2) / f, and the
// principal point at the image centre (the centre of pixel (0, 0) is (0, 0)).
amb_intrinsics intrinsics_from_fov(double horizontal_rad, double vertical_rad, int width, int height) {
    amb_intrinsics k{};
    k.fx = width / (2.0 * std::tan(horizontal_rad / 2.0));
    k.fy = height / (2.0 * std::tan(vertical_rad / 2.0));
    k.cx = (width - 1) / 2.0;
    k.cy = (height - 1) / 2.0;
    k.width = width;
    k.height = height;
    return k;
}

}  // namespace

// Listens for OpenNI2's news of the device: a state change (EOF at the end of a recording or fixture, ERROR
// when it cannot go on) or a disconnect. Called on OpenNI2's threads; grab() reads the flags.
class OpenNI2Camera::DeviceEvents : public openni::OpenNI::DeviceStateChangedListener,
                                    public openni::OpenNI::DeviceDisconnectedListener {
public:
    explicit DeviceEvents(const char *uri) { std::snprintf(uri_, sizeof uri_, "%s", uri); }
    void onDeviceStateChanged(const openni::DeviceInfo *info, openni::DeviceState state) override {
        if (std::strcmp(info->getUri(), uri_) == 0) state_ = state;
    }
    void onDeviceDisconnected(const openni::DeviceInfo *info) override {
        if (std::strcmp(info->getUri(), uri_) == 0) disconnected_ = true;
    }
    openni::DeviceState state() const { return state_; }
    bool disconnected() const { return disconnected_; }

private:
    char uri_[ONI_MAX_STR];
    std::atomic<openni::DeviceState> state_{openni::DEVICE_STATE_OK};
    std::atomic<bool> disconnected_{false};
};

Status OpenNI2Camera::open(const OpenNI2CameraConfig &config, std::unique_ptr<OpenNI2Camera> &camera) {
    std::unique_ptr<OpenNI2Camera> opened(new OpenNI2Camera());
    Status status = opened->configure(config);
    if (status) camera = std::move(opened);
    return status;
}

OpenNI2Camera::~OpenNI2Camera() {
    if (events_) {
        openni::OpenNI::removeDeviceStateChangedListener(events_.get());
        openni::OpenNI::removeDeviceDisconnectedListener(events_.get());
    }
    depth_.stop();
    colour_.stop();
    depth_frame_.release();
    colour_frame_.release();
    depth_.destroy();
    colour_.destroy();
    device_.close();
    if (initialized_) openni::OpenNI::shutdown();
}

Status OpenNI2Camera::configure(const OpenNI2CameraConfig &config) {
    config_ = config;
    if (config.width <= 0 || config.height <= 0 || config.fps <= 0)
        return Status::error(Code::invalid_argument, "the camera's width, height and fps must be positive");
    if (!(config.playback_speed > 0.0f || config.playback_speed == -1.0f))
        return Status::error(Code::invalid_argument, "playback_speed must be positive or -1 (one frame per grab)");
    if (openni::OpenNI::initialize() != openni::STATUS_OK)
        return Status::error(Code::device_error, "OpenNI2 did not start: " + openni_error());
    initialized_ = true;
    if (device_.open(config.uri.empty() ? openni::ANY_DEVICE : config.uri.c_str()) != openni::STATUS_OK)
        return Status::error(Code::not_found, (config.uri.empty() ? std::string("no OpenNI2 device is connected")
                                                                  : "cannot open the OpenNI2 device '" +
                                                                        config.uri + "'") +
                                                  ": " + openni_error());
    events_ = std::make_unique<DeviceEvents>(device_.getDeviceInfo().getUri());
    openni::OpenNI::addDeviceStateChangedListener(events_.get());
    openni::OpenNI::addDeviceDisconnectedListener(events_.get());

    if (device_.isFile()) {
        device_.getPlaybackControl()->setRepeatEnabled(false);
        device_.getPlaybackControl()->setSpeed(config.playback_speed);
    } else if (device_.isPropertySupported(openni::DEVICE_PROPERTY_PLAYBACK_SPEED) &&
               device_.setProperty(openni::DEVICE_PROPERTY_PLAYBACK_SPEED, config.playback_speed) !=
                   openni::STATUS_OK) {
        return Status::error(Code::invalid_argument, "the device refused playback speed " +
                                                         std::to_string(config.playback_speed));
    }

    Status status = configure_stream(depth_, openni::SENSOR_DEPTH, openni::PIXEL_FORMAT_DEPTH_1_MM, "depth");
    if (!status) return status;
    status = configure_stream(colour_, openni::SENSOR_COLOR, openni::PIXEL_FORMAT_RGB888, "colour");
    if (!status) return status;

    // A recording keeps the registration it was recorded with; a live device must register.
    if (device_.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR)) {
        if (device_.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR) != openni::STATUS_OK)
            return Status::error(Code::device_error, "registering depth to colour failed: " + openni_error());
    } else if (!device_.isFile()) {
        return Status::error(Code::device_error, "the device cannot register depth to colour");
    }
    // OpenNI2's file device cannot synchronise; its streams were synchronised when they were recorded.
    frame_sync_ = !device_.isFile() && device_.setDepthColorSyncEnabled(true) == openni::STATUS_OK;

    intrinsics_ = intrinsics_from_fov(colour_.getHorizontalFieldOfView(), colour_.getVerticalFieldOfView(),
                                      config.width, config.height);
    if (!(intrinsics_.fx > 0.0 && intrinsics_.fy > 0.0 && std::isfinite(intrinsics_.fx) &&
          std::isfinite(intrinsics_.fy)))
        return Status::error(Code::device_error, "the colour stream reports no usable field of view");

    const std::size_t pixels = std::size_t(config.width) * config.height;
    depth_mm_.assign(pixels, 0);
    rgb_.assign(3 * pixels, 0);
    if (depth_.start() != openni::STATUS_OK)
        return Status::error(Code::device_error, "the depth stream did not start: " + openni_error());
    if (colour_.start() != openni::STATUS_OK)
        return Status::error(Code::device_error, "the colour stream did not start: " + openni_error());
    return Status::ok();
}

Status OpenNI2Camera::configure_stream(openni::VideoStream &stream, openni::SensorType sensor,
                                       openni::PixelFormat format, const char *name) {
    if (!device_.hasSensor(sensor))
        return Status::error(Code::not_found, std::string("the device has no ") + name + " sensor");
    if (stream.create(device_, sensor) != openni::STATUS_OK)
        return Status::error(Code::device_error, std::string("cannot create the ") + name +
                                                     " stream: " + openni_error());
    openni::VideoMode wanted;
    wanted.setPixelFormat(format);
    wanted.setResolution(config_.width, config_.height);
    wanted.setFps(config_.fps);
    if (device_.isFile()) {
        if (!same_mode(stream.getVideoMode(), wanted))
            return Status::error(Code::invalid_argument, std::string("the recording's ") + name + " stream is " +
                                                             describe(stream.getVideoMode()) + ", not " +
                                                             describe(wanted));
    } else {
        const openni::Array<openni::VideoMode> &modes = stream.getSensorInfo().getSupportedVideoModes();
        std::string offered;
        bool found = false;
        for (int i = 0; i < modes.getSize(); ++i) {
            found = found || same_mode(modes[i], wanted);
            offered += (i ? ", " : "") + describe(modes[i]);
        }
        if (!found)
            return Status::error(Code::invalid_argument, std::string("the device's ") + name + " sensor has no mode " +
                                                             describe(wanted) + "; it offers " + offered);
        if (stream.setVideoMode(wanted) != openni::STATUS_OK)
            return Status::error(Code::device_error, std::string("setting the ") + name + " mode failed: " +
                                                         openni_error());
        stream.setMirroringEnabled(false);
    }
    if (stream.getMirroringEnabled())
        return Status::error(Code::device_error, std::string("the ") + name + " stream is mirrored and cannot "
                                                                              "switch mirroring off");
    return Status::ok();
}

Status OpenNI2Camera::grab(Frame &frame, double timeout_s) {
    using Clock = std::chrono::steady_clock;
    if (!(timeout_s >= 0.0)) return Status::error(Code::invalid_argument, "grab: timeout_s must be at least 0");
    const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(timeout_s));
    const std::uint64_t half_period_us = 500000u / std::uint64_t(config_.fps);
    // Waiting in short slices lets a device's end, error or disconnect end the wait early.
    constexpr double kSliceMs = 100.0;
    for (;;) {
        const double left_ms = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
        const int slice_ms = int(std::clamp(left_ms, 0.0, kSliceMs));
        int ready = -1;
        const openni::Status waited = openni::OpenNI::waitForAnyStream(streams_, 2, &ready, slice_ms);
        if (waited == openni::STATUS_TIME_OUT) {
            Status failure = device_failure();
            if (!failure) return failure;
            if (left_ms <= kSliceMs)
                return Status::error(Code::timeout, "no frame from the camera within " + std::to_string(timeout_s) +
                                                        " s (the last frame was " + std::to_string(last_index_) +
                                                        ")");
            continue;
        }
        if (waited != openni::STATUS_OK)
            return Status::error(Code::device_error, "waiting for a frame failed: " + openni_error());
        openni::VideoFrameRef &ref = ready == 0 ? depth_frame_ : colour_frame_;
        if (streams_[ready]->readFrame(&ref) != openni::STATUS_OK)
            return Status::error(Code::device_error, "reading a frame failed: " + openni_error());
        if (!depth_frame_.isValid() || !colour_frame_.isValid()) continue;
        // A pair is a depth and a colour frame within half a period; the older of two further apart is
        // dropped (its partner never came).
        const std::uint64_t depth_us = depth_frame_.getTimestamp(), colour_us = colour_frame_.getTimestamp();
        if (depth_us + half_period_us < colour_us) {
            depth_frame_.release();
            continue;
        }
        if (colour_us + half_period_us < depth_us) {
            colour_frame_.release();
            continue;
        }
        Status checked = take(depth_frame_, openni::PIXEL_FORMAT_DEPTH_1_MM, "depth");
        if (checked) checked = take(colour_frame_, openni::PIXEL_FORMAT_RGB888, "colour");
        if (!checked) return checked;
        copy_pair(frame);
        return Status::ok();
    }
}

Status OpenNI2Camera::take(openni::VideoFrameRef &ref, openni::PixelFormat format, const char *name) const {
    const int bytes_per_pixel = format == openni::PIXEL_FORMAT_RGB888 ? 3 : 2;
    if (ref.getVideoMode().getPixelFormat() == format && ref.getWidth() == config_.width &&
        ref.getHeight() == config_.height && ref.getStrideInBytes() >= config_.width * bytes_per_pixel &&
        ref.getDataSize() >= ref.getStrideInBytes() * config_.height)
        return Status::ok();
    return Status::error(Code::device_error, std::string("the device sent a ") + name + " frame of " +
                                                 describe(ref.getVideoMode()) + ", not " +
                                                 std::to_string(config_.width) + "x" +
                                                 std::to_string(config_.height) + " in " + format_name(format));
}

void OpenNI2Camera::copy_pair(Frame &frame) {
    const auto started = std::chrono::steady_clock::now();
    const std::size_t depth_row = std::size_t(config_.width) * 2, rgb_row = std::size_t(config_.width) * 3;
    const auto *depth = static_cast<const std::uint8_t *>(depth_frame_.getData());
    const auto *rgb = static_cast<const std::uint8_t *>(colour_frame_.getData());
    auto *depth_out = reinterpret_cast<std::uint8_t *>(depth_mm_.data());
    for (int y = 0; y < config_.height; ++y) {
        std::memcpy(depth_out + y * depth_row, depth + std::size_t(y) * depth_frame_.getStrideInBytes(), depth_row);
        std::memcpy(rgb_.data() + y * rgb_row, rgb + std::size_t(y) * colour_frame_.getStrideInBytes(), rgb_row);
    }
    const std::uint64_t index = std::uint64_t(depth_frame_.getFrameIndex());
    if (grabbed_ > 0 && index > last_index_ + 1) dropped_ += index - last_index_ - 1;
    last_index_ = index;
    ++grabbed_;
    frame.depth_mm = depth_mm_.data();
    frame.rgb = rgb_.data();
    frame.width = config_.width;
    frame.height = config_.height;
    frame.time_s = double(depth_frame_.getTimestamp()) * 1e-6;
    frame.index = index;
    depth_frame_.release();
    colour_frame_.release();
    copy_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

Status OpenNI2Camera::device_failure() const {
    const bool disconnected = events_->disconnected();
    const openni::DeviceState state = events_->state();
    if (!disconnected && state != openni::DEVICE_STATE_EOF && state != openni::DEVICE_STATE_ERROR)
        return Status::ok();
    const std::string after = " after frame " + std::to_string(last_index_);
    if (disconnected) return Status::error(Code::device_error, "the camera was disconnected" + after);
    if (state == openni::DEVICE_STATE_EOF) return Status::error(Code::not_found, "the recording ended" + after);
    std::string why = "the camera stopped with an error" + after;
    char reason[openni2::kFixtureErrorBytes] = {};
    int size = int(sizeof reason);
    if (device_.isPropertySupported(openni2::kFixturePropertyStreamError) &&
        device_.getProperty(openni2::kFixturePropertyStreamError, reason, &size) == openni::STATUS_OK && reason[0])
        why += ": " + std::string(reason);
    return Status::error(Code::device_error, why);
}

}  // namespace amb::host
