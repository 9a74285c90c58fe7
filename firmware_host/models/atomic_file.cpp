// atomic_file.cpp: temp file + fsync + rename.
#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace amb::host {

Status write_file_atomically(const std::string &path, const std::string &text) {
    const std::string temporary = path + ".tmp";
    auto failed = [&](const char *what) {
        const std::string message = path + ": " + what + ": " + std::strerror(errno);
        ::unlink(temporary.c_str());
        return Status::error(Status::Code::io_error, message);
    };
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return Status::error(Status::Code::io_error, temporary + ": cannot create: " + std::strerror(errno));
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            ::close(fd);
            return failed("cannot write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        ::close(fd);
        return failed("cannot flush");
    }
    if (::close(fd) != 0) return failed("cannot close");
    if (std::rename(temporary.c_str(), path.c_str()) != 0) return failed("cannot rename into place");
    return Status::ok();
}

}  // namespace amb::host
