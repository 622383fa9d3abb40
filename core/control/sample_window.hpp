#pragma once

#include "core/control/estimator.hpp"

#include <cstdint>

namespace genu::control {

// The window of Algorithm 1: at most S samples (K_E: 4 x EP, tau_E: 4, and the velocities q_dot the
// band's friction term needs), oldest first, in storage
// allocated once by configure() so that the real-time tick never allocates.
class SampleWindow {
public:
    // Allocates room for `capacity` samples of `parameterCount` columns.
    void configure(int capacity, int parameterCount);

    int capacity() const noexcept { return capacity_; }
    int size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    bool full() const noexcept { return size_ == capacity_; }
    // Number of samples ever pushed: the sequence number of the next one.
    std::uint64_t pushedCount() const noexcept { return pushed_; }
    // Sequence number of the oldest sample (valid when not empty).
    std::uint64_t oldestSequence() const noexcept
    {
        return pushed_ - static_cast<std::uint64_t>(size_);
    }

    // Thread: real-time (no alloc, no lock, no throw).
    void clear() noexcept
    {
        head_ = 0;
        size_ = 0;
    }
    // Precondition: not full.
    // Thread: real-time (no alloc, no lock, no throw).
    void pushBack(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
        const Eigen::Vector4d& qDot) noexcept;
    // Precondition: not empty.
    // Thread: real-time (no alloc, no lock, no throw).
    void popFront() noexcept;

    // Sample i counted from the oldest (0 <= i < size()).
    auto regressor(int i) const noexcept { return regressors_.middleRows<4>(4 * slot(i)); }
    auto force(int i) const noexcept { return forces_.segment<4>(4 * slot(i)); }
    auto velocity(int i) const noexcept { return velocities_.segment<4>(4 * slot(i)); }

private:
    Eigen::Index slot(int i) const noexcept
    {
        return static_cast<Eigen::Index>((head_ + i) % capacity_);
    }

    Eigen::MatrixXd regressors_; // 4 S x EP, sample at slot s in rows 4s..4s+3
    Eigen::VectorXd forces_;     // 4 S
    Eigen::VectorXd velocities_; // 4 S
    int capacity_ = 0;
    int head_ = 0;
    int size_ = 0;
    std::uint64_t pushed_ = 0;
};

} // namespace genu::control
