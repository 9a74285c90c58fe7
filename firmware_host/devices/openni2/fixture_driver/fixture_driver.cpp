// fixture_driver.cpp: the project's OpenNI2 driver (libamb_fixture.so), which serves fixture folders as
// Kinect-like devices at URIs "amb-fixture:<folder>", and a simulator's camera as a live device at
// "amb-live:<socket>" (see README.md for installing it).
//
// OpenNI2 loads a driver by looking up the plain C functions below; they forward to one FixtureDriver,
// the only instance the driver ABI allows (it names no driver handle), created by oniDriverCreate.
#include <sys/stat.h>

#include <cstdio>
#include <list>
#include <memory>
#include <string>

#include <Driver/OniDriverAPI.h>

#include "../fixture_uri.hpp"
#include "../live_protocol.hpp"
#include "fixture_device.hpp"
#include "live_device.hpp"

namespace amb::openni2 {
namespace {

class FixtureDriver : public oni::driver::DriverBase {
public:
    explicit FixtureDriver(OniDriverServices *services) : DriverBase(services) {}

    // OpenNI2 offers every URI it does not know to every driver; this one takes "amb-fixture:" URIs of a
    // valid fixture and announces them as connected devices.
    OniStatus tryDevice(const char *uri) override {
        if (is_live_uri(uri)) {
            if (!live_socket(uri)) return ONI_STATUS_ERROR;
            return announce(uri, "Kinect of a simulator");
        }
        if (!is_fixture_uri(uri)) return ONI_STATUS_ERROR;
        FixtureFolder fixture;
        if (!open_fixture(uri, fixture)) return ONI_STATUS_ERROR;
        return announce(uri, "Kinect fixture");
    }

    oni::driver::DeviceBase *deviceOpen(const char *uri, const char * /*mode*/) override {
        for (OniDeviceInfo &info : known_) {
            if (std::string(info.uri) != uri) continue;
            if (is_live_uri(uri)) {
                std::string why;
                LiveDevice *device = LiveDevice::open(uri + (sizeof kLiveUriScheme - 1), [this, &info](OniDeviceState state) {
                    deviceStateChanged(&info, state);
                }, why);
                if (!device) getServices().errorLoggerAppend("amb fixture driver: %s", why.c_str());
                return device;
            }
            FixtureFolder fixture;  // read again: the folder may have changed since it was announced
            if (!open_fixture(uri, fixture)) return nullptr;
            return new FixtureDevice(std::move(fixture), [this, &info](OniDeviceState state) {
                deviceStateChanged(&info, state);
            });
        }
        getServices().errorLoggerAppend("amb fixture driver: no device %s was announced", uri);
        return nullptr;
    }

    void deviceClose(oni::driver::DeviceBase *device) override { delete device; }
    void shutdown() override {}

    // Depth and colour of one fixture frame carry the same frame index, which is what OpenNI2 syncs on.
    void *enableFrameSync(oni::driver::StreamBase **, int) override { return this; }
    void disableFrameSync(void *) override {}

private:
    OniStatus announce(const char *uri, const char *name) {
        known_.emplace_back();
        OniDeviceInfo &info = known_.back();
        std::snprintf(info.uri, sizeof info.uri, "%s", uri);
        std::snprintf(info.vendor, sizeof info.vendor, "amb");
        std::snprintf(info.name, sizeof info.name, "%s", name);
        deviceConnected(&info);
        return ONI_STATUS_OK;
    }

    // A live URI names a socket the simulator listens on.
    bool live_socket(const char *uri) {
        const std::string path = uri + (sizeof kLiveUriScheme - 1);
        struct stat info {};
        if (std::string(uri).size() < ONI_MAX_STR && ::stat(path.c_str(), &info) == 0 && S_ISSOCK(info.st_mode))
            return true;
        getServices().errorLoggerAppend("amb fixture driver: %s is not a socket a simulator listens on", path.c_str());
        return false;
    }

    bool open_fixture(const char *uri, FixtureFolder &fixture) {
        const std::string folder = uri + (sizeof kFixtureUriScheme - 1);
        std::string why;
        if (std::string(uri).size() >= ONI_MAX_STR) why = "the URI is longer than OpenNI2's " +
                                                          std::to_string(ONI_MAX_STR - 1) + " characters";
        else if (folder.empty()) why = "the URI names no folder";
        else if (fixture.open(folder, why)) return true;
        getServices().errorLoggerAppend("amb fixture driver: %s", why.c_str());
        return false;
    }

    std::list<OniDeviceInfo> known_;  // OpenNI2 keeps pointers to these
};

std::unique_ptr<FixtureDriver> driver;

}  // namespace
}  // namespace amb::openni2

using amb::openni2::driver;
using oni::driver::DeviceBase;
using oni::driver::StreamBase;

// ---- the driver ABI of OniDriverAPI.h (ONI_C_API_EXPORT: extern "C", exported) -------------------------
ONI_C_API_EXPORT void oniDriverCreate(OniDriverServices *services) {
    driver = std::make_unique<amb::openni2::FixtureDriver>(services);
}
ONI_C_API_EXPORT void oniDriverDestroy() {
    driver->shutdown();
    driver.reset();
}
ONI_C_API_EXPORT OniStatus oniDriverInitialize(oni::driver::DeviceConnectedCallback connected,
                                               oni::driver::DeviceDisconnectedCallback disconnected,
                                               oni::driver::DeviceStateChangedCallback state_changed, void *cookie) {
    return driver->initialize(connected, disconnected, state_changed, cookie);
}
ONI_C_API_EXPORT OniStatus oniDriverTryDevice(const char *uri) { return driver->tryDevice(uri); }
ONI_C_API_EXPORT void *oniDriverEnableFrameSync(StreamBase **streams, int count) {
    return driver->enableFrameSync(streams, count);
}
ONI_C_API_EXPORT void oniDriverDisableFrameSync(void *group) { driver->disableFrameSync(group); }

