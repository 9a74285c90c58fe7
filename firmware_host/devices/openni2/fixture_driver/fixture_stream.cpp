// fixture_stream.cpp: video modes, properties and frames of one fixture stream (see fixture_stream.hpp).
#include "fixture_stream.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "../fixture_uri.hpp"
#include "kinect_device.hpp"

namespace amb::openni2 {

namespace {

// Copies the fixture's full-resolution image into a frame of the mode: every step-th pixel of every
// step-th row, optionally mirrored left to right.
template <typename Pixel>
void resample(const Pixel *full, int full_width, int step, bool mirrored, Pixel *out, int width, int height) {
    for (int y = 0; y < height; ++y) {
        const Pixel *row = full + std::size_t(y) * step * full_width;
        Pixel *dst = out + std::size_t(y) * width;
        if (mirrored)
            for (int x = 0; x < width; ++x) dst[x] = row[(width - 1 - x) * step];
        else if (step == 1)
            std::memcpy(dst, row, sizeof(Pixel) * width);
        else
            for (int x = 0; x < width; ++x) dst[x] = row[x * step];
    }
}

struct Rgb {
    std::uint8_t r, g, b;
};

// How far apart two table positions must be for OpenNI2's 16z depth codec to code the second as a jump.
constexpr int kCodecSmallStep = 6;

}  // namespace

FixtureStream::FixtureStream(KinectDevice &device, OniSensorType sensor)
    : device_(device), sensor_(sensor), mode_(device.sensor_info(sensor).pSupportedVideoModes[0]),
      depth_present_(sensor == ONI_SENSOR_DEPTH ? kFixtureMaxDepthMm : 0) {}

// Depth frames carry one guard pixel after the image (see guard_pixel).
int FixtureStream::getRequiredFrameSize() {
    const bool depth = sensor_ == ONI_SENSOR_DEPTH;
    return mode_.resolutionX * mode_.resolutionY * (depth ? 2 : 3) + (depth ? 2 : 0);
}

OniStatus FixtureStream::start() {
    started_ = true;
    device_.stream_started();
    return ONI_STATUS_OK;
}

void FixtureStream::stop() { started_ = false; }

OniStatus FixtureStream::setProperty(int property, const void *data, int size) {
    if (property == ONI_STREAM_PROPERTY_VIDEO_MODE) {
        if (size != int(sizeof(OniVideoMode))) return ONI_STATUS_BAD_PARAMETER;
        if (started_) return ONI_STATUS_OUT_OF_FLOW;
        OniVideoMode wanted;
        std::memcpy(&wanted, data, sizeof wanted);
        const OniSensorInfo &info = device_.sensor_info(sensor_);
        for (int i = 0; i < info.numSupportedVideoModes; ++i) {
            const OniVideoMode &m = info.pSupportedVideoModes[i];
            if (m.pixelFormat == wanted.pixelFormat && m.resolutionX == wanted.resolutionX &&
                m.resolutionY == wanted.resolutionY && m.fps == wanted.fps) {
                mode_ = wanted;
                raisePropertyChanged(property, &mode_, sizeof mode_);
                return ONI_STATUS_OK;
            }
        }
        return ONI_STATUS_NOT_SUPPORTED;
    }
    if (property == ONI_STREAM_PROPERTY_MIRRORING) {
        if (size != int(sizeof(OniBool))) return ONI_STATUS_BAD_PARAMETER;
        OniBool mirrored;
        std::memcpy(&mirrored, data, sizeof mirrored);
        mirrored_ = mirrored != FALSE;
        return ONI_STATUS_OK;
    }
    if (property == ONI_STREAM_PROPERTY_CROPPING) {  // the whole image only
        OniCropping cropping;
        if (size != int(sizeof cropping)) return ONI_STATUS_BAD_PARAMETER;
        std::memcpy(&cropping, data, sizeof cropping);
        return cropping.enabled ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_OK;
    }
    return isPropertySupported(property) ? ONI_STATUS_NOT_SUPPORTED : ONI_STATUS_NOT_IMPLEMENTED;
}

OniStatus FixtureStream::getProperty(int property, void *data, int *size) {
    const FixtureCamera &camera = device_.camera();
    switch (property) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
        return put(data, size, mode_);
    // The fields of view of a pinhole camera with the fixture's focal lengths: tan(fov / 2) = (n / 2) / f.
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
        return put(data, size, float(2.0 * std::atan(camera.width / (2.0 * camera.fx))));
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
        return put(data, size, float(2.0 * std::atan(camera.height / (2.0 * camera.fy))));
    case ONI_STREAM_PROPERTY_MIRRORING:
        return put(data, size, OniBool(mirrored_ ? TRUE : FALSE));
    // OpenNI2's file device needs the cropping in a recording to play its frames back.
    case ONI_STREAM_PROPERTY_CROPPING:
        return put(data, size, OniCropping{FALSE, 0, 0, mode_.resolutionX, mode_.resolutionY});
    case ONI_STREAM_PROPERTY_MAX_VALUE:
        if (sensor_ != ONI_SENSOR_DEPTH) return ONI_STATUS_NOT_SUPPORTED;
        return put(data, size, int(kFixtureMaxDepthMm));
    case ONI_STREAM_PROPERTY_MIN_VALUE:
        if (sensor_ != ONI_SENSOR_DEPTH) return ONI_STATUS_NOT_SUPPORTED;
        return put(data, size, int(0));
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES:
        if (device_.frame_count() < 0) return ONI_STATUS_NOT_SUPPORTED;
        return put(data, size, device_.frame_count());
    default:
        return ONI_STATUS_NOT_IMPLEMENTED;
    }
}

