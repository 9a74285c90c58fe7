// libcore_component.hpp: a libcore component in its own aligned memory, owned by a behaviour or a model.
//
// Behaviours and models may allocate while they set up (DESIGN.md); the component itself never allocates
// after.
#pragma once

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "amb/amb.h"
#include "amb/host/status.hpp"

namespace amb::host {

struct FreeAligned {
    void operator()(void *memory) const { std::free(memory); }
};

// What one component of a behaviour holds: its name and its bytes_required (amb-host config memory).
struct ComponentMemory {
    std::string component;
    std::size_t bytes = 0;
};

template <class Handle>
struct LibcoreComponent {
    std::unique_ptr<void, FreeAligned> memory;
    Handle *handle = nullptr;
    ComponentMemory footprint;  // its bytes_required, once created
    int libcore_status = AMB_OK;  // what libcore's config check or init returned when create() failed there

    // Checks config, sizes and initialises the component; `what` names it in the message of a failure.
    template <class Config, class Check, class Bytes, class Init>
    Status create(const Config &config, Check check_config, Bytes bytes_required, Init init, const char *what) {
        char why[AMB_ERROR_TEXT_BYTES];
        libcore_status = check_config(&config, why, sizeof why);
        if (libcore_status != AMB_OK)
            return Status::error(Status::Code::invalid_argument, std::string(what) + ": " + why);
        const std::size_t bytes = bytes_required(&config);
        memory.reset(std::aligned_alloc(AMB_ALIGNMENT, (bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT));
        if (!memory) return Status::error(Status::Code::fault, std::string(what) + ": out of memory");
        libcore_status = init(memory.get(), bytes, &config, &handle);
        if (libcore_status != AMB_OK)
            return Status::error(Status::Code::fault,
                                 std::string(what) + ": init failed: " + amb_status_name(libcore_status));
        footprint = {what, bytes};
        return Status::ok();
    }
};

}  // namespace amb::host
