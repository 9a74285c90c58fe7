// fixture_device.cpp: sensors, properties and the playback thread of the fixture device.
#include "fixture_device.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace amb::openni2 {

FixtureDevice::FixtureDevice(FixtureFolder fixture, StateListener on_state)
    : fixture_(std::move(fixture)), on_state_(std::move(on_state)) {
    const FixtureCamera &camera = fixture_.camera();
    const int fps = int(std::lround(camera.rate_hz));
    // The Kinect's VGA and QVGA modes, in the fixture's resolution and half of it.
    const OniPixelFormat formats[sensor_count] = {ONI_PIXEL_FORMAT_DEPTH_1_MM, ONI_PIXEL_FORMAT_RGB888};
    const OniSensorType types[sensor_count] = {ONI_SENSOR_DEPTH, ONI_SENSOR_COLOR};
    for (int s = 0; s < sensor_count; ++s) {
        modes_[s][0] = {formats[s], camera.width, camera.height, fps};
        modes_[s][1] = {formats[s], camera.width / 2, camera.height / 2, fps};
        sensors_[s] = {types[s], 2, modes_[s]};
    }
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
    for (FixtureStream *stream : streams_) delete stream;
}

OniStatus FixtureDevice::getSensorInfoList(OniSensorInfo **sensors, int *count) {
    *sensors = sensors_;
    *count = sensor_count;
    return ONI_STATUS_OK;
}

const OniSensorInfo &FixtureDevice::sensor_info(OniSensorType sensor) const {
    return sensors_[sensor == ONI_SENSOR_DEPTH ? depth_sensor : colour_sensor];
}

oni::driver::StreamBase *FixtureDevice::createStream(OniSensorType sensor) {
    if (sensor != ONI_SENSOR_DEPTH && sensor != ONI_SENSOR_COLOR) return nullptr;
    const int s = sensor == ONI_SENSOR_DEPTH ? depth_sensor : colour_sensor;
    std::lock_guard<std::mutex> lock(streams_mutex_);
    if (streams_[s]) return nullptr;  // OpenNI2 shares one driver stream among the readers of a sensor
    streams_[s] = new FixtureStream(*this, sensor);
    return streams_[s];
}

void FixtureDevice::destroyStream(oni::driver::StreamBase *stream) {
    std::lock_guard<std::mutex> lock(streams_mutex_);
    for (FixtureStream *&mine : streams_)
        if (mine == stream) {
            delete mine;
            mine = nullptr;
        }
}

OniStatus FixtureDevice::setProperty(int property, const void *data, int size) {
    if (property == ONI_DEVICE_PROPERTY_IMAGE_REGISTRATION) {
        // The fixture's depth is registered to its colour already; it cannot be had unregistered.
        OniImageRegistrationMode mode;
        if (size != int(sizeof mode)) return ONI_STATUS_BAD_PARAMETER;
        std::memcpy(&mode, data, sizeof mode);
        return mode == ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR ? ONI_STATUS_OK : ONI_STATUS_NOT_SUPPORTED;
    }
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

OniBool FixtureDevice::isImageRegistrationModeSupported(OniImageRegistrationMode mode) {
    return mode == ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR;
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
    std::lock_guard<std::mutex> lock(streams_mutex_);
    for (const FixtureStream *stream : streams_)
        if (stream && stream->started()) return true;
    return false;
}

void FixtureDevice::play() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return quit_ || ready_for_next_frame(); });
        if (quit_) return;
        triggered_ = false;
        const std::size_t frame = next_frame_;
        bool wanted[sensor_count];
        {
            std::lock_guard<std::mutex> streams_lock(streams_mutex_);
            for (int s = 0; s < sensor_count; ++s) wanted[s] = streams_[s] && streams_[s]->started();
        }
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
        {
            std::lock_guard<std::mutex> streams_lock(streams_mutex_);
            const void *pixels[sensor_count] = {depth_mm_.data(), rgb_.data()};
            for (int s = 0; s < sensor_count; ++s)
                if (wanted[s] && streams_[s] && streams_[s]->started())
                    streams_[s]->send(pixels[s], int(frame + 1), time_us);
        }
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
