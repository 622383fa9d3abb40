#pragma once

#include "core/clinical/session_record.hpp"
#include "core/telemetry/sample.hpp"
#include "database/access_control.hpp"
#include "database/audit_log.hpp"
#include "database/connection.hpp"

#include <chrono>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace genu::database {

using clinical::SessionEvent;
using clinical::SessionRecord;
using clinical::SessionStart;
using clinical::SessionStatus;
using clinical::statusFromName;
using clinical::statusName;
using clinical::TimeWindow;

enum class ExportFormat { Csv, Json };

// Sessions: created running by a therapist, filled by the SessionRecorder, finished with a status
// and summary. Reads for therapists and (pseudonymised) researchers; every call audited.
class SessionRepository {
public:
    SessionRepository(Connection& connection, AuditLog& audit)
        : connection_(connection), audit_(audit)
    {
    }

    std::int64_t create(const Actor& actor, const SessionStart& start);
    // STATUS is completed, stopped or aborted; SUMMARY a JSON object (or empty).
    void finish(
        const Actor& actor, std::int64_t id, SessionStatus status, const std::string& summary);
    // Adds the event's t, kind, priority, code, value and text (id, user and createdAt are the
    // database's: the actor's account, now).
    void addEvent(const Actor& actor, std::int64_t id, const SessionEvent& event);

    // Newest first; PATIENT (a record number) restricts to one patient (therapists only).
    std::vector<SessionRecord> list(
        const Actor& actor, const std::optional<std::string>& patientMrn);
    SessionRecord get(const Actor& actor, std::int64_t id);
    std::vector<SessionEvent> events(const Actor& actor, std::int64_t id);
    std::vector<telemetry::Sample> samples(
        const Actor& actor, std::int64_t id, const TimeWindow& window);
    // CSV: one header line (sampleColumnNames()), one row per tick, 17 significant digits.
    // JSON: {session{...}, events[...], columns[...], samples[[...], ...]}. Streams; returns the
    // rows.
    std::size_t exportSession(const Actor& actor, std::int64_t id, ExportFormat format,
        const TimeWindow& window, std::ostream& out);

    // Sessions left 'running' by a process that died: on this host the owner process is gone, on
    // another host no heartbeat for HEARTBEATTIMEOUT. Marks them interrupted (ended at the last
    // heartbeat), audited as Genu itself; returns their ids. Data up to the crash stays as written.
    std::vector<std::int64_t> markInterrupted(std::chrono::seconds heartbeatTimeout);

private:
    std::vector<SessionRecord> select(const Actor& actor, const QString& where,
        const std::vector<std::string>& binds, std::optional<std::int64_t> id);
    void forEachChunk(std::int64_t id, const TimeWindow& window,
        const std::function<void(const telemetry::Sample&)>& visit);
    // The session's events in time order, without an audit entry (the caller writes it).
    std::vector<SessionEvent> readEvents(std::int64_t id);

    Connection& connection_;
    AuditLog& audit_;
};

} // namespace genu::database