OniBool FixtureStream::isPropertySupported(int property) {
    switch (property) {
    case ONI_STREAM_PROPERTY_VIDEO_MODE:
    case ONI_STREAM_PROPERTY_HORIZONTAL_FOV:
    case ONI_STREAM_PROPERTY_VERTICAL_FOV:
    case ONI_STREAM_PROPERTY_MIRRORING:
    case ONI_STREAM_PROPERTY_CROPPING:
        return TRUE;
    case ONI_STREAM_PROPERTY_NUMBER_OF_FRAMES:
        return device_.frame_count() >= 0;
    case ONI_STREAM_PROPERTY_MAX_VALUE:
    case ONI_STREAM_PROPERTY_MIN_VALUE:
        return sensor_ == ONI_SENSOR_DEPTH;
    default:
        return FALSE;
    }
}

// The fixture's depth is registered: a depth pixel lies on the colour pixel at the same place in the image.
OniStatus FixtureStream::convertDepthToColorCoordinates(oni::driver::StreamBase *colour, int depth_x, int depth_y,
                                                        OniDepthPixel, int *colour_x, int *colour_y) {
    const OniVideoMode &colour_mode = static_cast<FixtureStream *>(colour)->mode_;
    *colour_x = depth_x * colour_mode.resolutionX / mode_.resolutionX;
    *colour_y = depth_y * colour_mode.resolutionY / mode_.resolutionY;
    return ONI_STATUS_OK;
}

// OpenNI2's recorder codes depth with its 16z codec, which numbers the depths present in a frame in
// increasing order and codes each pixel by the step from the previous one. When a frame ends on a run of
// equal pixels followed by one more small step, the codec writes the run after that last step, and a
// replay gets the frame's last pixels wrong. A guard pixel after the image whose depth is more than
// kCodecSmallStep table positions away from the last pixel's makes the codec close the run inside the
// image: the largest depth the codec allows if that is far enough above, else 0 (below every depth).
// Only a frame with fewer than about 2 * kCodecSmallStep distinct depths can defeat both.
std::uint16_t FixtureStream::guard_pixel(const std::uint16_t *depth_mm, std::size_t pixels) {
    std::fill(depth_present_.begin(), depth_present_.end(), false);
    for (std::size_t i = 0; i < pixels; ++i) depth_present_[depth_mm[i]] = true;
    const std::uint16_t last = depth_mm[pixels - 1];
    int below_last = 0, distinct = 0;
    for (int v = 0; v < kFixtureMaxDepthMm; ++v) {
        if (!depth_present_[v]) continue;
        below_last += v < last;
        ++distinct;
    }
    const std::uint16_t highest = kFixtureMaxDepthMm - 1;
    const int highest_position = depth_present_[highest] ? distinct - 1 : distinct;
    if (highest_position - below_last > kCodecSmallStep) return highest;
    return 0;
}

bool FixtureStream::send(const void *pixels, int frame_index, std::uint64_t timestamp_us) {
    OniFrame *frame = getServices().acquireFrame();
    if (!frame) return false;
    const int full_width = device_.camera().width;
    const int step = full_width / mode_.resolutionX;
    const bool depth = sensor_ == ONI_SENSOR_DEPTH;
    const int pixel_bytes = depth ? 2 : 3;
    frame->sensorType = sensor_;
    frame->frameIndex = frame_index;
    frame->timestamp = timestamp_us;
    frame->videoMode = mode_;
    frame->width = mode_.resolutionX;
    frame->height = mode_.resolutionY;
    frame->croppingEnabled = FALSE;
    frame->cropOriginX = frame->cropOriginY = 0;
    frame->stride = mode_.resolutionX * pixel_bytes;
    if (frame->dataSize < getRequiredFrameSize()) {  // OpenNI2 sized its buffers for another mode
        getServices().releaseFrame(frame);
        return false;
    }
    frame->dataSize = getRequiredFrameSize();
    if (depth) {
        auto *out = static_cast<std::uint16_t *>(frame->data);
        const std::size_t count = std::size_t(frame->width) * frame->height;
        resample(static_cast<const std::uint16_t *>(pixels), full_width, step, mirrored_, out, frame->width,
                 frame->height);
        out[count] = guard_pixel(out, count);
    } else {
        resample(static_cast<const Rgb *>(pixels), full_width, step, mirrored_, static_cast<Rgb *>(frame->data),
                 frame->width, frame->height);
    }
    raiseNewFrame(frame);
    getServices().releaseFrame(frame);
    return true;
}

}  // namespace amb::openni2
