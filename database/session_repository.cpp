#include "database/session_repository.hpp"

#include "core/json/json_value.hpp"
#include "database/json_text.hpp"
#include "database/patient_repository.hpp"
#include "database/process_identity.hpp"
#include "database/qt_text.hpp"
#include "database/sample_codec.hpp"
#include "database/text_field.hpp"

#include <QDateTime>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace genu::database {

namespace {

void checkJsonObject(const std::string& field, const std::string& text, Presence presence)
{
    checkTextField(field, text, kMaxFreeTextBytes * 16, presence);
    if (text.empty()) {
        return;
    }
    const std::optional<json::Value> v = json::tryParse(text);
    if (!v || !v->isObject()) {
        throw validationError(field, "is not a JSON object");
    }
}

// 17 significant digits: a double survives the round trip through text.
void putNumber(std::ostream& out, double v)
{
    if (!std::isfinite(v)) {
        out << "nan";
        return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << buf;
}

void putJsonNumber(std::ostream& out, double v)
{
    if (!std::isfinite(v)) {
        out << "null";
        return;
    }
    putNumber(out, v);
}

void putRow(std::ostream& out, const telemetry::Sample& s, char separator,
    void (*number)(std::ostream&, double))
{
    double channels[kRealChannels];
    realChannels(s, channels);
    out << s.tick;
    for (const double v : channels) {
        out << separator;
        number(out, v);
    }
    out << separator << s.estimatedCount << separator << s.stage << separator << s.flags;
}

} // namespace

std::int64_t SessionRepository::create(const Actor& actor, const SessionStart& start)
{
    requirePermission(actor, Permission::EditClinical, "start sessions");
    if (start.side != "left" && start.side != "right") {
        throw validationError("side", "must be left or right");
    }
    if (!std::isfinite(start.rateHz) || start.rateHz <= 0.0 || start.rateHz > 10000.0) {
        throw validationError("rate_hz", "must be in (0, 10000] Hz");
    }
    checkTextField(
        "robot_description", start.robotDescription, kMaxFreeTextBytes * 16, Presence::Required);
    checkTextField("software_version", start.softwareVersion, kMaxNameBytes, Presence::Required);
    checkTextField("estimator", start.estimator, kMaxNameBytes, Presence::Required);
    checkJsonObject("estimator_parameters", start.estimatorParameters, Presence::Required);
    checkJsonObject("gains", start.gains, Presence::Required);
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query p(connection_, QStringLiteral("SELECT archived FROM patients WHERE id = ?"));
        p.bind(start.patientId).exec("looking up the patient");
        if (!p.next()) {
            throw validationError(
                "patient", "no patient with id " + std::to_string(start.patientId));
        }
        if (p.integer(0) != 0) {
            throw validationError("patient", "the patient is archived");
        }
        Query v(connection_, QStringLiteral("SELECT count(*) FROM protocol_versions WHERE id = ?"));
        v.bind(start.protocolVersionId).exec("looking up the protocol version");
        v.next();
        if (v.integer(0) == 0) {
            throw validationError("protocol",
                "no protocol version with id " + std::to_string(start.protocolVersionId));
        }
    }
    const ProcessIdentity owner = ProcessIdentity::current();
    const std::string now = utcNow();
    Query q(connection_,
        QStringLiteral(
            "INSERT INTO sessions (patient_id, protocol_version_id, therapist_id, side, status, "
            "started_at, "
            "rate_hz, robot_description, software_version, estimator, estimator_parameters, gains, "
            "owner_host, owner_process, heartbeat_at) "
            "VALUES (?, ?, ?, ?, 'running', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"));
    q.bind(start.patientId)
        .bind(start.protocolVersionId)
        .bind(actor.userId)
        .bind(start.side)
        .bind(now)
        .bind(start.rateHz)
        .bind(start.robotDescription)
        .bind(start.softwareVersion)
        .bind(start.estimator)
        .bind(start.estimatorParameters)
        .bind(start.gains)
        .bind(owner.host)
        .bind(owner.process)
        .bind(now);
    const std::int64_t id = q.execReturningId("creating a session");
    audit_.append(AuditSubject::of(actor), "create", "session", std::to_string(id),
        "patient " + std::to_string(start.patientId) + ", protocol version " +
            std::to_string(start.protocolVersionId));
    tx.commit();
    return id;
}

