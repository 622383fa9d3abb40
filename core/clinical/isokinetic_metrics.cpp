#include "core/clinical/isokinetic_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace genu::clinical {

void IsokineticMetrics::add(double referenceSpeed, double measuredSpeed, bool effortDefined,
    double alongPathN, double dt, int repetition, double pathTime) noexcept
{
    if (!std::isfinite(referenceSpeed) || !std::isfinite(measuredSpeed) || !std::isfinite(dt) ||
        dt < 0.0 || !(setSpeed_ > 0.0)) {
        return;
    }
    const bool defined = effortDefined && std::isfinite(alongPathN);
    if (defined) {
        smoothed_ = haveSmoothed_
            ? smoothed_ + std::min(1.0, dt / kPeakSmoothingSeconds) * (alongPathN - smoothed_)
            : alongPathN;
        haveSmoothed_ = true;
    }
    // Counted from the tick it is reached: a tick of it is a tick at the set speed.
    atSpeedFor_ = referenceSpeed >= kAtSpeedShare * setSpeed_ ? atSpeedFor_ + dt : 0.0;
    if (atSpeedFor_ < kSettleSeconds || !defined) {
        return;
    }
    ++ticks_;
    seconds_ += dt;
    speedSum_ += measuredSpeed;
    peak_ = std::max(peak_, smoothed_);
    IsokineticRepetition& r =
        repetitions_[static_cast<std::size_t>(std::clamp(repetition, 0, kMaxRepetitions - 1))];
    r.seen = true;
    ++r.ticks;
    r.speedSum += measuredSpeed;
    if (smoothed_ > r.peakN) {
        r.peakN = smoothed_;
        r.peakPathTimeS = pathTime;
    }
    r.workJ += alongPathN * measuredSpeed * dt;
}

} // namespace genu::clinical
