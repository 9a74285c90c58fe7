// allocation_counter.hpp: counts heap allocations, so a test can require that a loop makes none.
//
// The test executable that links allocation_counter.cpp replaces malloc, calloc, realloc, free,
// aligned_alloc, posix_memalign and every operator new/delete; each allocation made while a
// CountAllocations scope is alive (on any thread) is counted (under AddressSanitizer, by its allocator
// hooks). Eigen's own check is switched off for the scope as well, so a kernel that allocates through
// Eigen fails loudly.
//
//     CountAllocations scope;
//     for (int i = 0; i < 500; ++i) tracker.step(frame);
//     EXPECT_EQ(scope.count(), 0u);
#pragma once

#include <cstddef>

namespace amb::test {

class CountAllocations {
public:
    CountAllocations();
    ~CountAllocations();
    CountAllocations(const CountAllocations &) = delete;
    CountAllocations &operator=(const CountAllocations &) = delete;

    // Allocations since the scope began.
    std::size_t count() const;

private:
    std::size_t start_;
};

}  // namespace amb::test
