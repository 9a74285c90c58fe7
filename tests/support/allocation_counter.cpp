// allocation_counter.cpp: the malloc/new interposer behind CountAllocations.
//
// Defining these functions in the executable takes precedence over the C library's (symbol
// interposition); the real allocator is reached through glibc's __libc_* entry points. Under
// AddressSanitizer the allocator is the sanitizer's own, which must see every allocation: there its
// malloc hooks count instead.
#include "allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

namespace {
std::atomic<std::size_t> allocations{0};
std::atomic<int> active_scopes{0};

inline void note_allocation() {
    if (active_scopes.load(std::memory_order_relaxed) > 0) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)

// The sanitizer runtime's hook interface (sanitizer/allocator_interface.h, which GCC does not install).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void *, std::size_t),
                                                         void (*free_hook)(const volatile void *));

namespace {
void count_malloc(const volatile void *, std::size_t) { note_allocation(); }
void count_free(const volatile void *) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_malloc, count_free);
}  // namespace

#else

extern "C" {
void *__libc_malloc(std::size_t);
void *__libc_calloc(std::size_t, std::size_t);
void *__libc_realloc(void *, std::size_t);
void *__libc_memalign(std::size_t, std::size_t);
void __libc_free(void *);
}

extern "C" {
void *malloc(std::size_t size) {
    note_allocation();
    return __libc_malloc(size);
}
void *calloc(std::size_t count, std::size_t size) {
    note_allocation();
    return __libc_calloc(count, size);
}
void *realloc(void *pointer, std::size_t size) {
    note_allocation();
    return __libc_realloc(pointer, size);
}
void *aligned_alloc(std::size_t alignment, std::size_t size) {
    note_allocation();
    return __libc_memalign(alignment, size);
}
void *memalign(std::size_t alignment, std::size_t size) {
    note_allocation();
    return __libc_memalign(alignment, size);
}
int posix_memalign(void **out, std::size_t alignment, std::size_t size) {
    note_allocation();
    void *p = __libc_memalign(alignment, size);
    if (!p) return ENOMEM;
    *out = p;
    return 0;
}
void free(void *pointer) { __libc_free(pointer); }
}

namespace {
void *new_or_throw(std::size_t size) {
    void *p = malloc(size ? size : 1);
    if (!p) throw std::bad_alloc();
    return p;
}
void *aligned_new_or_throw(std::size_t size, std::align_val_t alignment) {
    void *p = aligned_alloc(static_cast<std::size_t>(alignment), size ? size : 1);
    if (!p) throw std::bad_alloc();
    return p;
}
}  // namespace

void *operator new(std::size_t size) { return new_or_throw(size); }
void *operator new[](std::size_t size) { return new_or_throw(size); }
void *operator new(std::size_t size, const std::nothrow_t &) noexcept { return malloc(size ? size : 1); }
void *operator new[](std::size_t size, const std::nothrow_t &) noexcept { return malloc(size ? size : 1); }
void *operator new(std::size_t size, std::align_val_t a) { return aligned_new_or_throw(size, a); }
void *operator new[](std::size_t size, std::align_val_t a) { return aligned_new_or_throw(size, a); }
void operator delete(void *p) noexcept { free(p); }
void operator delete[](void *p) noexcept { free(p); }
void operator delete(void *p, std::size_t) noexcept { free(p); }
void operator delete[](void *p, std::size_t) noexcept { free(p); }
void operator delete(void *p, std::align_val_t) noexcept { free(p); }
void operator delete[](void *p, std::align_val_t) noexcept { free(p); }
void operator delete(void *p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void *p, std::size_t, std::align_val_t) noexcept { free(p); }

#endif  // __SANITIZE_ADDRESS__

namespace amb::test {

CountAllocations::CountAllocations() : start_(allocations.load()) {
    active_scopes.fetch_add(1);
    Eigen::internal::set_is_malloc_allowed(false);
}

CountAllocations::~CountAllocations() {
    if (active_scopes.fetch_sub(1) == 1) Eigen::internal::set_is_malloc_allowed(true);
}

std::size_t CountAllocations::count() const { return allocations.load() - start_; }

}  // namespace amb::test
