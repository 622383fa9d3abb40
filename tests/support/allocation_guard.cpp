#include "tests/support/allocation_guard.hpp"

#include <Eigen/Core>

#include <cstdlib>
#include <new>

namespace {

// Per thread, so that a guard measures only the code it wraps, not the test runner's other threads.
thread_local std::size_t allocationCount = 0;

void* allocate(std::size_t size)
{
    ++allocationCount;
    if (size == 0) {
        size = 1;
    }
    if (void* p = std::malloc(size)) {
        return p;
    }
    throw std::bad_alloc();
}

void* allocateAligned(std::size_t size, std::align_val_t alignment)
{
    ++allocationCount;
    const auto align = static_cast<std::size_t>(alignment);
    const std::size_t rounded = (size + align - 1) / align * align;
    if (void* p = std::aligned_alloc(align, rounded == 0 ? align : rounded)) {
        return p;
    }
    throw std::bad_alloc();
}

} // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return allocateAligned(size, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace genu::test {

AllocationGuard::AllocationGuard() noexcept
    : start_(allocationCount), previousEigenMallocAllowed_(Eigen::internal::is_malloc_allowed())
{
    Eigen::internal::set_is_malloc_allowed(false);
}

AllocationGuard::~AllocationGuard() { Eigen::internal::set_is_malloc_allowed(previousEigenMallocAllowed_); }

std::size_t AllocationGuard::allocations() const noexcept { return allocationCount - start_; }

} // namespace genu::test
