// status.hpp: every failure the bindings report, as one Python exception hierarchy (made in module.cpp):
//
//   amb_core.Error                          .code: what failed, by name
//     InvalidArgument (also ValueError)     a bad argument, option or array; host invalid_argument
//     OutOfLimits     (also ValueError)     a motion outside a joint's limits, refused
//     IoError         (also OSError)        a file that cannot be read or written
//     NotFound, Timeout, DeviceError, Fault (also RuntimeError)   the other host statuses
//     CoreError       (also RuntimeError)   a failed libcore call; .status holds its name (AMB_E_CAPACITY)
//
// C++ code of the bindings throws BindingError (or calls raise / check); the translator in module.cpp turns
// it into the class of its code.
#pragma once

#include <stdexcept>
#include <string>

#include "amb/core.h"
#include "amb/host/status.hpp"

namespace amb::py {

// The Python class a failure becomes, by name: the host Status codes, and libcore's.
enum class ErrorKind { invalid_argument, out_of_limits, io_error, not_found, timeout, device_error, fault, core };

struct BindingError : std::runtime_error {
    BindingError(ErrorKind kind, const std::string &what, int core_status = AMB_OK)
        : std::runtime_error(what), kind(kind), core_status(core_status) {}
    ErrorKind kind;
    int core_status;  // for ErrorKind::core
};

// A bad argument given to a binding.
[[noreturn]] inline void invalid_argument(const std::string &what) { throw BindingError(ErrorKind::invalid_argument, what); }

// Throws the class of a failed host Status (ok: returns).
inline void raise(const amb::host::Status &status) {
    using Code = amb::host::Status::Code;
    if (status) return;
    switch (status.code()) {
    case Code::invalid_argument: throw BindingError(ErrorKind::invalid_argument, status.message());
    case Code::out_of_limits: throw BindingError(ErrorKind::out_of_limits, status.message());
    case Code::io_error: throw BindingError(ErrorKind::io_error, status.message());
    case Code::not_found: throw BindingError(ErrorKind::not_found, status.message());
    case Code::timeout: throw BindingError(ErrorKind::timeout, status.message());
    case Code::device_error: throw BindingError(ErrorKind::device_error, status.message());
    case Code::ok:
    case Code::fault: break;
    }
    throw BindingError(ErrorKind::fault, status.message());
}

// Throws CoreError unless status is AMB_OK; what says which call failed and why.
inline void check(int status, const char *what) {
    if (status != AMB_OK)
        throw BindingError(ErrorKind::core, std::string(amb_status_name(status)) + ": " + what, status);
}

}  // namespace amb::py
