#include "core/clinical/effort_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace genu::clinical {

void EffortMetrics::add(
    double alongPathN, double sigmaN, double speedMps, double dt, int repetition) noexcept
{
    if (!std::isfinite(alongPathN) || !std::isfinite(sigmaN) || !std::isfinite(speedMps) ||
        !std::isfinite(dt) || dt < 0.0) {
        return;
    }
    ++ticks_;
    sum_ += alongPathN;
    sigmaSum_ += sigmaN;
    smoothed_ = haveSmoothed_
        ? smoothed_ + std::min(1.0, dt / kPeakSmoothingSeconds) * (alongPathN - smoothed_)
        : alongPathN;
    haveSmoothed_ = true;
    peakAssisting_ = std::max(peakAssisting_, smoothed_);
    peakResisting_ = std::max(peakResisting_, -smoothed_);
    const double work = alongPathN * speedMps * dt;
    work_ += work;
    RepetitionEffort& r =
        repetitions_[static_cast<std::size_t>(std::clamp(repetition, 0, kMaxRepetitions - 1))];
    r.seen = true;
    ++r.ticks;
    r.peakAssistingN = std::max(r.peakAssistingN, smoothed_);
    r.peakResistingN = std::max(r.peakResistingN, -smoothed_);
    r.workJ += work;
}

} // namespace genu::clinical
