#pragma once

#include "core/clinical/session_event.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace genu::clinical {

enum class SessionStatus { Running, Completed, Stopped, Aborted, Interrupted };
std::string statusName(SessionStatus status);
std::optional<SessionStatus> statusFromName(const std::string& name);

// What a session records before its first sample (clinical.md "Everything recorded").
struct SessionStart {
    std::int64_t patientId = 0;
    std::int64_t protocolVersionId = 0;
    std::string side;             // left or right
    double rateHz = 100.0;        // control rate
    std::string robotDescription; // the description JSON the worker ran with
    std::string softwareVersion;
    std::string estimator;           // wls, rls, or none
    std::string estimatorParameters; // JSON object
    std::string gains;               // JSON object
};

struct SessionRecord {
    std::int64_t id = 0;
    std::int64_t patientId = 0;
    std::string patient; // record number, or the pseudonym for researchers
    std::string protocol;
    int protocolVersion = 0;
    std::int64_t protocolVersionId = 0;
    std::string therapist;
    std::string side;
    SessionStatus status = SessionStatus::Running;
    std::string startedAt;
    std::string endedAt; // empty while running
    double rateHz = 0.0;
    std::string robotDescription;
    std::string softwareVersion;
    std::string estimator;
    std::string estimatorParameters;
    std::string gains;
    std::string summary; // JSON object (metrics as in `experiment`), empty until finished
    std::int64_t samples = 0;
    std::optional<double> lastT;
    std::optional<double> legMassKg; // summary.leg_mass_kg when present
};

// A window of session time in s; open ends by default.
struct TimeWindow {
    std::optional<double> from;
    std::optional<double> to;
};

} // namespace genu::clinical
