// Fuzz target: candump log lines. A line that parses formats back to a line that parses to the same frame.
#include <cstring>
#include <string>

#include "devices/can/candump_log.hpp"
#include "fuzz_input.hpp"

namespace {

bool same_frame(const amb::host::can::CanFrame &a, const amb::host::can::CanFrame &b) {
    return a.id == b.id && a.extended == b.extended && a.rtr == b.rtr && a.error == b.error && a.len == b.len &&
           std::memcmp(a.data.data(), b.data.data(), a.len) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string input = amb::fuzz::text(data, size);
    std::size_t start = 0;
    while (start <= input.size()) {
        const std::size_t end = std::min(input.find('\n', start), input.size());
        amb::host::can::CanFrame frame, again;
        std::string interface;
        if (amb::host::can::parse_candump_line(input.substr(start, end - start), frame, &interface)) {
            if (frame.len > 8) amb::fuzz::property_failed("candump", "a frame of more than 8 data bytes");
            char line[64];
            amb::host::can::format_candump_line(frame, "can0", line, sizeof line);
            if (!amb::host::can::parse_candump_line(line, again))
                amb::fuzz::property_failed("candump", "a frame read does not read back once written");
            if (!same_frame(frame, again)) amb::fuzz::property_failed("candump", "a frame written reads back different");
        }
        start = end + 1;
    }
    return 0;
}
