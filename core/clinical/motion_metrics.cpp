#include "core/clinical/motion_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace genu::clinical {

void MotionMetrics::add(const telemetry::Sample& sample) noexcept
{
    if (count_ == 0) {
        low_ = sample.pose;
        high_ = sample.pose;
    }
    ++count_;
    for (std::size_t i = 0; i < low_.size(); ++i) {
        low_[i] = std::min(low_[i], sample.pose[i]);
        high_[i] = std::max(high_[i], sample.pose[i]);
    }
    if (sample.stage != kLachmanTestStage) {
        return;
    }
    if (!testStarted_) {
        testStarted_ = true;
        testStart_ = {sample.pose[0], sample.pose[1]};
    }
    displacement_ = std::max(
        displacement_, std::hypot(sample.pose[0] - testStart_[0], sample.pose[1] - testStart_[1]));
}

std::optional<std::array<double, 4>> MotionMetrics::rangeOfMotion() const noexcept
{
    if (count_ == 0) {
        return std::nullopt;
    }
    std::array<double, 4> range{};
    for (std::size_t i = 0; i < range.size(); ++i) {
        range[i] = high_[i] - low_[i];
    }
    return range;
}

std::optional<double> MotionMetrics::lachmanDisplacement() const noexcept
{
    if (!testStarted_) {
        return std::nullopt;
    }
    return displacement_;
}

MotionMetrics motionMetricsOf(std::span<const telemetry::Sample> samples) noexcept
{
    MotionMetrics m;
    for (const telemetry::Sample& s : samples) {
        m.add(s);
    }
    return m;
}

} // namespace genu::clinical