void SessionRepository::finish(
    const Actor& actor, std::int64_t id, SessionStatus status, const std::string& summary)
{
    requirePermission(actor, Permission::EditClinical, "finish sessions");
    if (status == SessionStatus::Running || status == SessionStatus::Interrupted) {
        throw validationError("status", "a session finishes completed, stopped or aborted");
    }
    checkJsonObject("summary", summary, Presence::Optional);
    Transaction tx(connection_, TransactionKind::Write);
    Query q(connection_,
        QStringLiteral("UPDATE sessions SET status = ?, ended_at = ?, summary = ? WHERE id = ? AND "
                       "status = 'running'"));
    q.bind(statusName(status)).bind(utcNow());
    if (summary.empty()) {
        q.bindNull();
    } else {
        q.bind(summary);
    }
    q.bind(id).exec("finishing a session");
    if (q.rowsAffected() != 1) {
        throw DatabaseError(
            ErrorKind::NotFound, "no running session with id " + std::to_string(id));
    }
    audit_.append(
        AuditSubject::of(actor), "finish", "session", std::to_string(id), statusName(status));
    tx.commit();
}

void SessionRepository::addEvent(const Actor& actor, std::int64_t id, const SessionEvent& event)
{
    requirePermission(actor, Permission::EditClinical, "annotate sessions");
    if (!std::isfinite(event.t) || event.t < 0.0) {
        throw validationError("t", "must be a time >= 0 s");
    }
    checkTextField("text", event.text, kMaxFreeTextBytes, Presence::Required);
    Transaction tx(connection_, TransactionKind::Write);
    Query q(connection_,
        QStringLiteral("INSERT INTO session_events (session_id, t, kind, priority, code, value, "
                       "text, user_id, "
                       "created_at) SELECT id, ?, ?, ?, ?, ?, ?, ?, ? FROM sessions WHERE id = ? "
                       "RETURNING id"));
    q.bind(event.t)
        .bind(std::string(clinical::eventKindName(event.kind)))
        .bind(std::string(clinical::alarmPriorityName(event.priority)))
        .bind(std::string(clinical::sessionEventCodeName(event.code)))
        .bind(static_cast<std::int64_t>(event.value))
        .bind(event.text)
        .bind(actor.userId)
        .bind(utcNow())
        .bind(id)
        .exec("adding a session event");
    if (!q.next()) {
        throw DatabaseError(ErrorKind::NotFound, "no session with id " + std::to_string(id));
    }
    const std::int64_t eventId = q.integer(0);
    q.finish();
    audit_.append(AuditSubject::of(actor), "create", "session-event", std::to_string(eventId),
        "session " + std::to_string(id) + ", " + clinical::eventKindName(event.kind));
    tx.commit();
}

