// status.hpp: the result of a firmware_host call: a code and a message naming what went wrong.
#pragma once

#include <string>
#include <utility>

namespace amb::host {

class Status {
public:
    enum class Code { ok, invalid_argument, out_of_limits, timeout, device_error, fault, io_error, not_found };

    Status() = default;
    static Status ok() { return Status(); }
    static Status error(Code code, std::string message) { return Status(code, std::move(message)); }

    bool is_ok() const { return code_ == Code::ok; }
    explicit operator bool() const { return is_ok(); }
    Code code() const { return code_; }
    const std::string &message() const { return message_; }

private:
    Status(Code code, std::string message) : code_(code), message_(std::move(message)) {}
    Code code_ = Code::ok;
    std::string message_;
};

}  // namespace amb::host
