#pragma once

#include <cstddef>

namespace genu::test {

// Counts heap allocations made by this thread while alive, through a replaced global operator new,
// and forbids Eigen's own allocations (EIGEN_RUNTIME_NO_MALLOC) for the same span. Wrap a step():
//   { AllocationGuard guard; estimator.step(...); EXPECT_EQ(guard.allocations(), 0u); }
class AllocationGuard {
public:
    AllocationGuard() noexcept;
    ~AllocationGuard();
    AllocationGuard(const AllocationGuard&) = delete;
    AllocationGuard& operator=(const AllocationGuard&) = delete;

    std::size_t allocations() const noexcept;

private:
    std::size_t start_;
    bool previousEigenMallocAllowed_;
};

} // namespace genu::test
