#include "core/metrics/tracking_metrics.hpp"

#include <cmath>

namespace genu::metrics {

void SignalStatistics::add(double x) noexcept
{
    ++n_;
    sumAbsolute_ += std::abs(x);
    const double delta = x - mean_;
    mean_ += delta / static_cast<double>(n_);
    m2_ += delta * (x - mean_);
}

double SignalStatistics::meanAbsolute() const noexcept
{
    return n_ == 0 ? 0.0 : sumAbsolute_ / static_cast<double>(n_);
}

double SignalStatistics::standardDeviation() const noexcept
{
    return n_ == 0 ? 0.0 : std::sqrt(m2_ / static_cast<double>(n_));
}

void VariationStatistics::add(double x) noexcept
{
    if (n_ > 0) {
        sumChange_ += std::abs(x - previous_);
    }
    previous_ = x;
    ++n_;
}

double VariationStatistics::relativeVariation() const noexcept
{
    return n_ < 2 ? 0.0 : sumChange_ / static_cast<double>(n_);
}

} // namespace genu::metrics
