// kinect_device.cpp: a Kinect's sensors and modes, its streams, and sending frames to them.
#include "kinect_device.hpp"

#include <cmath>
#include <cstring>

namespace amb::openni2 {

KinectDevice::KinectDevice(const FixtureCamera &camera) : camera_(camera) {
    const int fps = int(std::lround(camera.rate_hz));
    // The Kinect's VGA and QVGA modes, in the camera's resolution and half of it.
    const OniPixelFormat formats[sensor_count] = {ONI_PIXEL_FORMAT_DEPTH_1_MM, ONI_PIXEL_FORMAT_RGB888};
    const OniSensorType types[sensor_count] = {ONI_SENSOR_DEPTH, ONI_SENSOR_COLOR};
    for (int s = 0; s < sensor_count; ++s) {
        modes_[s][0] = {formats[s], camera.width, camera.height, fps};
        modes_[s][1] = {formats[s], camera.width / 2, camera.height / 2, fps};
        sensors_[s] = {types[s], 2, modes_[s]};
    }
}

KinectDevice::~KinectDevice() {
    for (FixtureStream *stream : streams_) delete stream;
}

OniStatus KinectDevice::getSensorInfoList(OniSensorInfo **sensors, int *count) {
    *sensors = sensors_;
    *count = sensor_count;
    return ONI_STATUS_OK;
}

const OniSensorInfo &KinectDevice::sensor_info(OniSensorType sensor) const {
    return sensors_[sensor == ONI_SENSOR_DEPTH ? depth_sensor : colour_sensor];
}

oni::driver::StreamBase *KinectDevice::createStream(OniSensorType sensor) {
    if (sensor != ONI_SENSOR_DEPTH && sensor != ONI_SENSOR_COLOR) return nullptr;
    const int s = sensor == ONI_SENSOR_DEPTH ? depth_sensor : colour_sensor;
    std::lock_guard<std::mutex> lock(streams_mutex_);
    if (streams_[s]) return nullptr;  // OpenNI2 shares one driver stream among the readers of a sensor
    streams_[s] = new FixtureStream(*this, sensor);
    return streams_[s];
}

void KinectDevice::destroyStream(oni::driver::StreamBase *stream) {
    std::lock_guard<std::mutex> lock(streams_mutex_);
    for (FixtureStream *&mine : streams_)
        if (mine == stream) {
            delete mine;
            mine = nullptr;
        }
}

OniBool KinectDevice::isImageRegistrationModeSupported(OniImageRegistrationMode mode) {
    return mode == ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR;
}

OniStatus KinectDevice::set_registration(const void *data, int size) {
    OniImageRegistrationMode mode;
    if (size != int(sizeof mode)) return ONI_STATUS_BAD_PARAMETER;
    std::memcpy(&mode, data, sizeof mode);
    return mode == ONI_IMAGE_REGISTRATION_DEPTH_TO_COLOR ? ONI_STATUS_OK : ONI_STATUS_NOT_SUPPORTED;
}

bool KinectDevice::streaming(int sensor) const {
    std::lock_guard<std::mutex> lock(streams_mutex_);
    return streams_[sensor] && streams_[sensor]->started();
}

bool KinectDevice::any_streaming() const { return streaming(depth_sensor) || streaming(colour_sensor); }

void KinectDevice::send(const void *depth_mm, const void *rgb, int frame_index, std::uint64_t timestamp_us) {
    std::lock_guard<std::mutex> lock(streams_mutex_);
    const void *pixels[sensor_count] = {depth_mm, rgb};
    for (int s = 0; s < sensor_count; ++s)
        if (pixels[s] && streams_[s] && streams_[s]->started()) streams_[s]->send(pixels[s], frame_index, timestamp_us);
}

}  // namespace amb::openni2
