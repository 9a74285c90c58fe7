// status.hpp: libcore status codes as Python exceptions.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "amb/core.h"

namespace amb::py {

// Raised for every failed libcore call; .status holds the code's name ("AMB_E_CAPACITY").
struct CoreError : std::runtime_error {
    CoreError(int status, const std::string &what)
        : std::runtime_error(std::string(amb_status_name(status)) + ": " + what), status(status) {}
    int status;
};

// Throws CoreError unless status is AMB_OK; what says which call failed and why.
inline void check(int status, const char *what) {
    if (status != AMB_OK) throw CoreError(status, what);
}

}  // namespace amb::py