ONI_C_API_EXPORT DeviceBase *oniDriverDeviceOpen(const char *uri, const char *mode) {
    return driver->deviceOpen(uri, mode);
}
ONI_C_API_EXPORT void oniDriverDeviceClose(DeviceBase *device) { driver->deviceClose(device); }
ONI_C_API_EXPORT OniStatus oniDriverDeviceGetSensorInfoList(DeviceBase *device, OniSensorInfo **sensors,
                                                            int *count) {
    return device->getSensorInfoList(sensors, count);
}
ONI_C_API_EXPORT StreamBase *oniDriverDeviceCreateStream(DeviceBase *device, OniSensorType sensor) {
    return device->createStream(sensor);
}
ONI_C_API_EXPORT void oniDriverDeviceDestroyStream(DeviceBase *device, StreamBase *stream) {
    device->destroyStream(stream);
}
ONI_C_API_EXPORT OniStatus oniDriverDeviceSetProperty(DeviceBase *device, int property, const void *data,
                                                      int size) {
    return device->setProperty(property, data, size);
}
ONI_C_API_EXPORT OniStatus oniDriverDeviceGetProperty(DeviceBase *device, int property, void *data, int *size) {
    return device->getProperty(property, data, size);
}
ONI_C_API_EXPORT OniBool oniDriverDeviceIsPropertySupported(DeviceBase *device, int property) {
    return device->isPropertySupported(property);
}
ONI_C_API_EXPORT void oniDriverDeviceSetPropertyChangedCallback(DeviceBase *device,
                                                                oni::driver::PropertyChangedCallback handler,
                                                                void *cookie) {
    device->setPropertyChangedCallback(handler, cookie);
}
ONI_C_API_EXPORT void oniDriverDeviceNotifyAllProperties(DeviceBase *device) { device->notifyAllProperties(); }
ONI_C_API_EXPORT OniStatus oniDriverDeviceInvoke(DeviceBase *device, int command, void *data, int size) {
    return device->invoke(command, data, size);
}
ONI_C_API_EXPORT OniBool oniDriverDeviceIsCommandSupported(DeviceBase *device, int command) {
    return device->isCommandSupported(command);
}
ONI_C_API_EXPORT OniStatus oniDriverDeviceTryManualTrigger(DeviceBase *device) {
    return device->tryManualTrigger();
}
ONI_C_API_EXPORT OniBool oniDriverDeviceIsImageRegistrationModeSupported(DeviceBase *device,
                                                                         OniImageRegistrationMode mode) {
    return device->isImageRegistrationModeSupported(mode);
}

ONI_C_API_EXPORT void oniDriverStreamSetServices(StreamBase *stream, OniStreamServices *services) {
    stream->setServices(static_cast<oni::driver::StreamServices *>(services));
}
ONI_C_API_EXPORT OniStatus oniDriverStreamSetProperty(StreamBase *stream, int property, const void *data,
                                                      int size) {
    return stream->setProperty(property, data, size);
}
ONI_C_API_EXPORT OniStatus oniDriverStreamGetProperty(StreamBase *stream, int property, void *data, int *size) {
    return stream->getProperty(property, data, size);
}
ONI_C_API_EXPORT OniBool oniDriverStreamIsPropertySupported(StreamBase *stream, int property) {
    return stream->isPropertySupported(property);
}
ONI_C_API_EXPORT void oniDriverStreamSetPropertyChangedCallback(StreamBase *stream,
                                                                oni::driver::PropertyChangedCallback handler,
                                                                void *cookie) {
    stream->setPropertyChangedCallback(handler, cookie);
}
ONI_C_API_EXPORT void oniDriverStreamNotifyAllProperties(StreamBase *stream) { stream->notifyAllProperties(); }
ONI_C_API_EXPORT OniStatus oniDriverStreamInvoke(StreamBase *stream, int command, void *data, int size) {
    return stream->invoke(command, data, size);
}
ONI_C_API_EXPORT OniBool oniDriverStreamIsCommandSupported(StreamBase *stream, int command) {
    return stream->isCommandSupported(command);
}
ONI_C_API_EXPORT OniStatus oniDriverStreamStart(StreamBase *stream) { return stream->start(); }
ONI_C_API_EXPORT void oniDriverStreamStop(StreamBase *stream) { stream->stop(); }
ONI_C_API_EXPORT int oniDriverStreamGetRequiredFrameSize(StreamBase *stream) {
    return stream->getRequiredFrameSize();
}
ONI_C_API_EXPORT void oniDriverStreamSetNewFrameCallback(StreamBase *stream, oni::driver::NewFrameCallback handler,
                                                         void *cookie) {
    stream->setNewFrameCallback(handler, cookie);
}
ONI_C_API_EXPORT OniStatus oniDriverStreamConvertDepthToColorCoordinates(StreamBase *depth, StreamBase *colour,
                                                                         int x, int y, OniDepthPixel z,
                                                                         int *colour_x, int *colour_y) {
    return depth->convertDepthToColorCoordinates(colour, x, y, z, colour_x, colour_y);
}
