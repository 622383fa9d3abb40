// The allocation functions the test executable defines, so that every allocation of the process
// passes through the per-thread count (allocation_guard.hpp says how each build counts):
//   - without a sanitizer allocator: all of them, C and C++, forwarding to the next definition
//     (dlsym(RTLD_NEXT): glibc's, or a preloaded allocator's);
//   - under TSan: the memalign family only (allocation_functions.hpp);
//   - under ASan: none (its hook sees everything).

#include "tests/support/allocation_functions.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#if !defined(GENU_SANITIZER_ALLOCATOR) || defined(GENU_COUNT_MEMALIGN_FAMILY)

namespace {

// The definition after the executable's (in the libraries' lookup order) of `name`.
template <typename Function> void lookUp(Function& function, const char* name) noexcept
{
    void* symbol = dlsym(RTLD_NEXT, name);
    static_assert(sizeof(symbol) == sizeof(function));
    std::memcpy(&function, &symbol,
        sizeof(function)); // POSIX: a data pointer can hold a function's address
}

} // namespace

#endif

#if defined(GENU_SANITIZER_ALLOCATOR) && defined(GENU_COUNT_MEMALIGN_FAMILY)

namespace {

// The sanitizer's interceptors. Looked up on first use: dlsym allocates through malloc and calloc
// only, which are the sanitizer's here, so nothing recurses into these.
struct Interceptors {
    std::atomic<int (*)(void**, std::size_t, std::size_t)> posixMemalign{nullptr};
    std::atomic<void* (*)(std::size_t, std::size_t)> alignedAlloc{nullptr};
    std::atomic<void* (*)(std::size_t, std::size_t)> memalign{nullptr};
    std::atomic<void* (*)(std::size_t)> valloc{nullptr};
    std::atomic<void* (*)(std::size_t)> pvalloc{nullptr};
};

Interceptors interceptors;

template <typename Function>
Function interceptor(std::atomic<Function>& cached, const char* name) noexcept
{
    Function f = cached.load(std::memory_order_acquire);
    if (f == nullptr) {
        lookUp(f, name);
        cached.store(f, std::memory_order_release);
    }
    return f;
}

} // namespace

extern "C" {

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    auto* next = interceptor(interceptors.posixMemalign, "posix_memalign");
    return next != nullptr ? next(out, alignment, size) : ENOMEM;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    auto* next = interceptor(interceptors.alignedAlloc, "aligned_alloc");
    return next != nullptr ? next(alignment, size) : nullptr;
}

void* memalign(std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    auto* next = interceptor(interceptors.memalign, "memalign");
    return next != nullptr ? next(alignment, size) : nullptr;
}

void* valloc(std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    auto* next = interceptor(interceptors.valloc, "valloc");
    return next != nullptr ? next(size) : nullptr;
}

void* pvalloc(std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    auto* next = interceptor(interceptors.pvalloc, "pvalloc");
    return next != nullptr ? next(size) : nullptr;
}

} // extern "C"

bool genu::test::detail::allocationFunctionsReady() noexcept
{
    return interceptor(interceptors.posixMemalign, "posix_memalign") != nullptr &&
        interceptor(interceptors.alignedAlloc, "aligned_alloc") != nullptr &&
        interceptor(interceptors.memalign, "memalign") != nullptr &&
        interceptor(interceptors.valloc, "valloc") != nullptr &&
        interceptor(interceptors.pvalloc, "pvalloc") != nullptr;
}

#elif defined(GENU_SANITIZER_ALLOCATOR)

bool genu::test::detail::allocationFunctionsReady() noexcept { return true; }

#else // the executable's own allocation functions

