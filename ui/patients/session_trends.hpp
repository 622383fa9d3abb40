#pragma once

// What a patient's history plots per session (clinical.md "Trends"): read from the session's
// record (legMassKg) and its summary JSON. A value a session did not record stays empty, so that a
// trend skips it instead of drawing a zero.
//
// Summary keys read (SI unless the key names the unit): leg_mass_kg (through legMassKg);
// tracking error: overall.mae_mm or tracking_mae_mm (per actuator: the largest is plotted);
// range of motion: range_of_motion.{x_m, z_m, theta_rad, psi_rad} (peak-to-peak of the measured
// pose; when the summary has none, the history measures it from the recorded samples);
// Lachman: lachman.displacement_m (the anterior translation reached; when absent from a Lachman
// session's summary, the largest x-z distance of the measured pose from where the test stage
// began); active exercises: effort.{peak_resisting_n, peak_assisting_n} (the patient's largest
// force along the path against and with the motion, docs/active-exercises.md).

#include "core/clinical/session_record.hpp"
#include "core/telemetry/sample.hpp"

#include <QDateTime>

#include <optional>
#include <span>
#include <vector>

namespace genu::ui {

struct SessionTrendPoint {
    std::int64_t sessionId = 0;
    QDateTime startedAt; // UTC
    std::optional<double> legMassKg;
    std::optional<double> trackingErrorMm; // the largest actuator's mean absolute error
    std::optional<double> rangeXMm;        // platform centre x, peak to peak
    std::optional<double> rangeZMm;
    std::optional<double> rangeThetaDeg;
    std::optional<double> rangePsiDeg;
    std::optional<double> lachmanMm;        // anterior displacement reached
    bool lachman = false;                   // a Lachman test (summary.exercise)
    std::optional<double> effortResistingN; // an active exercise's peak force against the motion
    std::optional<double> effortAssistingN; // and with it
    // An isokinetic exercise's peak effort over its load range, and the set speed it was at.
    std::optional<double> isokineticPeakN;
    std::optional<double> isokineticSpeedMmS;
};

SessionTrendPoint trendPointOf(const clinical::SessionRecord& session);
bool hasRange(const SessionTrendPoint& point) noexcept;
// Whether measure() would add anything from the recorded samples.
bool needsSamples(const SessionTrendPoint& point) noexcept;
// Fills what the summary lacked from the recorded SAMPLES: the peak-to-peak range of the measured
// pose and, for a Lachman test, the displacement reached in its test stage (1). No change without
// samples.
void measure(SessionTrendPoint& point, std::span<const telemetry::Sample> samples);
// Oldest first, sessions without a start time left out.
std::vector<SessionTrendPoint> trendOf(const std::vector<clinical::SessionRecord>& sessions);

} // namespace genu::ui
