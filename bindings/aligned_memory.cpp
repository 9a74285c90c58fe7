// aligned_memory.cpp: one aligned block from the C library's allocator.
#include "aligned_memory.hpp"

#include <cstdlib>
#include <new>

#include "amb/core.h"

namespace amb::py {

void FreeAligned::operator()(void *p) const { std::free(p); }

AlignedMemory::AlignedMemory(std::size_t bytes)
    : bytes_((bytes + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT),
      block_(std::aligned_alloc(AMB_ALIGNMENT, bytes_ ? bytes_ : AMB_ALIGNMENT)) {
    if (!block_) throw std::bad_alloc();
}

}  // namespace amb::py
