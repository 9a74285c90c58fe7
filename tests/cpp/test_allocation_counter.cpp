// The allocation counter must see every kind of allocation, or the zero-allocation tests prove nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "allocation_counter.hpp"

namespace {

// Keeps the compiler from removing an allocation whose result is unused.
void escape(void *p) { asm volatile("" : : "g"(p) : "memory"); }

TEST(AllocationCounter, CatchesOperatorNew) {
    amb::test::CountAllocations scope;
    auto *value = new int(7);
    escape(value);
    delete value;
    EXPECT_EQ(scope.count(), 1u);
}

TEST(AllocationCounter, CatchesMallocCallocReallocAndAligned) {
    amb::test::CountAllocations scope;
    void *a = std::malloc(16);
    escape(a);
    void *b = std::calloc(4, 4);
    escape(b);
    a = std::realloc(a, 64);
    escape(a);
    void *c = std::aligned_alloc(64, 128);
    escape(c);
    void *d = nullptr;
    ASSERT_EQ(posix_memalign(&d, 64, 64), 0);
    escape(d);
    std::free(a);
    std::free(b);
    std::free(c);
    std::free(d);
    EXPECT_EQ(scope.count(), 5u);
}

TEST(AllocationCounter, CatchesStandardContainers) {
    amb::test::CountAllocations scope;
    std::vector<double> grown;
    for (int i = 0; i < 100; ++i) grown.push_back(i);
    escape(grown.data());
    EXPECT_GE(scope.count(), 1u);
}

TEST(AllocationCounter, CountsNothingOutsideAScopeAndNothingForStackWork) {
    auto *before = new int(1);
    amb::test::CountAllocations scope;
    int on_stack[64] = {};
    escape(on_stack);
    delete before;  // freeing is not allocating
    EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
