// inherited_socket.cpp: the number parsed whole and within range, then the descriptor asked what it is.
#include "inherited_socket.hpp"

#include <sys/socket.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>

namespace amb::host::app {

Status inherited_socket(const std::string &what, const std::string &number, int &fd) {
    char *end = nullptr;
    errno = 0;
    const long n = std::strtol(number.c_str(), &end, 10);
    if (number.empty() || number[0] == '-' || number[0] == '+' || *end || errno || n > 65535)
        return Status::error(Status::Code::invalid_argument, what + ": not a file descriptor number");
    struct stat info {};
    int type = 0;
    socklen_t length = sizeof type;
    if (::fstat(static_cast<int>(n), &info) != 0 || !S_ISSOCK(info.st_mode) ||
        ::getsockopt(static_cast<int>(n), SOL_SOCKET, SO_TYPE, &type, &length) != 0 || type != SOCK_SEQPACKET)
        return Status::error(Status::Code::invalid_argument, what + ": not an open SOCK_SEQPACKET socket");
    fd = static_cast<int>(n);
    return Status::ok();
}

}  // namespace amb::host::app
