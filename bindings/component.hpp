// component.hpp: a libcore component's memory and handle for a Python object: firmware_host's
// LibcoreComponent (the one owner of a component's memory), with its configuration checked by libcore first so
// that a bad one raises CoreError with libcore's own status and reason.
#pragma once

#include "amb/core.h"
#include "amb/host/libcore_component.hpp"
#include "status.hpp"

namespace amb::py {

template <class Handle, class Config>
struct OwnedComponent : amb::host::LibcoreComponent<Handle> {
    template <class Check, class Bytes, class Init>
    OwnedComponent(const Config &c, Check check_config, Bytes bytes_required, Init init, const char *what)
        : config(c) {
        char why[AMB_ERROR_TEXT_BYTES];
        check(check_config(&config, why, sizeof why), why);
        raise(this->create(config, check_config, bytes_required, init, what));
    }
    std::size_t bytes() const { return this->footprint.bytes; }
    Config config;
};

}  // namespace amb::py
