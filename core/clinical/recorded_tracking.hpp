#pragma once

// The tracking figures a session's summary JSON recorded (app/session/session_runner:
// overall.mae_mm and overall.peak_force_n, over every tick of the session). The live view's summary
// shows these; the review and the report compute the same figures from the recorded samples, which
// hold every tick too.

#include <array>
#include <optional>
#include <string_view>

namespace genu::clinical {

struct RecordedTracking {
    std::array<double, 4> maeMm{};                   // mean |e_j| per actuator (mm)
    std::optional<std::array<double, 4>> peakForceN; // largest |tau_j| (N); older sessions: none
};

// Never throws: a summary that is not JSON, or lacks overall.mae_mm, reads as none.
std::optional<RecordedTracking> recordedTracking(std::string_view summaryJson) noexcept;

} // namespace genu::clinical
