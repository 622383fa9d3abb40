#include "tests/database/support/test_sample_source.hpp"

#include <cmath>

namespace genu::test {

bool TestSampleSource::push(const telemetry::Sample& sample)
{
    const std::lock_guard lock(mutex_);
    if (queue_.size() >= capacity_) {
        ++dropped_;
        return false;
    }
    queue_.push_back(sample);
    return true;
}

std::size_t TestSampleSource::drain(std::span<telemetry::Sample> out) noexcept
{
    const std::lock_guard lock(mutex_);
    std::size_t n = 0;
    while (n < out.size() && !queue_.empty()) {
        out[n++] = queue_.front();
        queue_.pop_front();
    }
    return n;
}

std::size_t TestSampleSource::dropped() const noexcept
{
    const std::lock_guard lock(mutex_);
    return dropped_;
}

std::size_t TestSampleSource::size() const
{
    const std::lock_guard lock(mutex_);
    return queue_.size();
}

telemetry::Sample makeSample(std::uint64_t tick, double rateHz)
{
    telemetry::Sample s;
    s.tick = tick;
    const double t = static_cast<double>(tick) / rateHz;
    s.t = t;
    for (std::size_t i = 0; i < 4; ++i) {
        const double k = static_cast<double>(i + 1);
        s.qRef[i] = 0.75 + 0.05 * std::sin(0.5 * t + k);
        s.q[i] = s.qRef[i] + 1e-4 * std::cos(3.0 * t + k);
        s.qDot[i] = 0.025 * std::cos(0.5 * t + k);
        s.e[i] = s.q[i] - s.qRef[i];
        s.tau[i] = 100.0 * k + 20.0 * std::sin(t * k);
        s.pose[i] = 0.1 * std::sin(0.3 * t * k);
        s.effort[i] = 15.0 * std::sin(0.7 * t + k);
    }
    s.effortAlongPath = 20.0 * std::sin(0.7 * t);
    s.effortAlongPathSigma = 2.5;
    s.estimatedCount = 2;
    s.thetaHat[0] = 3.5 + 1e-3 * t;
    s.thetaHat[1] = -0.25;
    s.sigma[0] = 0.01 / (1.0 + t);
    s.sigma[1] = 0.02;
    s.stage = static_cast<std::int32_t>(tick / 1000);
    s.flags = (tick % 97 == 0) ? telemetry::kFlagLearning : 0u;
    return s;
}

} // namespace genu::test
