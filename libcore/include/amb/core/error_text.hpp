// error_text.hpp: the fixed-size text a handle keeps about its last failure.
#pragma once

#include <cstdarg>
#include <cstddef>

#include "amb/core.h"

namespace amb {

class ErrorText {
public:
    // Formats the text (printf rules, truncated to AMB_ERROR_TEXT_BYTES) and returns status, so that a
    // failure is reported in one line: `return error_.fail(AMB_E_CAPACITY, "%d points", n);`.
    int fail(int status, const char *format, ...) __attribute__((format(printf, 3, 4)));
    void clear() { text_[0] = '\0'; }
    const char *c_str() const { return text_; }
    // Copies the text into a caller buffer of text_bytes (nothing when text is null or text_bytes is 0).
    void copy_to(char *text, std::size_t text_bytes) const;

private:
    char text_[AMB_ERROR_TEXT_BYTES] = {};
};

}  // namespace amb
