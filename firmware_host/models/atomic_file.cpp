// atomic_file.cpp: temporary files of their own (mkstemp: created, never followed) beside the targets,
// flushed and given the targets' permissions, all of them, before any is renamed over its target.
#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace amb::host {

namespace {

// The permissions the file keeps: an existing target's, else what a new file gets under the umask.
mode_t permissions_for(const std::string &path) {
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0) return existing.st_mode & 07777;
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

std::string io_failure(const std::string &path, const char *what) {
    return path + ": " + what + ": " + std::strerror(errno);
}

// Writes text into a new temporary file beside path; its name in temporary.
Status stage(const std::string &path, const std::string &text, std::string &temporary) {
    std::string name = path + ".tmp.XXXXXX";
    const int fd = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd < 0) return Status::error(Status::Code::io_error, io_failure(path, "cannot create its temporary file"));
    temporary = name;
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const std::string why = io_failure(path, "cannot write");
            ::close(fd);
            return Status::error(Status::Code::io_error, why);
        }
        written += static_cast<std::size_t>(n);
    }
    const char *failed = ::fchmod(fd, permissions_for(path)) != 0 ? "cannot set its permissions"
                         : ::fsync(fd) != 0                       ? "cannot flush"
                                                                  : nullptr;
    const std::string why = failed ? io_failure(path, failed) : "";
    if (::close(fd) != 0 && !failed) return Status::error(Status::Code::io_error, io_failure(path, "cannot close"));
    return failed ? Status::error(Status::Code::io_error, why) : Status::ok();
}

}  // namespace

Status write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files) {
    std::vector<std::string> temporaries(files.size());
    auto remove_temporaries = [&] {
        for (const std::string &t : temporaries)
            if (!t.empty()) ::unlink(t.c_str());
    };
    for (std::size_t i = 0; i < files.size(); ++i)
        if (Status s = stage(files[i].first, files[i].second, temporaries[i]); !s) {
            remove_temporaries();
            return s;
        }
    for (std::size_t i = 0; i < files.size(); ++i)
        if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
            const std::string why = io_failure(files[i].first, "cannot rename into place");
            remove_temporaries();
            return Status::error(Status::Code::io_error, why);
        }
    return Status::ok();
}

Status write_file_atomically(const std::string &path, const std::string &text) {
    return write_files_atomically({{path, text}});
}

}  // namespace amb::host
