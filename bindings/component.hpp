// component.hpp: a libcore component's memory and handle for a Python object: firmware_host's
// LibcoreComponent (the one owner of a component's memory); a configuration libcore refuses raises CoreError
// with libcore's own status and reason.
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
        const amb::host::Status created = this->create(config, check_config, bytes_required, init, what);
        if (this->libcore_status != AMB_OK) check(this->libcore_status, created.message().c_str());
        raise(created);
    }
    std::size_t bytes() const { return this->footprint.bytes; }
    Config config;
};

}  // namespace amb::py
