#pragma once

// Counts the heap allocations a thread makes, whatever allocates: malloc, calloc, realloc,
// reallocarray, posix_memalign, aligned_alloc, memalign, valloc, pvalloc and every global operator
// new and new[] (plain, aligned, nothrow). So Eigen's allocations (std::malloc) are caught in every
// build type, not only where EIGEN_RUNTIME_NO_MALLOC's assertion survives NDEBUG. Two ways, chosen
// when the test executable is compiled:
//   - interposed (plain builds, UBSan; allocation_functions.cpp): the test executable defines the
//     allocation functions; the dynamic linker binds every library's calls to them (the C
//     library's, libstdc++'s, Qt's); each counts and forwards to the next definition,
//     dlsym(RTLD_NEXT), i.e. glibc's (or a preloaded allocator's);
//   - sanitizer hook (ASan, TSan; allocation_guard.cpp): the sanitizer owns the allocator and must
//     see every call to report on it (new/delete mismatches included), so malloc and operator new
//     stay its own; its malloc hook (__sanitizer_install_malloc_and_free_hooks) counts instead.
//     TSan's memalign family skips that hook, so a TSan build defines those five and counts them.
// When neither works (a checked allocation is not seen), allocationCounting() says Unavailable and
// every guard reports kNotCounted, so that a no-allocation test fails loudly rather than passing
// without having counted anything.
//
// Wrap a step():
//   { AllocationGuard guard; estimator.step(...); EXPECT_EQ(guard.allocations(), 0u); }
// Another thread's allocations are its own: measure a thread from inside it with
// threadAllocations().

#include <cstddef>
#include <cstdint>

namespace genu::test {

enum class AllocationCounting {
    Interposed,    // the executable's own allocation functions count
    SanitizerHook, // the sanitizer's malloc hook counts
    Unavailable,   // nothing counts in this build
};

// How this executable counts (checked once, on first use).
AllocationCounting allocationCounting() noexcept;
// "interposed", "sanitizer hook", "unavailable".
const char* allocationCountingName(AllocationCounting counting) noexcept;

// Allocations the calling thread has made since it started; a free is no allocation.
// Thread: real-time (no alloc, no lock, no throw): one thread-local read.
std::uint64_t threadAllocations() noexcept;

// Counts the calling thread's allocations while alive. Guards nest: each counts from its own start.
// Construct and read on the same thread.
class AllocationGuard {
public:
    // What allocations() reports when allocationCounting() is Unavailable.
    static constexpr std::size_t kNotCounted = SIZE_MAX;

    AllocationGuard() noexcept;
    AllocationGuard(const AllocationGuard&) = delete;
    AllocationGuard& operator=(const AllocationGuard&) = delete;

    std::size_t allocations() const noexcept;

private:
    std::uint64_t start_;
    bool counting_;
};

} // namespace genu::test
