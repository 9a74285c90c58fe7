// status.cpp: names of the status codes.
#include "amb/core.h"

extern "C" const char *amb_status_name(int status) {
    switch (status) {
    case AMB_OK: return "AMB_OK";
    case AMB_E_INVALID_ARGUMENT: return "AMB_E_INVALID_ARGUMENT";
    case AMB_E_CAPACITY: return "AMB_E_CAPACITY";
    case AMB_E_MEMORY_TOO_SMALL: return "AMB_E_MEMORY_TOO_SMALL";
    case AMB_E_MISALIGNED: return "AMB_E_MISALIGNED";
    case AMB_E_NOT_CONVERGED: return "AMB_E_NOT_CONVERGED";
    case AMB_E_LOST: return "AMB_E_LOST";
    case AMB_E_STATE: return "AMB_E_STATE";
    default: return "AMB_E_UNKNOWN";
    }
}
