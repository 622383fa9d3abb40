#pragma once

#include "app/gui/signed_in_actor.hpp"
#include "database/clinic_database.hpp"
#include "ui/reports/session_report.hpp"
#include "ui/services/session_history_service.hpp"

#include <QString>

namespace genu::gui {

// ui::SessionHistoryService over the clinic database's session repository, as the signed-in user
// (the repository checks the role and audits every read). Exports are whole or nothing: CSV and
// JSON stream to a temporary file beside the target that is renamed on success; the PDF report
// (ui/reports) is saved the same way.
class DatabaseSessionHistory : public ui::SessionHistoryService {
public:
    // CLINICNAME heads the PDF report (empty: the report's default).
    DatabaseSessionHistory(
        database::ClinicDatabase& database, const SignedInActor& actor, QString clinicName = {});

    std::vector<clinical::SessionRecord> sessionsOfPatient(const std::string& mrn) override;
    std::vector<clinical::SessionRecord> allSessions() override;
    clinical::SessionRecord session(std::int64_t id) override;
    std::vector<clinical::SessionEvent> events(std::int64_t id) override;
    std::vector<telemetry::Sample> samples(
        std::int64_t id, const clinical::TimeWindow& window) override;
    clinical::LegMassScale legMassScale(std::int64_t id) override;
    std::string legMassScaleNote(std::int64_t id) override;
    void annotate(std::int64_t id, double t, const std::string& text) override;
    std::size_t exportSession(std::int64_t id, ui::ExportFormat format,
        const clinical::TimeWindow& window, const std::string& path) override;
    control::EstimateSeries reanalyse(
        std::int64_t id, const control::ReplayEstimatorSettings& settings) override;

    // What the PDF report of the session's WINDOW shows: the patient identified for therapists,
    // pseudonymised for researchers; the events of the window and every annotation.
    ui::SessionReportData reportData(std::int64_t id, const clinical::TimeWindow& window);

private:
    database::ClinicDatabase& database_;
    const SignedInActor& actor_;
    QString clinicName_;
};

// The scale a session recorded with its estimator parameters ("leg_mass_scale", written by the
// session runner), and a note for the reader when it recorded none (then Phi_1 is shown unscaled:
// offset 0, 1 per kg).
clinical::LegMassScale sessionLegMassScale(const clinical::SessionRecord& session);
std::string sessionLegMassScaleNote(const clinical::SessionRecord& session);

} // namespace genu::gui
