// candump_log.hpp: can-utils' candump log format, one frame a line:
//
//     (1700000000.000000) can0 601#4041600000000000
//
// time in seconds, the interface, the identifier in hex (3 digits standard, 8 digits extended or error
// frame with its flag bits), '#', the data bytes in hex ("R" for a remote request).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "devices/can/can_frame.hpp"
#include "amb/host/status.hpp"

namespace amb::host::can {

// Formats frame as one log line (without the newline) into line; returns the characters written.
// line_bytes of 64 always suffice.
std::size_t format_candump_line(const CanFrame &frame, const char *interface, char *line, std::size_t line_bytes);

// Parses one log line; interface receives the interface name when not null.
Status parse_candump_line(const std::string &line, CanFrame &frame, std::string *interface = nullptr);

// Appends frames to an open log file; writing a frame never allocates.
class CandumpWriter {
public:
    CandumpWriter(std::FILE *file, std::string interface) : file_(file), interface_(std::move(interface)) {}
    void write(const CanFrame &frame);

private:
    std::FILE *file_;
    std::string interface_;
};

// Reads a whole log; errors name the file and line.
Status read_candump_log(const std::string &path, std::vector<CanFrame> &frames);

}  // namespace amb::host::can
