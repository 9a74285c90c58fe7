// aligned_memory.hpp: the caller-provided memory of a libcore component, owned by a Python object.
#pragma once

#include <cstddef>
#include <memory>

namespace amb::py {

struct FreeAligned {
    void operator()(void *p) const;
};

// One AMB_ALIGNMENT-aligned block of bytes (rounded up to a whole number of alignments).
class AlignedMemory {
public:
    explicit AlignedMemory(std::size_t bytes);
    void *data() const { return block_.get(); }
    std::size_t size() const { return bytes_; }

private:
    std::size_t bytes_;
    std::unique_ptr<void, FreeAligned> block_;
};

}  // namespace amb::py
