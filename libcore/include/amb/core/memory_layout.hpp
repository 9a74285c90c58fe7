// memory_layout.hpp: carving a component's arrays out of one block of caller memory.
//
// A component is laid out twice by the same code: once over no memory, to count the bytes it needs
// (bytes_required), and once over the caller's block, to place its arrays (init). Writing the layout once
// keeps the two passes from ever disagreeing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>

#include "amb/core.h"

namespace amb {

class MemoryLayout {
public:
    // base == nullptr counts bytes only; the pointers handed out are then never to be dereferenced.
    explicit MemoryLayout(void *base = nullptr) : base_(static_cast<unsigned char *>(base)) {}

    // Room for count objects of T, aligned to AMB_ALIGNMENT so that every array may be used by SIMD
    // kernels. The objects are not constructed; components hold trivially constructible types.
    template <class T>
    T *take(std::size_t count) {
        used_ = (used_ + AMB_ALIGNMENT - 1) / AMB_ALIGNMENT * AMB_ALIGNMENT;
        T *at = base_ ? reinterpret_cast<T *>(base_ + used_) : nullptr;
        used_ += count * sizeof(T);
        return at;
    }

    std::size_t bytes_used() const { return used_; }

private:
    unsigned char *base_;
    std::size_t used_ = 0;
};

inline bool is_aligned(const void *memory) {
    return reinterpret_cast<std::uintptr_t>(memory) % AMB_ALIGNMENT == 0;
}

}  // namespace amb
