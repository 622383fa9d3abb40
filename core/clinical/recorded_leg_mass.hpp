#pragma once

// The leg mass a session's summary JSON recorded (app/session/session_runner: leg_mass_kg, null
// when not measured, with leg_mass_reason; leg_mass_band_kg, the 95 % half-width; leg_mass_source).
// Sessions recorded before the leg was weighed have no leg_mass_source: `weighed` is false, and
// a reader falls back to what it showed before (their last estimate, named as such).

#include <optional>
#include <string>
#include <string_view>

namespace genu::clinical {

struct RecordedLegMass {
    bool weighed = false;         // the summary says how the leg was weighed
    std::optional<double> massKg; // the measurement; empty: not measured
    std::optional<double> bandKg; // its 95 % half-width
    std::string source;           // where it was weighed, e.g. "stage 0 (warm-up)"
    std::string reason;           // why it was not measured
};

// Never throws: a summary that is not JSON, or lacks the keys, reads as not weighed.
RecordedLegMass recordedLegMass(std::string_view summaryJson) noexcept;

} // namespace genu::clinical
