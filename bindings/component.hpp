// component.hpp: a libcore component's memory and handle for a Python object, created from a configuration
// that is checked first (so that a bad one raises CoreError with libcore's reason).
#pragma once

#include "aligned_memory.hpp"
#include "amb/core.h"
#include "status.hpp"

namespace amb::py {

template <class Handle, class Config>
struct OwnedComponent {
    template <class Check, class Bytes, class Init>
    OwnedComponent(const Config &c, Check check_config, Bytes bytes_required, Init init)
        : config(c), memory(checked_bytes(c, check_config, bytes_required)) {
        check(init(memory.data(), memory.size(), &config, &handle), "init");
    }
    template <class Check, class Bytes>
    static std::size_t checked_bytes(const Config &c, Check check_config, Bytes bytes_required) {
        char why[AMB_ERROR_TEXT_BYTES];
        check(check_config(&c, why, sizeof why), why);
        return bytes_required(&c);
    }
    Config config;
    AlignedMemory memory;
    Handle *handle = nullptr;
};

}  // namespace amb::py
