// version.cpp: the library's version, for checking a header against the library it is linked with.
#include "amb/core.h"

#define AMB_STRINGIFY2(x) #x
#define AMB_STRINGIFY(x) AMB_STRINGIFY2(x)

extern "C" uint32_t amb_version(void) {
    return (AMB_VERSION_MAJOR << 16) | (AMB_VERSION_MINOR << 8) | AMB_VERSION_PATCH;
}

extern "C" const char *amb_version_string(void) {
    return AMB_STRINGIFY(AMB_VERSION_MAJOR) "." AMB_STRINGIFY(AMB_VERSION_MINOR) "." AMB_STRINGIFY(AMB_VERSION_PATCH);
}
