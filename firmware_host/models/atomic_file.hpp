// atomic_file.hpp: replacing a file so that a reader sees the old contents or the new, never a part.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "amb/host/status.hpp"

namespace amb::host {

// Writes text to a temporary file of its own beside path (created anew, so never a link planted there),
// flushes it to disk, gives it path's permissions (or a new file's under the umask) and renames it over
// path; io_error names the path.
Status write_file_atomically(const std::string &path, const std::string &text);

// The same for several (path, text) files: every temporary file is written before any is renamed, so that a
// file that cannot be written leaves every target as it was.
Status write_files_atomically(const std::vector<std::pair<std::string, std::string>> &files);

}  // namespace amb::host