std::vector<SessionRecord> SessionRepository::select(const Actor& actor, const QString& where,
    const std::vector<std::string>& binds, std::optional<std::int64_t> id)
{
    const bool identified = allows(actor.role, Permission::ViewIdentified);
    const bool details = id.has_value();
    QString sql = QStringLiteral("SELECT s.id, s.patient_id, pa.mrn, pr.name, v.version, "
                                 "s.protocol_version_id, u.name, s.side, s.status, s.started_at, "
                                 "s.ended_at, s.rate_hz, %1, s.software_version, s.estimator, %2, "
                                 "%3, s.summary, s.sample_count, s.last_t "
                                 "FROM sessions s JOIN patients pa ON pa.id = s.patient_id "
                                 "JOIN protocol_versions v ON v.id = s.protocol_version_id JOIN "
                                 "protocols pr ON pr.id = v.protocol_id "
                                 "JOIN users u ON u.id = s.therapist_id ")
                      .arg(details ? QStringLiteral("s.robot_description") : QStringLiteral("''"),
                          details ? QStringLiteral("s.estimator_parameters") : QStringLiteral("''"),
                          details ? QStringLiteral("s.gains") : QStringLiteral("''")) +
        where;
    Query q(connection_, sql);
    for (const std::string& b : binds) {
        q.bind(b);
    }
    if (id) {
        q.bind(*id);
    }
    q.exec("reading sessions");
    std::vector<SessionRecord> out;
    while (q.next()) {
        SessionRecord r;
        r.id = q.integer(0);
        r.patientId = q.integer(1);
        r.patient = identified ? q.text(2) : PatientRepository::pseudonym(r.patientId);
        r.protocol = q.text(3);
        r.protocolVersion = static_cast<int>(q.integer(4));
        r.protocolVersionId = q.integer(5);
        r.therapist = q.text(6);
        r.side = q.text(7);
        r.status = statusFromName(q.text(8)).value_or(SessionStatus::Interrupted);
        r.startedAt = q.text(9);
        r.endedAt = q.isNull(10) ? std::string() : q.text(10);
        r.rateHz = q.real(11);
        r.robotDescription = q.text(12);
        r.softwareVersion = q.text(13);
        r.estimator = q.text(14);
        r.estimatorParameters = q.text(15);
        r.gains = q.text(16);
        r.summary = q.isNull(17) ? std::string() : q.text(17);
        r.samples = q.integer(18);
        r.lastT = q.optionalReal(19);
        r.legMassKg = jsonNumber(r.summary, "leg_mass_kg");
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<SessionRecord> SessionRepository::list(
    const Actor& actor, const std::optional<std::string>& patientMrn)
{
    requirePermission(actor, Permission::ViewPseudonymised, "list sessions");
    if (patientMrn) {
        requirePermission(actor, Permission::ViewIdentified, "list sessions by record number");
    }
    Transaction tx(connection_, TransactionKind::Write);
    std::vector<SessionRecord> out;
    if (patientMrn) {
        out =
            select(actor, QStringLiteral("WHERE pa.mrn = ? ORDER BY s.started_at DESC, s.id DESC"),
                {*patientMrn}, std::nullopt);
    } else {
        out = select(
            actor, QStringLiteral("ORDER BY s.started_at DESC, s.id DESC"), {}, std::nullopt);
    }
    audit_.append(AuditSubject::of(actor), "view", "session", "",
        "list: " + std::to_string(out.size()) + " sessions" +
            (patientMrn ? " of patient " + *patientMrn : std::string()));
    tx.commit();
    return out;
}

SessionRecord SessionRepository::get(const Actor& actor, std::int64_t id)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view sessions");
    Transaction tx(connection_, TransactionKind::Write);
    std::vector<SessionRecord> found = select(actor, QStringLiteral("WHERE s.id = ?"), {}, id);
    if (found.empty()) {
        throw DatabaseError(ErrorKind::NotFound, "no session with id " + std::to_string(id));
    }
    audit_.append(AuditSubject::of(actor), "view", "session", std::to_string(id), "");
    tx.commit();
    return found.front();
}

std::vector<SessionEvent> SessionRepository::readEvents(std::int64_t id)
{
    std::vector<SessionEvent> out;
    Query q(connection_,
        QStringLiteral("SELECT e.id, e.t, e.kind, e.priority, e.code, e.value, e.text, u.name, "
                       "e.created_at FROM session_events e LEFT JOIN users u ON u.id = e.user_id "
                       "WHERE e.session_id = ? ORDER BY e.t, e.id"));
    q.bind(id).exec("reading session events");
    while (q.next()) {
        SessionEvent e;
        e.id = q.integer(0);
        e.t = q.real(1);
        const std::string kind = q.text(2);
        const std::string priority = q.text(3);
        const std::optional<clinical::EventKind> k = clinical::eventKindFromName(kind);
        const std::optional<clinical::AlarmPriority> p = clinical::alarmPriorityFromName(priority);
        if (!k || !p) {
            // The schema's CHECK constraints allow neither: the file was changed behind Genu.
            throw DatabaseError(ErrorKind::Corrupt,
                "session event " + std::to_string(e.id) + " has kind '" + kind +
                    "' and priority '" + priority + "', which no Genu writes");
        }
        e.kind = *k;
        e.priority = *p;
        // A code this build does not know (a newer Genu's) reads as unspecified, kind and text
        // kept.
        e.code = clinical::sessionEventCodeFromName(q.text(4)).value_or(
            clinical::SessionEventCode::Unspecified);
        e.value = q.integer(5);
        e.text = q.text(6);
        e.user = q.isNull(7) ? std::string() : q.text(7);
        e.createdAt = q.text(8);
        out.push_back(std::move(e));
    }
    return out;
}

std::vector<SessionEvent> SessionRepository::events(const Actor& actor, std::int64_t id)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view session events");
    std::vector<SessionEvent> out;
    Transaction tx(connection_, TransactionKind::Write);
    out = readEvents(id);
    audit_.append(AuditSubject::of(actor), "view", "session-event", std::to_string(id),
        std::to_string(out.size()) + " events");
    tx.commit();
    return out;
}

