// component.hpp: the sizing, checking and initialisation every fixed-memory component shares.
//
// A component C provides
//     static int check_config(const Config &, ErrorText &why);
//     static void lay_out(MemoryLayout &, const Config &, C *self);  // self == nullptr: count only
//     C(const Config &);                                               // no allocation
// and gets bytes_required, check and create from the templates below, so each C ABI entry point is a
// one-line forward.
#pragma once

#include <cstddef>
#include <new>

#include "amb/core/error_text.hpp"
#include "amb/core/memory_layout.hpp"

namespace amb {

template <class C, class Config>
int check_component_config(const Config *config, char *text, std::size_t text_bytes) {
    ErrorText why;
    int status = config ? C::check_config(*config, why)
                        : why.fail(AMB_E_INVALID_ARGUMENT, "config is NULL");
    why.copy_to(text, text_bytes);
    return status;
}

template <class C, class Config>
std::size_t component_bytes_required(const Config *config) {
    ErrorText why;
    if (!config || C::check_config(*config, why) != AMB_OK) return 0;
    MemoryLayout layout;
    layout.take<C>(1);
    C::lay_out(layout, *config, nullptr);
    return layout.bytes_used();
}

template <class C, class Config>
int create_component(void *memory, std::size_t bytes, const Config *config, C **out) {
    if (!out) return AMB_E_INVALID_ARGUMENT;
    *out = nullptr;
    if (!memory || !config) return AMB_E_INVALID_ARGUMENT;
    if (!is_aligned(memory)) return AMB_E_MISALIGNED;
    ErrorText why;
    if (C::check_config(*config, why) != AMB_OK) return AMB_E_INVALID_ARGUMENT;
    if (bytes < component_bytes_required<C>(config)) return AMB_E_MEMORY_TOO_SMALL;
    MemoryLayout layout(memory);
    C *self = new (layout.take<C>(1)) C(*config);
    C::lay_out(layout, *config, self);
    *out = self;
    return AMB_OK;
}

}  // namespace amb
