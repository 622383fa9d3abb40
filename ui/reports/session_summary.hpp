#pragma once

// What a finished session amounts to (clinical.md "After the session"; algorithms.md "Metrics"),
// computed from its recorded samples and events so that the review page and the report agree:
// duration, repetitions, tracking MAE per stage and actuator, RV of the control action per
// actuator, the final leg-mass estimate with its uncertainty, alarms by priority.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/session_record.hpp"
#include "core/telemetry/sample.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace genu::ui {

struct StageSummary {
    int stage = 0;
    double from = 0.0;                 // s
    double to = 0.0;                   // s
    std::uint64_t samples = 0;
    std::array<double, 4> maeMm{};     // mean |e_j| (mm)
};

struct SessionSummary {
    double durationS = 0.0;            // last sample time minus the first
    std::uint64_t samples = 0;
    std::optional<int> repetitions;    // from the session's recorded summary when it has one
    std::vector<StageSummary> stages;  // in the order the stages ran
    std::array<double, 4> maeMm{};     // over the whole session (mm)
    std::array<double, 4> stdMm{};     // standard deviation of e_j (mm)
    std::array<double, 4> rvN{};       // RV of the control action tau_j (N)
    std::optional<double> legMassKg;   // the last sample's estimate of Phi_1, in kg
    std::optional<double> legMassSigmaKg;
    int alarms = 0;                    // events of kind alarm
    int highAlarms = 0;                // of them, high priority
    std::uint64_t saturatedSamples = 0;
};

SessionSummary summariseSession(const clinical::SessionRecord& session, std::span<const clinical::SessionEvent> events,
                                std::span<const telemetry::Sample> samples, const clinical::LegMassScale& scale);

} // namespace genu::ui
