#pragma once

// Between the allocation guard (allocation_guard.cpp: the per-thread count, how this build counts)
// and the allocation functions the test executable defines (allocation_functions.cpp). Not for
// tests: they use allocation_guard.hpp.

// A sanitizer that brings its own allocator (ASan, TSan, MSan, HWASan) must keep it: replacing
// malloc or operator new in the executable would hide allocations from its reports and hand it
// pointers it never made. Those builds count through the sanitizer's malloc hook instead.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_HWADDRESS__)
#define GENU_SANITIZER_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                         \
    __has_feature(memory_sanitizer) || __has_feature(hwaddress_sanitizer)
#define GENU_SANITIZER_ALLOCATOR 1
#endif
#endif

// TSan's interceptors of the memalign family (posix_memalign, aligned_alloc, memalign, valloc,
// pvalloc) do not call the malloc hook, unlike its malloc, calloc, realloc and operator new: a TSan
// build defines those five itself, counts and forwards to the interceptors.
#if defined(__SANITIZE_THREAD__)
#define GENU_COUNT_MEMALIGN_FAMILY 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define GENU_COUNT_MEMALIGN_FAMILY 1
#endif
#endif

namespace genu::test::detail {

// One allocation by the calling thread.
// Thread: real-time (no alloc, no lock, no throw).
void countAllocation() noexcept;

// Without a sanitizer allocator: whether the executable's allocation functions found the ones they
// forward to. With one: whether the functions this build defines (TSan's memalign family, none for
// ASan) did.
bool allocationFunctionsReady() noexcept;

} // namespace genu::test::detail
