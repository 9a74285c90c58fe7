// kinect_device.hpp: a Kinect-like device of the project's OpenNI2 driver, whatever feeds it: the sensors
// and video modes of a Kinect at the camera's resolution and rate, the streams OpenNI2 creates on it, and
// sending one frame's depth and colour to the streams that run.
//
// FixtureDevice plays a fixture folder, LiveDevice frames a simulator sends over a socket; both make the
// same sensors and streams here.
#pragma once

#include <cstdint>
#include <cstring>
#include <mutex>

#include <Driver/OniDriverAPI.h>

#include "fixture_folder.hpp"
#include "fixture_stream.hpp"

namespace amb::openni2 {

// Writes a property of type T into OpenNI2's buffer of *size bytes (getProperty of the driver API).
template <typename T>
OniStatus put(void *data, int *size, T value) {
    if (*size != int(sizeof(T))) return ONI_STATUS_BAD_PARAMETER;
    std::memcpy(data, &value, sizeof(T));
    return ONI_STATUS_OK;
}

class KinectDevice : public oni::driver::DeviceBase {
public:
    explicit KinectDevice(const FixtureCamera &camera);
    ~KinectDevice() override;
    KinectDevice(const KinectDevice &) = delete;
    KinectDevice &operator=(const KinectDevice &) = delete;

    OniStatus getSensorInfoList(OniSensorInfo **sensors, int *count) override;
    oni::driver::StreamBase *createStream(OniSensorType sensor) override;
    void destroyStream(oni::driver::StreamBase *stream) override;
    OniBool isImageRegistrationModeSupported(OniImageRegistrationMode mode) override;

    const FixtureCamera &camera() const { return camera_; }
    const OniSensorInfo &sensor_info(OniSensorType sensor) const;
    // Frames the device sends in all (a fixture's), or -1 (a live device: as long as it runs).
    virtual int frame_count() const = 0;
    // A stream started.
    virtual void stream_started() {}

protected:
    enum { depth_sensor, colour_sensor, sensor_count };
    // Whether the sensor's stream runs.
    bool streaming(int sensor) const;
    bool any_streaming() const;
    // Sends full-resolution pixels (uint16 mm, RGB888; null: not sent) to the streams that run, with one
    // frame index and timestamp for both.
    void send(const void *depth_mm, const void *rgb, int frame_index, std::uint64_t timestamp_us);
    // Only DEPTH_TO_COLOR registration: the frames' depth is registered to colour already.
    OniStatus set_registration(const void *data, int size);

private:
    FixtureCamera camera_;
    OniVideoMode modes_[sensor_count][2];
    OniSensorInfo sensors_[sensor_count];
    mutable std::mutex streams_mutex_;  // streams_ against the sending thread
    FixtureStream *streams_[sensor_count] = {nullptr, nullptr};
};

}  // namespace amb::openni2
