// genu-cli session list | session show | session export (cli.md "clinic data"). `session run`
// needs the real-time worker and comes with it. The PDF report is the GUI's (ui/reports, through
// the session history adapter), rendered offscreen.
#include "app/cli/clinic_access.hpp"
#include "app/cli/command.hpp"
#include "app/cli/output_file.hpp"
#ifdef GENU_CLI_HAS_REPORTS
#include "app/common/clinic_settings.hpp"
#include "app/gui/session_history_adapter.hpp"

#include <QGuiApplication>
#include <QSettings>
#endif

#include "core/json/json_writer.hpp"
#include "database/json_text.hpp"

#include <cstdio>
#include <iostream>

namespace genu::cli {

namespace {

std::int64_t sessionId(const Arguments& args)
{
    const long id = args.integer("id", 0);
    if (id <= 0) {
        throw badInput("--id: a session id (a positive integer) is required");
    }
    return id;
}

void optionalNumber(json::JsonWriter& w, const char* key, const std::optional<double>& v)
{
    w.key(key);
    if (v) {
        w.value(*v);
    } else {
        w.null();
    }
}

void optionalText(json::JsonWriter& w, const char* key, const std::string& v)
{
    w.key(key);
    if (v.empty()) {
        w.null();
    } else {
        w.value(v);
    }
}

void listFields(json::JsonWriter& w, const database::SessionRecord& s)
{
    w.key("id").value(static_cast<long long>(s.id));
    w.key("patient").value(s.patient);
    w.key("protocol").value(s.protocol);
    w.key("protocol_version").value(s.protocolVersion);
    w.key("status").value(database::statusName(s.status));
    w.key("started_at").value(s.startedAt);
    optionalText(w, "ended_at", s.endedAt);
    w.key("samples").value(static_cast<long long>(s.samples));
    w.key("estimator").value(s.estimator);
    optionalNumber(w, "leg_mass_kg", s.legMassKg);
}

int runList(const Arguments& args)
{
    return withClinicErrors([&] {
        ClinicLogin login = openClinic(args);
        const auto sessions = login.db->sessions().list(login.actor, args.value("patient"));
        if (args.flag("json")) {
            json::JsonWriter w;
            w.beginArray();
            for (const database::SessionRecord& s : sessions) {
                w.beginObject();
                listFields(w, s);
                w.endObject();
            }
            w.endArray();
            std::cout << w.str() << "\n";
            return 0;
        }
        std::printf("%-6s %-16s %-36s %-11s %-24s %8s %s\n", "id", "patient", "protocol", "status",
            "started_at", "samples", "leg_mass_kg");
        for (const database::SessionRecord& s : sessions) {
            std::printf("%-6lld %-16s %-36s %-11s %-24s %8lld %s\n", static_cast<long long>(s.id),
                s.patient.c_str(), s.protocol.c_str(), database::statusName(s.status).c_str(),
                s.startedAt.c_str(), static_cast<long long>(s.samples),
                s.legMassKg ? std::to_string(*s.legMassKg).c_str() : "-");
        }
        return 0;
    });
}

int runShow(const Arguments& args)
{
    return withClinicErrors([&] {
        const std::int64_t id = sessionId(args);
        ClinicLogin login = openClinic(args);
        const database::SessionRecord s = login.db->sessions().get(login.actor, id);
        const auto events = login.db->sessions().events(login.actor, id);
        json::JsonWriter w;
        w.beginObject();
        listFields(w, s);
        w.key("therapist").value(s.therapist);
        w.key("side").value(s.side);
        w.key("rate_hz").value(s.rateHz);
        optionalNumber(w, "duration_s", s.lastT);
        w.key("software_version").value(s.softwareVersion);
        w.key("estimator_parameters");
        database::writeJsonText(w, s.estimatorParameters);
        w.key("gains");
        database::writeJsonText(w, s.gains);
        w.key("summary");
        database::writeJsonText(w, s.summary);
        w.key("events").beginArray();
        for (const database::SessionEvent& e : events) {
            database::writeSessionEvent(w, e);
        }
        w.endArray();
        w.endObject();
        if (args.flag("json")) {
            std::cout << w.str() << "\n";
            return 0;
        }
        std::printf("session %lld: %s, patient %s, protocol %s v%d, %s\n",
            static_cast<long long>(s.id), database::statusName(s.status).c_str(), s.patient.c_str(),
            s.protocol.c_str(), s.protocolVersion, s.side.c_str());
        std::printf("  started %s, ended %s, %lld samples at %g Hz, estimator %s, therapist %s\n",
            s.startedAt.c_str(), s.endedAt.empty() ? "-" : s.endedAt.c_str(),
            static_cast<long long>(s.samples), s.rateHz, s.estimator.c_str(), s.therapist.c_str());
        std::printf("  summary: %s\n", s.summary.empty() ? "-" : s.summary.c_str());
        for (const database::SessionEvent& e : events) {
            std::printf("  %10.3f s  %-10s %-6s %s\n", e.t, clinical::eventKindName(e.kind),
                clinical::alarmPriorityName(e.priority), e.text.c_str());
        }
        return 0;
    });
}

#ifdef GENU_CLI_HAS_REPORTS
// The report needs fonts, hence a QGuiApplication: the offscreen platform unless the caller chose
// one.
int exportPdf(ClinicLogin& login, std::int64_t id, const database::TimeWindow& window,
    const std::string& output)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    int argc = 1;
    char name[] = "genu-cli";
    char* argv[] = {name, nullptr};
    const QGuiApplication application(argc, argv);
    // Fail on a missing session before anything is written.
    login.db->sessions().get(login.actor, id);
    gui::SignedInActor actor;
    actor.signIn(login.actor);
    const QSettings settings(
        QString::fromLatin1(app::kOrganizationName), QString::fromLatin1(app::kApplicationName));
    gui::DatabaseSessionHistory history(
        *login.db, actor, settings.value(QString::fromLatin1(ui::kClinicNameSetting)).toString());
    std::size_t pages = 0;
    try {
        pages = history.exportSession(id, ui::ExportFormat::Pdf, window, output);
    } catch (const ui::ServiceError& e) {
        throw badInput(e.what());
    }
    std::cerr << "genu-cli session export: report of session " << id << " (" << pages
              << " pages) written to " << output << "\n";
    return 0;
}
#endif

int runExport(const Arguments& args)
{
    return withClinicErrors([&] {
        const std::int64_t id = sessionId(args);
        const std::string format = args.choice("format", {"csv", "json", "pdf"}, "");
        if (format.empty()) {
            throw badInput("missing option --format (csv, json or pdf)");
        }
        const std::string output = args.required("output");
        database::TimeWindow window{args.number("from"), args.number("to")};
        if (window.from && window.to && *window.from > *window.to) {
            throw badInput("--from must not be after --to");
        }
        ClinicLogin login = openClinic(args);
        if (format == "pdf") {
#ifdef GENU_CLI_HAS_REPORTS
            return exportPdf(login, id, window, output);
#else
            throw badInput("--format pdf: this genu-cli was built without the GUI libraries that "
                           "render reports");
#endif
        }
        OutputFile file(output);
        const std::size_t rows = login.db->sessions().exportSession(login.actor, id,
            format == "csv" ? database::ExportFormat::Csv : database::ExportFormat::Json, window,
            file.stream());
        file.commit();
        std::cerr << "genu-cli session export: " << rows << " samples of session " << id
                  << " written to " << output << "\n";
        return 0;
    });
}

} // namespace

Command sessionListCommand()
{
    return {{"session list", "list sessions, newest first",
                clinicOptions({{"patient", "MRN", "only this patient's sessions (therapist)"},
                    {"json", "",
                        "JSON: [{id, patient, protocol, status, started_at, ended_at, samples, "
                        "estimator, leg_mass_kg}]"}})},
        runList};
}

Command sessionShowCommand()
{
    return {{"session show", "one session: what it ran with, its summary metrics and events",
                clinicOptions({{"id", "N", "the session"}, {"json", "", "JSON output"}})},
        runShow};
}

Command sessionExportCommand()
{
    return {{"session export",
                "export a session's signals (one row per tick) and events, or its PDF report",
                clinicOptions({{"id", "N", "the session"},
                    {"format", "csv|json|pdf",
                        "CSV: header + one row per tick; JSON: session, events, columns, samples; "
                        "PDF: the A4 session report"},
                    {"output", "FILE", "the output file (not left behind on failure)"},
                    {"from", "S", "start of the time window (s)"},
                    {"to", "S", "end of the time window (s)"}})},
        runExport};
}

} // namespace genu::cli
