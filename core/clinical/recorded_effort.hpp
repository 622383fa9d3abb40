#pragma once

// The patient's effort an active session's summary JSON recorded (app/session, "effort":
// clinical::EffortMetrics; docs/active-exercises.md): the largest force along the path helping and
// resisting the motion, the patient's work, the mean 95 % band, per repetition. Passive sessions
// and older ones have no "effort": `recorded` is false. An active session whose force along the
// path was never defined has "effort": null: recorded, not measured.

#include <optional>
#include <string_view>
#include <vector>

namespace genu::clinical {

struct RecordedRepetitionEffort {
    int index = 0;
    double peakAssistingN = 0.0;
    double peakResistingN = 0.0;
    double workJ = 0.0;
};

struct RecordedEffortValues {
    double peakAssistingN = 0.0;
    double peakResistingN = 0.0;
    double workJ = 0.0;
    double bandN = 0.0;
    std::vector<RecordedRepetitionEffort> repetitions;
};

struct RecordedEffort {
    bool recorded = false;                      // the summary has "effort"
    std::optional<RecordedEffortValues> values; // empty: not measured
};

// Never throws: a summary that is not JSON, or lacks the keys, reads as not recorded.
RecordedEffort recordedEffort(std::string_view summaryJson) noexcept;

} // namespace genu::clinical
