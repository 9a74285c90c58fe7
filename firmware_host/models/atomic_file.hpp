// atomic_file.hpp: replacing a file so that a reader sees the old contents or the new, never a part.
#pragma once

#include <string>

#include "amb/host/status.hpp"

namespace amb::host {

// Writes text to path + ".tmp", flushes it to disk and renames it over path; io_error names the path.
Status write_file_atomically(const std::string &path, const std::string &text);

}  // namespace amb::host
