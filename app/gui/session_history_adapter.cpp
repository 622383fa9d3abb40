#include "app/gui/session_history_adapter.hpp"

#include "app/gui/service_call.hpp"
#include "app/session/recorded_estimation.hpp"
#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "core/model/robot_description_loader.hpp"

#include <QCoreApplication>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <utility>

namespace genu::gui {

namespace {

bool within(const clinical::TimeWindow& window, double t)
{
    return (!window.from || t >= *window.from) && (!window.to || t <= *window.to);
}

// Writes through WRITE to PATH.partial, then renames it to PATH; nothing is left on failure.
template <typename Write> std::size_t writeWhole(const std::string& path, Write&& write)
{
    const std::string partial = path + ".partial";
    std::size_t written = 0;
    try {
        std::ofstream out(partial, std::ios::out | std::ios::trunc | std::ios::binary);
        if (!out) {
            throw ui::ServiceError(path + ": cannot write the file");
        }
        out.precision(17);
        written = write(out);
        out.close();
        if (!out) {
            throw ui::ServiceError(path + ": could not write the file");
        }
        std::filesystem::rename(partial, path);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(partial, ignored);
        throw;
    }
    return written;
}

} // namespace

clinical::LegMassScale sessionLegMassScale(const clinical::SessionRecord& session)
{
    return session::recordedLegMassScale(session);
}

std::string sessionLegMassScaleNote(const clinical::SessionRecord& session)
{
    const std::optional<json::Value> parameters = json::tryParse(session.estimatorParameters);
    const json::Value* scale = parameters ? parameters->find("leg_mass_scale") : nullptr;
    if (scale != nullptr && scale->isObject()) {
        return {};
    }
    return QCoreApplication::translate("genu::gui::DatabaseSessionHistory",
        "not recorded with this session: the leg mass is the first estimated parameter "
        "as it is (offset 0, 1 per kg)")
        .toStdString();
}

DatabaseSessionHistory::DatabaseSessionHistory(
    database::ClinicDatabase& database, const SignedInActor& actor, QString clinicName)
    : database_(database), actor_(actor), clinicName_(std::move(clinicName))
{
}

std::vector<clinical::SessionRecord> DatabaseSessionHistory::sessionsOfPatient(
    const std::string& mrn)
{
    return serviceCall("listing the patient's sessions",
        [&] { return database_.sessions().list(actor_.actor(), mrn); });
}

std::vector<clinical::SessionRecord> DatabaseSessionHistory::allSessions()
{
    return serviceCall("listing sessions",
        [&] { return database_.sessions().list(actor_.actor(), std::nullopt); });
}

clinical::SessionRecord DatabaseSessionHistory::session(std::int64_t id)
{
    return serviceCall(
        "reading a session", [&] { return database_.sessions().get(actor_.actor(), id); });
}

std::vector<clinical::SessionEvent> DatabaseSessionHistory::events(std::int64_t id)
{
    return serviceCall("reading the session's events",
        [&] { return database_.sessions().events(actor_.actor(), id); });
}

std::vector<telemetry::Sample> DatabaseSessionHistory::samples(
    std::int64_t id, const clinical::TimeWindow& window)
{
    return serviceCall("reading the session's signals",
        [&] { return database_.sessions().samples(actor_.actor(), id, window); });
}

clinical::LegMassScale DatabaseSessionHistory::legMassScale(std::int64_t id)
{
    return sessionLegMassScale(session(id));
}

std::string DatabaseSessionHistory::legMassScaleNote(std::int64_t id)
{
    return sessionLegMassScaleNote(session(id));
}

void DatabaseSessionHistory::annotate(std::int64_t id, double t, const std::string& text)
{
    clinical::SessionEvent note;
    note.t = t;
    note.kind = clinical::EventKind::Annotation;
    note.code = clinical::SessionEventCode::Annotation;
    note.text = text;
    serviceCall("adding a note", [&] { database_.sessions().addEvent(actor_.actor(), id, note); });
}

ui::SessionReportData DatabaseSessionHistory::reportData(
    std::int64_t id, const clinical::TimeWindow& window)
{
    return serviceCall("preparing the report", [&] {
        const database::Actor& actor = actor_.actor();
        ui::SessionReportData data;
        data.clinicName = clinicName_;
        data.session = database_.sessions().get(actor, id);
        data.pseudonymised = !database::allows(actor.role, database::Permission::ViewIdentified);
        if (data.pseudonymised) {
            data.patient = QString::fromStdString(data.session.patient);
        } else {
            const clinical::PatientRecord p =
                database_.patients().getById(actor, data.session.patientId);
            data.patient =
                QStringLiteral("%1, %2 (%3)")
                    .arg(QString::fromStdString(p.familyName), QString::fromStdString(p.givenName),
                        QString::fromStdString(p.mrn));
        }
        for (clinical::SessionEvent& e : database_.sessions().events(actor, id)) {
            if (e.kind == clinical::EventKind::Annotation || within(window, e.t)) {
                data.events.push_back(std::move(e));
            }
        }
        data.samples = database_.sessions().samples(actor, id, window);
        data.window = window;
        data.legMassScale = sessionLegMassScale(data.session);
        data.legMassNote = QString::fromStdString(sessionLegMassScaleNote(data.session));
        data.generatedBy = QString::fromStdString(actor.name);
        return data;
    });
}

std::size_t DatabaseSessionHistory::exportSession(std::int64_t id, ui::ExportFormat format,
    const clinical::TimeWindow& window, const std::string& path)
{
    if (format == ui::ExportFormat::Pdf) {
        const ui::SessionReportData data = reportData(id, window);
        return serviceCall("writing the report", [&] {
            return static_cast<std::size_t>(
                ui::SessionReport::write(data, QString::fromStdString(path)));
        });
    }
    return serviceCall("exporting the session", [&] {
        return writeWhole(path, [&](std::ostream& out) {
            return database_.sessions().exportSession(actor_.actor(), id,
                format == ui::ExportFormat::Csv ? database::ExportFormat::Csv
                                                : database::ExportFormat::Json,
                window, out);
        });
    });
}

control::EstimateSeries DatabaseSessionHistory::reanalyse(
    std::int64_t id, const control::ReplayEstimatorSettings& settings)
{
    return serviceCall("re-analysing the session", [&] {
        const database::Actor& actor = actor_.actor();
        const clinical::SessionRecord record = database_.sessions().get(actor, id);
        const model::RobotDescription robot = model::parseRobotDescription(record.robotDescription);
        const std::vector<telemetry::Sample> recorded = database_.sessions().samples(actor, id, {});
        const session::RecordedEstimation estimation = session::recordedEstimation(record, robot);
        return control::replaySession(robot, estimation.model, estimation.leg, recorded, settings);
    });
}

} // namespace genu::gui