namespace {

bool validAlignment(std::size_t alignment) noexcept
{
    return alignment != 0 && (alignment & (alignment - 1)) == 0;
}

// The definitions the executable's ones forward to (glibc's, or a preloaded allocator's).
struct NextAllocator {
    void* (*malloc)(std::size_t) = nullptr;
    void* (*calloc)(std::size_t, std::size_t) = nullptr;
    void* (*realloc)(void*, std::size_t) = nullptr;
    void (*free)(void*) = nullptr;
    int (*posixMemalign)(void**, std::size_t, std::size_t) = nullptr;
    void* (*alignedAlloc)(std::size_t, std::size_t) = nullptr;
    void* (*memalign)(std::size_t, std::size_t) = nullptr;
    void* (*valloc)(std::size_t) = nullptr;
    void* (*pvalloc)(std::size_t) = nullptr;
    std::size_t (*usableSize)(void*) = nullptr;
};

NextAllocator next;

enum Resolution : int { kUnresolved, kResolving, kResolved, kFailed };
std::atomic<int> resolution{kUnresolved};

// dlsym may allocate (its error state) before it knows where malloc is: those allocations, and any
// made on other threads meanwhile, come from here. Never reused, so never handed back; static, so
// zero as calloc promises.
constexpr std::size_t kBootstrapBytes = 64 * 1024;
constexpr std::size_t kBootstrapAlignment = 16;
alignas(64) unsigned char bootstrap[kBootstrapBytes];
std::atomic<std::size_t> bootstrapUsed{0};

bool fromBootstrap(const void* p) noexcept
{
    const auto* c = static_cast<const unsigned char*>(p);
    return c >= bootstrap && c < bootstrap + kBootstrapBytes;
}

// Each bootstrap block is preceded by its size.
std::size_t bootstrapSize(const void* p) noexcept
{
    std::size_t size = 0;
    std::memcpy(&size, static_cast<const unsigned char*>(p) - sizeof(size), sizeof(size));
    return size;
}

void* bootstrapAllocate(std::size_t size, std::size_t alignment) noexcept
{
    alignment = alignment < kBootstrapAlignment ? kBootstrapAlignment : alignment;
    if (size > kBootstrapBytes || alignment > kBootstrapBytes) {
        errno = ENOMEM;
        return nullptr;
    }
    const std::size_t need = (sizeof(std::size_t) + alignment + size + kBootstrapAlignment - 1) &
        ~(kBootstrapAlignment - 1);
    const std::size_t offset = bootstrapUsed.fetch_add(need, std::memory_order_relaxed);
    if (offset + need > kBootstrapBytes) {
        errno = ENOMEM;
        return nullptr;
    }
    const auto start = reinterpret_cast<std::uintptr_t>(bootstrap + offset + sizeof(std::size_t));
    const std::uintptr_t aligned =
        (start + alignment - 1) & ~(static_cast<std::uintptr_t>(alignment) - 1);
    auto* block = reinterpret_cast<unsigned char*>(aligned);
    std::memcpy(block - sizeof(size), &size, sizeof(size));
    return block;
}

// True when `next` may be used; false while it is being looked up (serve from the bootstrap).
bool ready() noexcept
{
    const int state = resolution.load(std::memory_order_acquire);
    if (state == kResolved) {
        return true;
    }
    int expected = kUnresolved;
    if (state == kUnresolved &&
        resolution.compare_exchange_strong(expected, kResolving, std::memory_order_acq_rel)) {
        lookUp(next.malloc, "malloc");
        lookUp(next.calloc, "calloc");
        lookUp(next.realloc, "realloc");
        lookUp(next.free, "free");
        lookUp(next.posixMemalign, "posix_memalign");
        lookUp(next.alignedAlloc, "aligned_alloc");
        lookUp(next.memalign, "memalign");
        lookUp(next.valloc, "valloc");
        lookUp(next.pvalloc, "pvalloc");
        lookUp(next.usableSize, "malloc_usable_size");
        const bool complete = next.malloc && next.calloc && next.realloc && next.free &&
            next.posixMemalign && next.memalign && next.valloc && next.pvalloc && next.usableSize;
        if (next.alignedAlloc == nullptr) {
            next.alignedAlloc = next.memalign;
        }
        resolution.store(complete ? kResolved : kFailed, std::memory_order_release);
        return complete;
    }
    return false;
}

std::size_t pageSize() noexcept { return static_cast<std::size_t>(sysconf(_SC_PAGESIZE)); }

} // namespace

bool genu::test::detail::allocationFunctionsReady() noexcept { return ready(); }

