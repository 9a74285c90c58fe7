// fixture_device.cpp: sensors, properties and the playback thread of the fixture device.
#include "fixture_device.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace amb::openni2 {

FixtureDevice::FixtureDevice(FixtureFolder fixture, StateListener on_state)
    : KinectDevice(fixture.camera()), fixture_(std::move(fixture)), on_state_(std::move(on_state)) {
    const FixtureCamera &camera = fixture_.camera();
    const std::size_t pixels = std::size_t(camera.width) * camera.height;
    file_.resize(fixture_.largest_file_bytes());
    depth_mm_.resize(pixels);
    rgb_.resize(3 * pixels);
    thread_ = std::thread([this] { play(); });
}

FixtureDevice::~FixtureDevice() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

OniStatus FixtureDevice::setProperty(int property, const void *data, int size) {
    if (property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION) return set_registration(data, size);
    if (property == ONI_DEVICE_PROPERTY_PLAYBACK_SPEED) {
        float speed;
        if (size != int(sizeof speed)) return ONI_STATUS_BAD_PARAMETER;
        std::memcpy(&speed, data, sizeof speed);
        if (!(speed >= 0.0f) && speed != kSpeedManual) return ONI_STATUS_BAD_PARAMETER;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            speed_ = speed;
            has_time_reference_ = false;
        }
        wake_.notify_all();
        return ONI_STATUS_OK;
    }
    return isPropertySupported(property) ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_NOT_IMPLEMENTED;
}

OniStatus FixtureDevice::getProperty(int property, void *data, int *size) {
    std::lock_guard<std::mutex> lock(mutex_);
    switch (property) {
    case ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION:
        return put(data, size, ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR);
    case ONI_DEVICE_PROPERTY_PLAYBACK_SPEED:
        return put(data, size, speed_);
    case kFixturePropertyStreamError:
        if (*size < int(sizeof stream_error_)) return ONI_STATUS_BAD_PARAMETER;
        std::memcpy(data, stream_error_, sizeof stream_error_);
        *size = int(sizeof stream_error_);
        return ONI_STATUS_OK;
    default:
        return ONI_STATUS_NOT_IMPLEMENTED;
    }
}

OniBool FixtureDevice::isPropertySupported(int property) {
    return property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION || property == ONI_DEVICE_PROPERTY_PLAYBACK_SPEED ||
           property == kFixturePropertyStreamError;
}

OniStatus FixtureDevice::tryManualTrigger() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        triggered_ = true;
    }
    wake_.notify_all();
    return ONI_STATUS_OK;
}

void FixtureDevice::stream_started() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        has_time_reference_ = false;
    }
    wake_.notify_all();
}

bool FixtureDevice::ready_for_next_frame() const {
    if (failed_ || next_frame_ >= fixture_.frame_count() || (speed_ == kSpeedManual && !triggered_)) return false;
    return any_streaming();
}

void FixtureDevice::play() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return quit_ || ready_for_next_frame(); });
        if (quit_) return;
        triggered_ = false;
        const std::size_t frame = next_frame_;
        const bool wanted[sensor_count] = {streaming(depth_sensor), streaming(colour_sensor)};
        lock.unlock();
        const bool decoded = decode(frame, wanted[depth_sensor], wanted[colour_sensor]);
        lock.lock();
        if (!decoded) {
            failed_ = true;
            lock.unlock();
            on_state_(ONI_DEVICE_STATE_ERROR);
            lock.lock();
            continue;
        }
        const std::uint64_t time_us = fixture_.timestamp_us(frame);
        if (speed_ > 0.0f) {
            if (!has_time_reference_) {
                has_time_reference_ = true;
                reference_wall_ = std::chrono::steady_clock::now();
                reference_us_ = time_us;
            }
            const auto due = reference_wall_ + std::chrono::microseconds(std::int64_t(
                                                   double(time_us - reference_us_) / double(speed_)));
            if (wake_.wait_until(lock, due, [this] { return quit_; })) return;
        }
        lock.unlock();
        send(wanted[depth_sensor] ? depth_mm_.data() : nullptr, wanted[colour_sensor] ? rgb_.data() : nullptr,
             int(frame + 1), time_us);
        lock.lock();
        ++next_frame_;
        if (next_frame_ == fixture_.frame_count()) {
            lock.unlock();
            on_state_(ONI_DEVICE_STATE_EOF);
            lock.lock();
        }
    }
}

bool FixtureDevice::decode(std::size_t frame, bool depth, bool colour) {
    const FixtureCamera &camera = fixture_.camera();
    std::size_t size = 0;
    std::string why;
    if (depth) {
        const std::string &path = fixture_.depth_file(frame);
        if (!read_whole_file(path, file_.data(), file_.size(), size, why)) return stream_failed(why);
        if (!decoder_.decode(file_.data(), size, PngFormat::gray16, camera.width, camera.height, depth_mm_.data()))
            return stream_failed(path + ": " + decoder_.error());
        for (std::size_t i = 0; i < depth_mm_.size(); ++i)
            if (depth_mm_[i] >= kFixtureMaxDepthMm) {
                char text[120];
                std::snprintf(text, sizeof text, ": %u mm at pixel (%zu, %zu), beyond the Kinect's %d mm",
                              unsigned(depth_mm_[i]), i % camera.width, i / camera.width, kFixtureMaxDepthMm);
                return stream_failed(path + text);
            }
    }
    if (colour) {
        const std::string &path = fixture_.rgb_file(frame);
        if (!read_whole_file(path, file_.data(), file_.size(), size, why)) return stream_failed(why);
        if (!decoder_.decode(file_.data(), size, PngFormat::rgb8, camera.width, camera.height, rgb_.data()))
            return stream_failed(path + ": " + decoder_.error());
    }
    return true;
}

bool FixtureDevice::stream_failed(const std::string &why) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::snprintf(stream_error_, sizeof stream_error_, "%s", why.c_str());
    return false;
}

}  // namespace amb::openni2
