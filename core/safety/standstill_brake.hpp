#pragma once

// The brakes of a hold (docs/safety.md, "The brakes hold a standstill"): once the robot holds
// still on purpose with its drives on, the brakes go on, and they stay on until the robot leaves
// the hold. A planned hold (a pause, a stop, an emergency stop, a held alarm: the path has come to
// rest) brakes plannedSeconds after its reference came to rest, whatever the counters say: a
// counter frozen as the path stopped shows nothing moving while its actuator runs away. A fault's
// hold, which pulls the platform back to where it tripped, brakes once every counter has stayed
// within stillBand for stillSeconds: a brake that caught the leg mid-way would hold it where a
// knock left it. A position hold keeps what its counters see; the brakes keep what they do not: an
// actuator whose counter froze unnoticed, a patient who pushes harder than the outer drives can
// answer. The drives keep their hold force under the brakes, so releasing them (resume, start) lets
// nothing drop: the path then ramps up from rest, and the brake's release time passes while the
// reference has moved micrometres. Real-time: no allocation, no throw.

#include "core/model/coordinates.hpp"

#include <cstdint>

namespace genu::safety {

using model::ActuatorVector;

enum class Standstill : std::uint8_t {
    None,    // moving, or the drives are off: the brakes are released (or the backend's)
    Planned, // the path's reference at rest in a pause, stop, emergency stop or held alarm
    Settling // a fault's hold settling where it tripped
};

struct StandstillBrakeSettings {
    // s after a planned hold's reference came to rest: the path decelerated to it, so the PD has
    // little left to settle, and a counter frozen as the path stopped lets its actuator run until
    // the brakes hold (their own engage time comes on top).
    double plannedSeconds = 0.1;
    // s with every counter within stillBand in a fault's hold.
    double stillSeconds = 0.2;
    double stillBand = 1e-4; // m (5 counts of an outer actuator): a count or two of dither is still
};

class StandstillBrake {
public:
    explicit StandstillBrake(const StandstillBrakeSettings& settings) noexcept : settings_(settings)
    {
    }

    // One tick: what kind of standstill the robot is in, the measured q and the tick's period
    // (s). Whether the brakes are applied after it.
    bool update(Standstill standstill, const ActuatorVector& q, double dt) noexcept;

    bool applied() const noexcept { return applied_; }
    const StandstillBrakeSettings& settings() const noexcept { return settings_; }

private:
    StandstillBrakeSettings settings_;
    bool applied_ = false;
    Standstill kind_ = Standstill::None;
    bool watching_ = false;
    ActuatorVector from_ = ActuatorVector::Zero(); // where a settling window began (m)
    double still_ = 0.0; // s of the standstill (settling: within the band)
};

} // namespace genu::safety
