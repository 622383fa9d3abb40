// The allocation guard itself (tests/support/allocation_guard.hpp): every allocation function it
// claims to see, seen in this build type, and nothing counted that is not an allocation. Pointers
// go through a volatile sink so that the optimizer cannot pair and delete an allocation and its
// free (GCC removes unused malloc/free and new/delete pairs).

#include "tests/support/allocation_guard.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <malloc.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <thread>
#include <vector>

namespace {

using genu::test::AllocationCounting;
using genu::test::AllocationGuard;
using genu::test::threadAllocations;

void* volatile sink = nullptr;
volatile std::size_t runtimeSize = 100; // sizes the optimizer cannot know

void keep(void* p) { sink = p; }
void* kept() { return sink; }

TEST(AllocationGuard, CountsInThisBuild)
{
    EXPECT_NE(genu::test::allocationCounting(), AllocationCounting::Unavailable);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    EXPECT_EQ(genu::test::allocationCounting(), AllocationCounting::SanitizerHook);
#else
    EXPECT_EQ(genu::test::allocationCounting(), AllocationCounting::Interposed);
#endif
}

TEST(AllocationGuard, CountsMalloc)
{
    AllocationGuard guard;
    keep(std::malloc(runtimeSize));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
}

TEST(AllocationGuard, CountsCalloc)
{
    AllocationGuard guard;
    keep(std::calloc(runtimeSize, 8));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
}

TEST(AllocationGuard, CountsReallocGrowingABlock)
{
    keep(std::malloc(16));
    AllocationGuard guard;
    keep(std::realloc(kept(), runtimeSize * 10000));
    EXPECT_EQ(guard.allocations(), 1u);
    ASSERT_NE(kept(), nullptr);
    std::free(kept());
}

TEST(AllocationGuard, CountsPosixMemalign)
{
    AllocationGuard guard;
    void* p = nullptr;
    ASSERT_EQ(posix_memalign(&p, 64, runtimeSize), 0);
    keep(p);
    EXPECT_EQ(guard.allocations(), 1u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
    std::free(kept());
}

TEST(AllocationGuard, CountsAlignedAlloc)
{
    AllocationGuard guard;
    keep(std::aligned_alloc(64, 64 * runtimeSize));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
}

TEST(AllocationGuard, CountsMemalign)
{
    AllocationGuard guard;
    keep(memalign(64, runtimeSize));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
}

TEST(AllocationGuard, CountsVallocAndPvalloc)
{
    AllocationGuard guard;
    keep(valloc(runtimeSize));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
    keep(pvalloc(runtimeSize));
    EXPECT_EQ(guard.allocations(), 2u);
    std::free(kept());
}

TEST(AllocationGuard, CountsNew)
{
    AllocationGuard guard;
    keep(new double(1.0));
    EXPECT_EQ(guard.allocations(), 1u);
    delete static_cast<double*>(kept());
}

TEST(AllocationGuard, CountsNewArray)
{
    AllocationGuard guard;
    keep(new double[runtimeSize]);
    EXPECT_EQ(guard.allocations(), 1u);
    delete[] static_cast<double*>(kept());
}

struct alignas(128) OverAligned {
    std::array<double, 4> values{};
};

TEST(AllocationGuard, CountsAlignedNew)
{
    AllocationGuard guard;
    keep(new OverAligned);
    EXPECT_EQ(guard.allocations(), 1u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(kept()) % 128, 0u);
    delete static_cast<OverAligned*>(kept());
    keep(new OverAligned[3]);
    EXPECT_EQ(guard.allocations(), 2u);
    delete[] static_cast<OverAligned*>(kept());
}

TEST(AllocationGuard, CountsNothrowNew)
{
    AllocationGuard guard;
    keep(new (std::nothrow) double(1.0));
    EXPECT_EQ(guard.allocations(), 1u);
    delete static_cast<double*>(kept());
    keep(new (std::nothrow) double[runtimeSize]);
    EXPECT_EQ(guard.allocations(), 2u);
    delete[] static_cast<double*>(kept());
    keep(new (std::nothrow) OverAligned);
    EXPECT_EQ(guard.allocations(), 3u);
    delete static_cast<OverAligned*>(kept());
}

TEST(AllocationGuard, CountsVectorGrowth)
{
    std::vector<double> v;
    AllocationGuard guard;
    for (std::size_t i = 0; i < runtimeSize; ++i) {
        v.push_back(static_cast<double>(i));
    }
    keep(v.data());
    EXPECT_GE(
        guard.allocations(), 2u); // grows geometrically: several reallocations for 100 elements
}

TEST(AllocationGuard, CountsADynamicEigenMatrix)
{
    AllocationGuard guard;
    const auto n = static_cast<Eigen::Index>(runtimeSize);
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
    keep(m.data());
    EXPECT_EQ(
        guard.allocations(), 1u); // Eigen's aligned_malloc: std::malloc (glibc aligns to 16 bytes)
    Eigen::VectorXd x = m * Eigen::VectorXd::Ones(n); // a temporary and the result
    keep(x.data());
    EXPECT_GE(guard.allocations(), 2u);
}

TEST(AllocationGuard, CountsAStringBeyondTheSmallStringOptimization)
{
    AllocationGuard guard;
    std::string s(runtimeSize, 'x');
    keep(s.data());
    EXPECT_EQ(guard.allocations(), 1u);
}

TEST(AllocationGuard, CountsAllocationsMadeInsideTheCLibrary)
{
    AllocationGuard guard;
    keep(strdup("a string copied by the C library's own malloc call"));
    EXPECT_EQ(guard.allocations(), 1u);
    std::free(kept());
}

TEST(AllocationGuard, CountsNothingWhenNothingAllocates)
{
    std::vector<double> v;
    v.reserve(runtimeSize);
    std::string small(7, 'x');
    AllocationGuard guard;
    for (std::size_t i = 0; i < runtimeSize; ++i) {
        v.push_back(static_cast<double>(i)); // within the reserved capacity
    }
    Eigen::Matrix4d m =
        Eigen::Matrix4d::Identity() * static_cast<double>(runtimeSize); // fixed size: the stack
    small[0] = 'y';                                                     // within the small buffer
    keep(v.data());
    keep(m.data());
    keep(small.data());
    EXPECT_EQ(guard.allocations(), 0u);
}

TEST(AllocationGuard, FreesCountNothing)
{
    void* a = std::malloc(runtimeSize);
    auto* b = new double(2.0);
    auto* c = new double[runtimeSize];
    auto* d = new OverAligned;
    std::vector<double> v(runtimeSize);
    AllocationGuard guard;
    std::free(a);
    delete b;
    delete[] c;
    delete d;
    v = std::vector<double>(); // frees the old buffer, allocates nothing
    EXPECT_EQ(guard.allocations(), 0u);
}

TEST(AllocationGuard, IgnoresOtherThreadsAllocations)
{
    std::atomic<int> phase{0}; // 0: wait, 1: allocate, 2: done
    std::atomic<std::uint64_t> otherCounted{0};
    std::thread other([&] {
        while (phase.load() == 0) {
            std::this_thread::yield();
        }
        const std::uint64_t before = threadAllocations();
        for (int i = 0; i < 100; ++i) {
            void* volatile p = std::malloc(64);
            std::free(p);
            double* volatile q = new double(1.0);
            delete q;
        }
        otherCounted = threadAllocations() - before;
        phase = 2;
    });
    {
        AllocationGuard guard;
        phase = 1;
        while (phase.load() != 2) {
            std::this_thread::yield();
        }
        EXPECT_EQ(guard.allocations(), 0u);
    }
    other.join();
    EXPECT_GE(otherCounted.load(), 200u); // the other thread's own count saw them
}

TEST(AllocationGuard, NestedGuardsEachCountTheirOwnSpan)
{
    AllocationGuard outer;
    keep(std::malloc(runtimeSize));
    std::free(kept());
    {
        AllocationGuard inner;
        keep(std::malloc(runtimeSize));
        std::free(kept());
        keep(std::malloc(runtimeSize));
        std::free(kept());
        EXPECT_EQ(inner.allocations(), 2u);
        EXPECT_EQ(outer.allocations(), 3u);
    }
    keep(std::malloc(runtimeSize));
    std::free(kept());
    EXPECT_EQ(outer.allocations(), 4u);
}

TEST(AllocationGuard, ThreadAllocationsCountsWithoutAGuard)
{
    const std::uint64_t before = threadAllocations();
    keep(std::malloc(runtimeSize));
    std::free(kept());
    EXPECT_EQ(threadAllocations() - before, 1u);
}

} // namespace
