// fixture_device.hpp: the fixture as an OpenNI2 device, a Kinect (kinect_device.hpp) that plays back
// recorded frames.
//
// One playback thread per device decodes frame after frame (only the sensors whose streams run) and sends
// the depth and the colour frame of each fixture frame with the same frame index (the fixture index + 1)
// and the fixture's timestamp. The pace follows DEVICE_PROPERTY_PLAYBACK_SPEED as for OpenNI2's own file
// device: 1 (the default) plays at the fixture's timestamps, s > 0 at s times that, 0 as fast as it can and
// -1 one frame per manual trigger (what OpenNI2 does whenever a reader waits for a frame), so a reader
// that is slower than the camera misses no frame. After the last frame the device reports
// ONI_DEVICE_STATE_EOF; a frame that cannot be decoded stops the playback with ONI_DEVICE_STATE_ERROR and
// the reason in the device property kFixturePropertyStreamError. Decoding reuses buffers sized at open.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <Driver/OniDriverAPI.h>

#include "../fixture_uri.hpp"
#include "fixture_folder.hpp"
#include "fixture_stream.hpp"
#include "kinect_device.hpp"
#include "png_decoder.hpp"

namespace amb::openni2 {

class FixtureDevice : public KinectDevice {
public:
    using StateListener = std::function<void(OniDeviceState)>;

    FixtureDevice(FixtureFolder fixture, StateListener on_state);
    ~FixtureDevice() override;
    FixtureDevice(const FixtureDevice &) = delete;
    FixtureDevice &operator=(const FixtureDevice &) = delete;

    OniStatus setProperty(int property, const void *data, int size) override;
    OniStatus getProperty(int property, void *data, int *size) override;
    OniBool isPropertySupported(int property) override;
    OniStatus tryManualTrigger() override;

    int frame_count() const override { return int(fixture_.frame_count()); }
    // A stream started: the playback goes on (with a new time reference).
    void stream_started() override;

private:
    static constexpr float kSpeedManual = -1.0f;

    void play();
    bool ready_for_next_frame() const;
    bool decode(std::size_t frame, bool depth, bool colour);
    // Keeps why as the stream error and returns false.
    bool stream_failed(const std::string &why);

    FixtureFolder fixture_;
    StateListener on_state_;

    std::mutex mutex_;  // everything below
    std::condition_variable wake_;
    float speed_ = 1.0f;
    bool triggered_ = false, failed_ = false, quit_ = false, has_time_reference_ = false;
    std::chrono::steady_clock::time_point reference_wall_;
    std::uint64_t reference_us_ = 0;
    std::size_t next_frame_ = 0;
    char stream_error_[kFixtureErrorBytes] = {};

    // Playback thread only.
    std::vector<std::uint8_t> file_;
    std::vector<std::uint16_t> depth_mm_;
    std::vector<std::uint8_t> rgb_;
    PngDecoder decoder_;
    std::thread thread_;
};

}  // namespace amb::openni2
