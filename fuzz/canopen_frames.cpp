// Fuzz target: the CANopen frame decoder (CiA 301 services by COB-ID) and its one-line description, over
// any frame, the length byte included.
#include <cstring>

#include "devices/canopen/301/frame_decoder.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    amb::fuzz::FrameReader reader(data, size);
    amb::host::can::CanFrame frame;
    while (reader.next(frame)) {
        const amb::host::canopen::DecodedFrame decoded = amb::host::canopen::decode_frame(frame);
        if (decoded.data_bytes < 0 || decoded.data_bytes > 7)
            amb::fuzz::property_failed("canopen_frames", "a decoded frame claims more data than it holds");
        char description[160];
        std::memset(description, 'x', sizeof description);
        amb::host::canopen::describe_frame(frame, description, sizeof description);
        if (std::memchr(description, '\0', sizeof description) == nullptr)
            amb::fuzz::property_failed("canopen_frames", "a description runs past its buffer");
    }
    return 0;
}
