// sdo_server.hpp: the server side of the default SDO channel (CiA 301 Sec. 7.2.4) over an object
// dictionary: expedited and segmented upload and download, aborts for every error.
#pragma once

#include <cstddef>
#include <cstdint>

#include "devices/can/can_frame.hpp"
#include "devices/canopen/301/object_dictionary.hpp"

namespace amb::host::canopen {

class SdoServer {
public:
    void init(ObjectDictionary &od, int node);

    // Handles a request (0x600 + node); true with the response in response when there is one.
    bool on_request(const can::CanFrame &request, can::CanFrame &response);

    // Called after a download to an entry completed (the device reacts to configuration writes).
    using WrittenHook = void (*)(void *context, std::uint16_t index, std::uint8_t sub);
    void on_written(WrittenHook hook, void *context) { written_ = hook, written_context_ = context; }

private:
    static constexpr std::size_t max_segmented = 256;
    void abort(can::CanFrame &response, std::uint16_t index, std::uint8_t sub, std::uint32_t code);

    ObjectDictionary *od_ = nullptr;
    int node_ = 0;
    enum class Transfer { none, upload, download } transfer_ = Transfer::none;
    std::uint16_t index_ = 0;
    std::uint8_t sub_ = 0;
    bool toggle_ = false;
    std::uint8_t buffer_[max_segmented] = {};
    std::size_t size_ = 0, offset_ = 0;
    WrittenHook written_ = nullptr;
    void *written_context_ = nullptr;
};

}  // namespace amb::host::canopen
