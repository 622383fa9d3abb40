#pragma once

// Recorded sessions as the GUI reads them (patient history, review, reports, re-analysis). The app
// implements it over the session repository; every call runs as the signed-in user, so the role
// checks and the audit trail are the repository's.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/session_record.hpp"
#include "core/control/estimator_replay.hpp"
#include "core/telemetry/sample.hpp"
#include "ui/services/service_error.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace genu::ui {

enum class ExportFormat { Csv, Json, Pdf };

class SessionHistoryService {
public:
    virtual ~SessionHistoryService() = default;

    // Newest first.
    virtual std::vector<clinical::SessionRecord> sessionsOfPatient(const std::string& mrn) = 0;
    virtual std::vector<clinical::SessionRecord> allSessions() = 0;
    virtual clinical::SessionRecord session(std::int64_t id) = 0;
    virtual std::vector<clinical::SessionEvent> events(std::int64_t id) = 0;
    virtual std::vector<telemetry::Sample> samples(
        std::int64_t id, const clinical::TimeWindow& window) = 0;
    // thetaHat[0] -> kg for this session's samples (recorded with the session).
    virtual clinical::LegMassScale legMassScale(std::int64_t id) = 0;
    // Why legMassScale() is not the session's own (it recorded none); empty when it is.
    virtual std::string legMassScaleNote(std::int64_t) { return {}; }
    virtual void annotate(std::int64_t id, double t, const std::string& text) = 0;
    // Writes the file whole or not at all; returns the rows (CSV, JSON) or pages (PDF) written.
    virtual std::size_t exportSession(std::int64_t id, ExportFormat format,
        const clinical::TimeWindow& window, const std::string& path) = 0;
    // Re-analysis (research): the whole recording replayed offline through another estimator
    // (core/control/estimator_replay.hpp), from the estimate the session started with.
    virtual control::EstimateSeries reanalyse(std::int64_t, const control::ReplayEstimatorSettings&)
    {
        throw ServiceError("re-analysis is not available here");
    }
};

} // namespace genu::ui
