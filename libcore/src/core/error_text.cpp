// error_text.cpp: formatting into a handle's fixed error buffer (no allocation).
#include "amb/core/error_text.hpp"

#include <cstdio>
#include <cstring>

namespace amb {

int ErrorText::fail(int status, const char *format, ...) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(text_, sizeof text_, format, args);
    va_end(args);
    return status;
}

void ErrorText::copy_to(char *text, std::size_t text_bytes) const {
    if (!text || text_bytes == 0) return;
    std::strncpy(text, text_, text_bytes - 1);
    text[text_bytes - 1] = '\0';
}

}  // namespace amb
