// Fuzz target: the pcapng capture reader. Every input is an answer: frames or an error; a frame read is
// a classical CAN frame (at most 8 data bytes, an identifier within its width).
#include <vector>

#include "devices/can/pcapng_reader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    std::vector<amb::host::can::CanFrame> frames;
    if (!amb::host::can::parse_pcapng_can(amb::fuzz::text(data, size), "fuzz.pcapng", frames)) return 0;
    for (const amb::host::can::CanFrame &frame : frames) {
        if (frame.len > 8) amb::fuzz::property_failed("pcapng", "a frame of more than 8 data bytes");
        if (frame.id > (frame.extended || frame.error ? 0x1FFFFFFFu : 0x7FFu))
            amb::fuzz::property_failed("pcapng", "an identifier beyond its width");
    }
    return 0;
}
