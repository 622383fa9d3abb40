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
    peakAssisting_ = std::max(peakAssisting_, alongPathN);
    peakResisting_ = std::max(peakResisting_, -alongPathN);
    const double work = alongPathN * speedMps * dt;
    work_ += work;
    RepetitionEffort& r =
        repetitions_[static_cast<std::size_t>(std::clamp(repetition, 0, kMaxRepetitions - 1))];
    r.seen = true;
    ++r.ticks;
    r.peakAssistingN = std::max(r.peakAssistingN, alongPathN);
    r.peakResistingN = std::max(r.peakResistingN, -alongPathN);
    r.workJ += work;
}

} // namespace genu::clinical