void SessionRepository::forEachChunk(std::int64_t id, const TimeWindow& window,
    const std::function<void(const telemetry::Sample&)>& visit)
{
    Query q(connection_,
        QStringLiteral(
            "SELECT sample_count, encoding, data FROM sample_chunks WHERE session_id = ? "
            "AND t_end >= ? AND t_start <= ? ORDER BY first_tick"));
    const double from = window.from.value_or(-HUGE_VAL);
    const double to = window.to.value_or(HUGE_VAL);
    // Finite bounds in SQL: an infinity does not survive PostgreSQL's text protocol as a number.
    q.bind(id)
        .bind(std::isfinite(from) ? from : -1e300)
        .bind(std::isfinite(to) ? to : 1e300)
        .exec("reading samples");
    while (q.next()) {
        for (const telemetry::Sample& s : decodeSamples(q.blob(2), static_cast<int>(q.integer(1)),
                 static_cast<std::size_t>(q.integer(0)))) {
            if (s.t >= from && s.t <= to) {
                visit(s);
            }
        }
    }
}

std::vector<telemetry::Sample> SessionRepository::samples(
    const Actor& actor, std::int64_t id, const TimeWindow& window)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view session signals");
    std::vector<telemetry::Sample> out;
    Transaction tx(connection_, TransactionKind::Write);
    forEachChunk(id, window, [&out](const telemetry::Sample& s) { out.push_back(s); });
    audit_.append(AuditSubject::of(actor), "view", "session-samples", std::to_string(id),
        std::to_string(out.size()) + " samples");
    tx.commit();
    return out;
}

