#include "tests/support/allocation_guard.hpp"

#include "tests/support/allocation_functions.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// Initial-exec: the executable's own static TLS block, there from a thread's first instruction to
// its last (glibc frees a thread's DTV through free() as it exits), reached without __tls_get_addr,
// which may itself allocate.
__attribute__((tls_model("initial-exec"))) constinit thread_local std::uint64_t allocationCount = 0;

#ifdef GENU_SANITIZER_ALLOCATOR

constexpr genu::test::AllocationCounting kMechanism = genu::test::AllocationCounting::SanitizerHook;

} // namespace

// compiler-rt's allocator interface (sanitizer/allocator_interface.h, which GCC does not install).
// Weak: a runtime without it leaves it null, and counting reports Unavailable.
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*))
    __attribute__((weak));

namespace {

void onSanitizerMalloc(const volatile void*, std::size_t) noexcept
{
    genu::test::detail::countAllocation();
}
void onSanitizerFree(const volatile void*) noexcept { }

bool installCounting() noexcept
{
    return __sanitizer_install_malloc_and_free_hooks != nullptr &&
        __sanitizer_install_malloc_and_free_hooks(&onSanitizerMalloc, &onSanitizerFree) != 0 &&
        genu::test::detail::allocationFunctionsReady();
}

#else

constexpr genu::test::AllocationCounting kMechanism = genu::test::AllocationCounting::Interposed;

bool installCounting() noexcept { return genu::test::detail::allocationFunctionsReady(); }

#endif

} // namespace

namespace genu::test {

// Not instrumented: it runs inside the allocator (under a sanitizer, inside its malloc hook); the
// counter is the thread's own, so there is no race to find.
__attribute__((no_sanitize("address", "thread"))) void detail::countAllocation() noexcept
{
    ++allocationCount;
}

namespace {

// Installed, and then proved on an allocation made inside the C library (strdup's malloc), which
// only counts when the dynamic linker really bound libc's calls to the counting functions (or the
// sanitizer really calls the hook).
AllocationCounting check() noexcept
{
    if (!installCounting()) {
        return AllocationCounting::Unavailable;
    }
    const std::uint64_t before = allocationCount;
    char* volatile copy = strdup("genu");
    const bool seen = allocationCount > before;
    std::free(copy);
    return seen ? kMechanism : AllocationCounting::Unavailable;
}

// As early as static initialisation, so that the hook counts before any test runs.
[[maybe_unused]] const AllocationCounting checkedAtStart = allocationCounting();

} // namespace

AllocationCounting allocationCounting() noexcept
{
    static const AllocationCounting counting = check();
    return counting;
}

const char* allocationCountingName(AllocationCounting counting) noexcept
{
    switch (counting) {
    case AllocationCounting::Interposed:
        return "interposed";
    case AllocationCounting::SanitizerHook:
        return "sanitizer hook";
    case AllocationCounting::Unavailable:
        return "unavailable";
    }
    return "unavailable";
}

std::uint64_t threadAllocations() noexcept { return allocationCount; }

AllocationGuard::AllocationGuard() noexcept
    : start_(allocationCount), counting_(allocationCounting() != AllocationCounting::Unavailable)
{
    static std::atomic<bool> warned{false};
    if (!counting_ && !warned.exchange(true)) {
        std::fputs("AllocationGuard: this build cannot count allocations (neither the executable's "
                   "allocation "
                   "functions nor a sanitizer hook see them); every guard reports kNotCounted\n",
            stderr);
    }
}

std::size_t AllocationGuard::allocations() const noexcept
{
    return counting_ ? static_cast<std::size_t>(allocationCount - start_) : kNotCounted;
}

} // namespace genu::test