// The C allocation functions, as glibc's manual asks of a replacement ("Replacing malloc"): every
// one that allocates, plus free and malloc_usable_size, which must know the bootstrap's blocks.
extern "C" {

void* malloc(std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    return ready() ? next.malloc(size) : bootstrapAllocate(size, kBootstrapAlignment);
}

void* calloc(std::size_t count, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    if (size != 0 && count > SIZE_MAX / size) {
        errno = ENOMEM;
        return nullptr;
    }
    return ready() ? next.calloc(count, size)
                   : bootstrapAllocate(count * size, kBootstrapAlignment);
}

void* realloc(void* p, std::size_t size) noexcept
{
    if (p == nullptr) {
        return malloc(size);
    }
    if (size == 0) {
        // Frees: no allocation.
        if (!fromBootstrap(p) && ready()) {
            return next.realloc(p, 0);
        }
        return nullptr;
    }
    genu::test::detail::countAllocation();
    if (fromBootstrap(p)) {
        void* moved = ready() ? next.malloc(size) : bootstrapAllocate(size, kBootstrapAlignment);
        if (moved != nullptr) {
            const std::size_t old = bootstrapSize(p);
            std::memcpy(moved, p, old < size ? old : size);
        }
        return moved;
    }
    return ready() ? next.realloc(p, size) : nullptr;
}

void* reallocarray(void* p, std::size_t count, std::size_t size) noexcept
{
    if (size != 0 && count > SIZE_MAX / size) {
        errno = ENOMEM;
        return nullptr;
    }
    return realloc(p, count * size);
}

void free(void* p) noexcept
{
    if (p == nullptr || fromBootstrap(p)) {
        return;
    }
    if (ready()) {
        next.free(p);
    }
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    if (!validAlignment(alignment) || alignment % sizeof(void*) != 0) {
        return EINVAL;
    }
    if (ready()) {
        return next.posixMemalign(out, alignment, size);
    }
    void* p = bootstrapAllocate(size, alignment);
    if (p == nullptr) {
        return ENOMEM;
    }
    *out = p;
    return 0;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    if (!validAlignment(alignment)) {
        errno = EINVAL;
        return nullptr;
    }
    return ready() ? next.alignedAlloc(alignment, size) : bootstrapAllocate(size, alignment);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    if (!validAlignment(alignment)) {
        errno = EINVAL;
        return nullptr;
    }
    return ready() ? next.memalign(alignment, size) : bootstrapAllocate(size, alignment);
}

void* valloc(std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    return ready() ? next.valloc(size) : bootstrapAllocate(size, pageSize());
}

void* pvalloc(std::size_t size) noexcept
{
    genu::test::detail::countAllocation();
    return ready() ? next.pvalloc(size)
                   : bootstrapAllocate((size + pageSize() - 1) & ~(pageSize() - 1), pageSize());
}

std::size_t malloc_usable_size(void* p) noexcept
{
    if (p == nullptr) {
        return 0;
    }
    if (fromBootstrap(p)) {
        return bootstrapSize(p);
    }
    return ready() ? next.usableSize(p) : 0;
}

} // extern "C"

// Every replaceable global operator new and delete, on the functions above: one count per new.
namespace {

void* allocateOrThrow(std::size_t size)
{
    for (;;) {
        if (void* p = std::malloc(size == 0 ? 1 : size)) {
            return p;
        }
        std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
            throw std::bad_alloc();
        }
        handler();
    }
}

void* allocateAlignedOrThrow(std::size_t size, std::align_val_t alignment)
{
    const auto align = static_cast<std::size_t>(alignment) < sizeof(void*)
        ? sizeof(void*)
        : static_cast<std::size_t>(alignment);
    for (;;) {
        void* p = nullptr;
        if (posix_memalign(&p, align, size == 0 ? 1 : size) == 0) {
            return p;
        }
        std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) {
            throw std::bad_alloc();
        }
        handler();
    }
}

} // namespace

void* operator new(std::size_t size) { return allocateOrThrow(size); }
void* operator new[](std::size_t size) { return allocateOrThrow(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocateAlignedOrThrow(size, a); }
void* operator new[](std::size_t size, std::align_val_t a)
{
    return allocateAlignedOrThrow(size, a);
}

void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    try {
        return allocateOrThrow(size);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept
{
    return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept
{
    try {
        return allocateAlignedOrThrow(size, a);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t& tag) noexcept
{
    return operator new(size, a, tag);
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#endif // GENU_SANITIZER_ALLOCATOR
