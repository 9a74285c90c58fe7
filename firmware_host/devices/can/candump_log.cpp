// candump_log.cpp: writing and parsing can-utils' candump log lines.
#include "devices/can/candump_log.hpp"

#include <sys/stat.h>

#include <cinttypes>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace amb::host::can {

// Beyond any capture's Unix time (about the year 33658), and within what a line's microseconds can count.
constexpr double kLatestTime_s = 1e12;

std::size_t format_candump_line(const CanFrame &frame, const char *interface, char *line, std::size_t line_bytes) {
    if (line_bytes == 0) return 0;
    // A time no capture holds (negative, not finite, beyond kLatestTime_s) is written as 0.
    const double t = frame.time_s >= 0 && frame.time_s < kLatestTime_s ? frame.time_s : 0;
    const auto seconds = static_cast<long long>(t);
    long long micros = static_cast<long long>((t - seconds) * 1e6 + 0.5);
    long long whole = seconds;
    if (micros >= 1000000) ++whole, micros -= 1000000;
    int n = 0;
    if (frame.error || frame.extended) {
        const std::uint32_t shown = (frame.id & 0x1FFFFFFFu) | (frame.error ? id_word_error_flag : 0u);
        n = std::snprintf(line, line_bytes, "(%lld.%06lld) %s %08" PRIX32 "#", whole, micros, interface, shown);
    } else {
        n = std::snprintf(line, line_bytes, "(%lld.%06lld) %s %03" PRIX32 "#", whole, micros, interface, frame.id);
    }
    std::size_t used = n < 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(n), line_bytes - 1);
    if (frame.rtr) {  // "R", and the data length code when there is one
        if (used + 2 < line_bytes) line[used++] = 'R', line[used] = '\0';
        if (frame.len > 0 && frame.len <= 8 && used + 2 < line_bytes)
            line[used++] = static_cast<char>('0' + frame.len), line[used] = '\0';
        return used;
    }
    static const char hex[] = "0123456789ABCDEF";
    for (int i = 0; i < frame.len && used + 2 < line_bytes; ++i) {
        line[used++] = hex[frame.data[i] >> 4];
        line[used++] = hex[frame.data[i] & 0xF];
    }
    line[used] = '\0';
    return used;
}

namespace {

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// An error quotes at most this much of a line.
constexpr std::size_t kQuotedBytes = 80;

Status bad(const std::string &line, const char *what) {
    const std::string quoted = line.size() > kQuotedBytes ? line.substr(0, kQuotedBytes) + "..." : line;
    return Status::error(Status::Code::invalid_argument, std::string("not a candump log line (") + what + "): " + quoted);
}

bool all_digits(const std::string &text, std::size_t from, std::size_t to) {
    if (from >= to) return false;
    for (std::size_t i = from; i < to; ++i)
        if (text[i] < '0' || text[i] > '9') return false;
    return true;
}

// candump's time: whole seconds, '.', and the fraction (candump writes six digits).
bool is_candump_time(const std::string &text) {
    const std::size_t dot = text.find('.');
    return dot != std::string::npos && all_digits(text, 0, dot) && all_digits(text, dot + 1, text.size());
}

}  // namespace

Status parse_candump_line(const std::string &line, CanFrame &frame, std::string *interface) {
    frame = CanFrame{};
    if (line.size() < 4 || line[0] != '(') return bad(line, "no '(time)'");
    const std::size_t close = line.find(')');
    if (close == std::string::npos) return bad(line, "no ')'");
    char *end = nullptr;
    const std::string time_text = line.substr(1, close - 1);
    if (!is_candump_time(time_text)) return bad(line, "time of seconds.fraction expected");
    frame.time_s = std::strtod(time_text.c_str(), &end);
    if (!(frame.time_s < kLatestTime_s)) return bad(line, "time out of range");
    const std::size_t name_start = line.find_first_not_of(' ', close + 1);
    const std::size_t name_end = name_start == std::string::npos ? std::string::npos : line.find(' ', name_start);
    if (name_end == std::string::npos) return bad(line, "no interface");
    if (interface) *interface = line.substr(name_start, name_end - name_start);
    const std::size_t frame_start = line.find_first_not_of(' ', name_end);
    const std::size_t hash = line.find('#', frame_start == std::string::npos ? name_end : frame_start);
    if (frame_start == std::string::npos || hash == std::string::npos) return bad(line, "no '#'");
    const std::string id_text = line.substr(frame_start, hash - frame_start);
    if (id_text.size() != 3 && id_text.size() != 8) return bad(line, "identifier of 3 or 8 hex digits expected");
    std::uint32_t word = 0;
    for (char c : id_text) {
        const int v = hex_value(c);
        if (v < 0) return bad(line, "identifier not hex");
        word = word << 4 | static_cast<std::uint32_t>(v);
    }
    if (id_text.size() == 3 && word > 0x7FFu) return bad(line, "standard identifier above 0x7FF");
    // Eight digits: a 29-bit identifier, or an error frame's classes with CAN_ERR_FLAG.
    if (id_text.size() == 8 && (word & ~(id_word_error_flag | 0x1FFFFFFFu))) return bad(line, "identifier beyond 29 bits");
    if (id_text.size() == 8 && !(word & id_word_error_flag)) word |= id_word_extended_flag;
    std::string data = line.substr(hash + 1);
    while (!data.empty() && (data.back() == '\r' || data.back() == ' ')) data.pop_back();
    int rtr_length = -1;
    if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
        // A remote request: "R", or "R" and its data length code.
        if (data.size() > 2 || (data.size() == 2 && (data[1] < '0' || data[1] > '8')))
            return bad(line, "remote request of R or R and a length 0-8 expected");
        word |= id_word_rtr_flag;
        rtr_length = data.size() == 2 ? data[1] - '0' : 0;
        data.clear();
    }
    set_id_word(frame, word);
    if (rtr_length >= 0) frame.len = static_cast<std::uint8_t>(rtr_length);
    if (data.size() % 2 || data.size() > 16) return bad(line, "data of up to 8 whole bytes expected");
    for (std::size_t i = 0; i < data.size(); i += 2) {
        const int hi = hex_value(data[i]), lo = hex_value(data[i + 1]);
        if (hi < 0 || lo < 0) return bad(line, "data not hex");
        frame.data[frame.len++] = static_cast<std::uint8_t>(hi << 4 | lo);
    }
    return Status::ok();
}

void CandumpWriter::write(const CanFrame &frame) {
    char line[96];
    format_candump_line(frame, interface_.c_str(), line, sizeof line);
    std::fputs(line, file_);
    std::fputc('\n', file_);
}

Status read_candump_log(const std::string &path, std::vector<CanFrame> &frames) {
    struct stat info;
    if (stat(path.c_str(), &info) != 0) return Status::error(Status::Code::io_error, path + ": cannot be read");
    if (!S_ISREG(info.st_mode)) return Status::error(Status::Code::invalid_argument, path + ": not a regular file");
    std::ifstream in(path);
    if (!in) return Status::error(Status::Code::io_error, path + ": cannot be read");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty() || line[0] == '#') continue;
        CanFrame frame;
        const Status status = parse_candump_line(line, frame);
        if (!status) return Status::error(status.code(), path + ":" + std::to_string(number) + ": " + status.message());
        if (!frames.empty() && frame.time_s < frames.back().time_s)
            return Status::error(Status::Code::invalid_argument, path + ":" + std::to_string(number) +
                                                                     ": time goes backwards (before the previous frame's)");
        frames.push_back(frame);
    }
    return Status::ok();
}

}  // namespace amb::host::can
