#include "core/safety/standstill_brake.hpp"

#include <algorithm>

namespace genu::safety {

bool StandstillBrake::update(Standstill standstill, const ActuatorVector& q, double dt) noexcept
{
    if (standstill == Standstill::None) {
        applied_ = watching_ = false;
        kind_ = Standstill::None;
        still_ = 0.0;
        return applied_;
    }
    if (applied_) {
        // Once on, they stay on for the whole hold (a fault in a pause, its acknowledge): a brake
        // that slips under a push is still the best hold there is, and the drives hold behind it.
        return applied_;
    }
    if (standstill != kind_) {
        kind_ = standstill;
        watching_ = false;
        still_ = 0.0;
    }
    // A reading that is not a number cannot show the hold settling: the brakes hold what the
    // counters do not see, so it brakes once the settling time has passed.
    if (standstill == Standstill::Settling && q.allFinite()) {
        if (!watching_ || (q - from_).cwiseAbs().maxCoeff() > settings_.stillBand) {
            watching_ = true;
            from_ = q;
            still_ = 0.0;
            return applied_;
        }
    }
    still_ += std::max(0.0, dt);
    // Within a nanosecond: ten periods of 0.01 s add up to a hair under 0.1 s.
    applied_ = still_ + 1e-9 >=
        (standstill == Standstill::Planned ? settings_.plannedSeconds : settings_.stillSeconds);
    return applied_;
}

} // namespace genu::safety
