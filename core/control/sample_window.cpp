#include "core/control/sample_window.hpp"

namespace genu::control {

void SampleWindow::configure(int capacity, int parameterCount)
{
    regressors_.setZero(4 * static_cast<Eigen::Index>(capacity), parameterCount);
    forces_.setZero(4 * static_cast<Eigen::Index>(capacity));
    velocities_.setZero(4 * static_cast<Eigen::Index>(capacity));
    capacity_ = capacity;
    head_ = 0;
    size_ = 0;
    pushed_ = 0;
}

void SampleWindow::pushBack(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
    const Eigen::Vector4d& qDot) noexcept
{
    const Eigen::Index s = slot(size_);
    regressors_.middleRows<4>(4 * s) = K_E;
    forces_.segment<4>(4 * s) = tau_E;
    velocities_.segment<4>(4 * s) = qDot;
    ++size_;
    ++pushed_;
}

void SampleWindow::popFront() noexcept
{
    head_ = (head_ + 1) % capacity_;
    --size_;
}

} // namespace genu::control
