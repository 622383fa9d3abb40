#pragma once

// The guidance a guided session's summary JSON recorded (app/session, "guidance";
// docs/active-exercises.md "Guidance"): the guidance it started at, the guidance at its end (after
// the therapist's changes, each also an event), the corridor's half-width. Unguided sessions and
// older ones have none.

#include <optional>
#include <string_view>

namespace genu::clinical {

struct RecordedGuidance {
    double initialPercent = 0.0;
    double finalPercent = 0.0;
    double corridorHalfWidthMm = 0.0;
};

// Never throws: a summary that is not JSON, or lacks any of the keys, reads as unguided.
std::optional<RecordedGuidance> recordedGuidance(std::string_view summaryJson) noexcept;

} // namespace genu::clinical
