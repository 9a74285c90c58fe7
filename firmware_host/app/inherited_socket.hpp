// inherited_socket.hpp: a socket a parent process handed over by its number (a CAN socketpair end, the
// lock-step clock), checked before anything uses it.
#pragma once

#include <string>

#include "amb/host/status.hpp"

namespace amb::host::app {

// fd from number (decimal), which must name an open SOCK_SEQPACKET socket; what names the option in the
// one-line error.
Status inherited_socket(const std::string &what, const std::string &number, int &fd);

}  // namespace amb::host::app
