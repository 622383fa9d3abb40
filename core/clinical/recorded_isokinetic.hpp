#pragma once

// The load range an isokinetic session's summary JSON recorded (app/session, "isokinetic":
// clinical::IsokineticMetrics; docs/active-exercises.md "Isokinetic"): the set speed, the measured
// speed and the peak effort over the load range, per repetition. Other sessions have none:
// `recorded` is false. An isokinetic session whose reference never ran at the set speed with the
// force along the path defined has "isokinetic": null: recorded, not measured.

#include <optional>
#include <string_view>
#include <vector>

namespace genu::clinical {

struct RecordedIsokineticRepetition {
    int index = 0;
    double loadRangeTicks = 0.0;
    double meanSpeedMmS = 0.0;
    double peakN = 0.0;
    double peakPathTimeS = 0.0;
    double workJ = 0.0;
};

struct RecordedIsokineticValues {
    double setSpeedMmS = 0.0;
    double loadRangeTicks = 0.0;
    double loadRangeS = 0.0;
    double meanSpeedMmS = 0.0;
    double peakN = 0.0;
    std::vector<RecordedIsokineticRepetition> repetitions;
};

struct RecordedIsokinetic {
    bool recorded = false;                          // the summary has "isokinetic"
    std::optional<RecordedIsokineticValues> values; // empty: not measured
};

// Never throws: a summary that is not JSON, or lacks the keys, reads as not recorded.
RecordedIsokinetic recordedIsokinetic(std::string_view summaryJson) noexcept;

} // namespace genu::clinical
