#pragma once

// What a finished session amounts to (clinical.md "After the session"; algorithms.md "Metrics"),
// computed from its recorded samples and events so that the review page and the report agree:
// duration, repetitions, tracking MAE per stage and actuator, RV of the control action per
// actuator, the leg's mass as the session weighed it (core/clinical/recorded_leg_mass.hpp; for
// sessions recorded before the leg was weighed, their last estimate, named as such), alarms by
// priority.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/recorded_effort.hpp"
#include "core/clinical/recorded_guidance.hpp"
#include "core/clinical/recorded_isokinetic.hpp"
#include "core/clinical/session_record.hpp"
#include "core/telemetry/sample.hpp"

#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace genu::ui {

struct StageSummary {
    int stage = 0;
    double from = 0.0; // s
    double to = 0.0;   // s
    std::uint64_t samples = 0;
    std::array<double, 4> maeMm{}; // mean |e_j| (mm)
};

struct SessionSummary {
    double durationS = 0.0; // last sample time minus the first
    std::uint64_t samples = 0;
    std::optional<int> repetitions;      // from the session's recorded summary when it has one
    std::vector<StageSummary> stages;    // in the order the stages ran
    std::array<double, 4> maeMm{};       // over the whole session (mm)
    std::array<double, 4> stdMm{};       // standard deviation of e_j (mm)
    std::array<double, 4> rvN{};         // RV of the control action tau_j (N)
    std::array<double, 4> peakForceN{};  // largest |tau_j| (N)
    std::optional<double> legMassKg;     // the leg's mass as measured (kg); empty: not measured
    std::optional<double> legMassBandKg; // its 95 % half-width
    bool legMassWeighed = false; // from a weighing phase; false: an older session's last estimate
    std::string legMassNote;     // where it was weighed, or why it was not measured
    int alarms = 0;              // events of kind alarm
    int highAlarms = 0;          // of them, high priority
    std::uint64_t saturatedSamples = 0;
    // An active exercise's effort along the path (docs/active-exercises.md), from its summary.
    clinical::RecordedEffort effort;
    // A guided exercise's guidance, from its summary; none when unguided.
    std::optional<clinical::RecordedGuidance> guidance;
    // An isokinetic exercise's load range, from its summary.
    clinical::RecordedIsokinetic isokinetic;
};

// "4.27 kg +- 0.15 kg (95 %), weighed in stage 0 (warm-up)", "not measured: <reason>", or for an
// older session "4.31 kg +- 0.20 kg (last estimate)". Translated (context
// genu::ui::SessionSummary).
QString legMassText(const SessionSummary& summary);

// "helping up to 4 N, resisting up to 32 N, work -3.1 J (band +- 5 N)" or "not measured"; empty
// for a session that records no effort (a passive one). Translated.
QString effortText(const SessionSummary& summary);

// "50 % at the start, 20 % at the end (corridor +- 10 mm)"; empty for an unguided session.
// Translated.
QString guidanceText(const SessionSummary& summary);

// "set 20 mm/s: held at 20.4 mm/s for 38.8 s, peak 42.6 N", "set 20 mm/s: not measured (...)",
// empty for a session that is not isokinetic. Translated.
QString isokineticText(const SessionSummary& summary);

SessionSummary summariseSession(const clinical::SessionRecord& session,
    std::span<const clinical::SessionEvent> events, std::span<const telemetry::Sample> samples,
    const clinical::LegMassScale& scale);

} // namespace genu::ui