std::size_t SessionRepository::exportSession(const Actor& actor, std::int64_t id,
    ExportFormat format, const TimeWindow& window, std::ostream& out)
{
    requirePermission(actor, Permission::ViewPseudonymised, "export sessions");
    Transaction tx(connection_, TransactionKind::Write);
    std::vector<SessionRecord> found = select(actor, QStringLiteral("WHERE s.id = ?"), {}, id);
    if (found.empty()) {
        throw DatabaseError(ErrorKind::NotFound, "no session with id " + std::to_string(id));
    }
    const SessionRecord& r = found.front();
    const std::vector<std::string>& columns = sampleColumnNames();
    std::size_t rows = 0;
    if (format == ExportFormat::Csv) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            out << (c ? "," : "") << columns[c];
        }
        out << '\n';
        forEachChunk(id, window, [&](const telemetry::Sample& s) {
            putRow(out, s, ',', putNumber);
            out << '\n';
            ++rows;
        });
    } else {
        const std::vector<SessionEvent> events = readEvents(id);
        json::JsonWriter head;
        head.beginObject();
        head.key("id").value(static_cast<long long>(r.id));
        head.key("patient").value(r.patient);
        head.key("protocol").value(r.protocol);
        head.key("protocol_version").value(r.protocolVersion);
        head.key("therapist").value(r.therapist);
        head.key("side").value(r.side);
        head.key("status").value(statusName(r.status));
        head.key("started_at").value(r.startedAt);
        head.key("ended_at");
        if (r.endedAt.empty()) {
            head.null();
        } else {
            head.value(r.endedAt);
        }
        head.key("rate_hz").value(r.rateHz);
        head.key("software_version").value(r.softwareVersion);
        head.key("estimator").value(r.estimator);
        head.key("estimator_parameters");
        writeJsonText(head, r.estimatorParameters);
        head.key("gains");
        writeJsonText(head, r.gains);
        head.key("robot_description");
        writeJsonText(head, r.robotDescription);
        head.key("summary");
        writeJsonText(head, r.summary);
        head.endObject();
        json::JsonWriter ev;
        ev.beginArray();
        for (const SessionEvent& e : events) {
            writeSessionEvent(ev, e);
        }
        ev.endArray();
        json::JsonWriter cols;
        cols.beginArray();
        for (const std::string& c : columns) {
            cols.value(c);
        }
        cols.endArray();
        out << "{\"session\":" << head.str() << ",\"events\":" << ev.str()
            << ",\"columns\":" << cols.str() << ",\"samples\":[";
        forEachChunk(id, window, [&](const telemetry::Sample& s) {
            out << (rows ? ",[" : "[");
            putRow(out, s, ',', putJsonNumber);
            out << ']';
            ++rows;
        });
        out << "]}\n";
    }
    audit_.append(AuditSubject::of(actor), "export", "session", std::to_string(id),
        std::string(format == ExportFormat::Csv ? "csv" : "json") + ", " + std::to_string(rows) +
            " samples");
    tx.commit();
    return rows;
}

std::vector<std::int64_t> SessionRepository::markInterrupted(std::chrono::seconds heartbeatTimeout)
{
    const ProcessIdentity self = ProcessIdentity::current();
    const std::string stale = toStd(QDateTime::currentDateTimeUtc()
                                        .addSecs(-heartbeatTimeout.count())
                                        .toString(Qt::ISODateWithMs));
    std::vector<std::int64_t> dead;
    {
        Query q(connection_,
            QStringLiteral("SELECT id, owner_host, owner_process, heartbeat_at FROM sessions WHERE "
                           "status = 'running'"));
        q.exec("looking for interrupted sessions");
        while (q.next()) {
            const bool sameHost = q.text(1) == self.host;
            const bool gone = sameHost ? !processAlive(q.text(2)) : q.text(3) < stale;
            if (gone) {
                dead.push_back(q.integer(0));
            }
        }
    }
    if (dead.empty()) {
        return dead;
    }
    Transaction tx(connection_, TransactionKind::Write);
    std::vector<std::int64_t> marked;
    for (const std::int64_t id : dead) {
        Query u(connection_,
            QStringLiteral("UPDATE sessions SET status = 'interrupted', ended_at = heartbeat_at "
                           "WHERE id = ? AND status = 'running'"));
        u.bind(id).exec("marking a session interrupted");
        if (u.rowsAffected() == 1) {
            audit_.append(AuditSubject::system(), "interrupt", "session", std::to_string(id),
                "its recording process is gone");
            marked.push_back(id);
        }
    }
    tx.commit();
    return marked;
}

} // namespace genu::database
