// nmt.cpp: names of the NMT states.
#include "devices/canopen/301/nmt.hpp"

namespace amb::host::canopen {

const char *nmt_state_name(NmtState state) {
    switch (state) {
    case NmtState::boot_up: return "boot-up";
    case NmtState::stopped: return "stopped";
    case NmtState::operational: return "operational";
    case NmtState::pre_operational: return "pre-operational";
    default: return "unknown";
    }
}

}  // namespace amb::host::canopen
