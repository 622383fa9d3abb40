#include "database/protocol_repository.hpp"

#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"
#include "database/embedded_resources.hpp"
#include "database/text_field.hpp"

#include <cmath>
#include <string_view>

namespace genu::database {

namespace {

const QString kSelect =
    QStringLiteral("SELECT v.id, p.name, v.version, p.origin, v.exercise, v.mode, v.estimator, "
                   "v.parameters, v.created_at "
                   "FROM protocol_versions v JOIN protocols p ON p.id = v.protocol_id ");

ProtocolVersion readVersion(const Query& q)
{
    ProtocolVersion v;
    v.id = q.integer(0);
    v.name = q.text(1);
    v.version = static_cast<int>(q.integer(2));
    v.origin = q.text(3) == "template" ? ProtocolOrigin::Template : ProtocolOrigin::Clinic;
    v.exercise = q.text(4);
    v.mode = q.text(5);
    v.estimator = q.text(6);
    v.parameters = q.text(7);
    v.createdAt = q.text(8);
    return v;
}

// A number too large for a double (Genu's writers never write one; Qt's parser, which read these
// texts before, rejected it).
const json::Value* firstNonFinite(const json::Value& v)
{
    if (v.isNumber()) {
        return std::isfinite(v.asNumber()) ? nullptr : &v;
    }
    if (v.isArray()) {
        for (const json::Value& element : v.asArray()) {
            if (const json::Value* found = firstNonFinite(element)) {
                return found;
            }
        }
    } else if (v.isObject()) {
        for (const json::Value::Member& m : v.asObject()) {
            if (const json::Value* found = firstNonFinite(m.second)) {
                return found;
            }
        }
    }
    return nullptr;
}

std::string where(int line, int column)
{
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The JSON object in TEXT, or a validation error of FIELD that says where the text goes wrong.
json::Value parseObject(const std::string& field, const std::string& text)
{
    json::Value v;
    try {
        v = json::parse(text);
    } catch (const json::ParseError& e) {
        throw validationError(field,
            "is not a JSON object (" + where(e.line(), e.column()) + ": " + e.problem() + ")");
    }
    if (!v.isObject()) {
        throw validationError(field, "is not a JSON object");
    }
    if (const json::Value* bad = firstNonFinite(v)) {
        throw validationError(field,
            "is not a JSON object (" + where(bad->line(), bad->column()) +
                ": the number is out of range)");
    }
    return v;
}

// Canonical compact JSON (sorted keys, json::canonicalText), so that an unchanged template
// compares equal.
std::string canonicalObject(const std::string& field, const std::string& text)
{
    return json::canonicalText(parseObject(field, text));
}

std::string stringMember(const json::Value& object, std::string_view key)
{
    const json::Value* v = object.find(key);
    return v != nullptr && v->isString() ? v->asString() : std::string();
}

} // namespace

void validateProtocol(const ProtocolVersion& p)
{
    checkTextField("name", p.name, kMaxNameBytes, Presence::Required);
    static const char* kExercises[] = {"flexion-extension", "flexion-extension-rotations",
        "tibial-rotation", "ankle-rotation", "lachman", "pivot-shift"};
    bool known = false;
    for (const char* e : kExercises) {
        known = known || p.exercise == e;
    }
    if (!known) {
        throw validationError("exercise",
            "'" + (isValidUtf8(p.exercise) ? p.exercise : std::string("?")) +
                "' is not a known exercise");
    }
    if (p.mode != "passive" && p.mode != "active") {
        throw validationError("mode", "must be passive or active");
    }
    if (p.estimator != "auto" && p.estimator != "wls" && p.estimator != "rls") {
        throw validationError("estimator", "must be auto, wls or rls");
    }
    checkTextField("parameters", p.parameters, kMaxFreeTextBytes, Presence::Required);
    canonicalObject("parameters", p.parameters);
}

ProtocolVersion parseProtocolTemplate(const std::string& json)
{
    const json::Value o = parseObject("template", json);
    ProtocolVersion p;
    p.origin = ProtocolOrigin::Template;
    p.name = stringMember(o, "name");
    p.exercise = stringMember(o, "exercise");
    p.mode = stringMember(o, "mode");
    p.estimator = stringMember(o, "estimator");
    const json::Value* parameters = o.find("parameters");
    p.parameters = json::canonicalText(parameters != nullptr && parameters->isObject()
            ? *parameters
            : json::Value(json::Value::Object{}));
    validateProtocol(p);
    return p;
}

std::int64_t ProtocolRepository::addVersion(std::int64_t protocolId, int version,
    const ProtocolVersion& p, std::optional<std::int64_t> createdBy)
{
    Query q(connection_,
        QStringLiteral(
            "INSERT INTO protocol_versions (protocol_id, version, exercise, mode, estimator, "
            "parameters, created_by, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"));
    return q.bind(protocolId)
        .bind(version)
        .bind(p.exercise)
        .bind(p.mode)
        .bind(p.estimator)
        .bind(canonicalObject("parameters", p.parameters))
        .bind(createdBy)
        .bind(utcNow())
        .execReturningId("adding a protocol version");
}

int ProtocolRepository::installTemplates()
{
    int added = 0;
    Transaction tx(connection_, TransactionKind::Write);
    for (const EmbeddedResource& r : protocolResources()) {
        const ProtocolVersion t = parseProtocolTemplate(std::string(r.text));
        std::optional<std::int64_t> protocolId;
        int version = 0;
        std::string parameters;
        std::string exercise;
        std::string mode;
        std::string estimator;
        {
            Query q(connection_,
                QStringLiteral(
                    "SELECT p.id, p.origin, v.version, v.parameters, v.exercise, v.mode, "
                    "v.estimator "
                    "FROM protocols p LEFT JOIN protocol_versions v ON v.protocol_id = p.id "
                    "WHERE p.name = ? ORDER BY v.version DESC LIMIT 1"));
            q.bind(t.name).exec("looking up a protocol template");
            if (q.next()) {
                if (q.text(1) != "template") {
                    throw DatabaseError(ErrorKind::Query,
                        "a clinic protocol is named like the template '" + t.name + "'");
                }
                protocolId = q.integer(0);
                version = static_cast<int>(q.integer(2));
                parameters = q.text(3);
                exercise = q.text(4);
                mode = q.text(5);
                estimator = q.text(6);
            }
        }
        if (protocolId && parameters == t.parameters && exercise == t.exercise && mode == t.mode &&
            estimator == t.estimator) {
            continue;
        }
        if (!protocolId) {
            Query insert(connection_,
                QStringLiteral("INSERT INTO protocols (name, origin, created_at) VALUES (?, "
                               "'template', ?) RETURNING id"));
            protocolId =
                insert.bind(t.name).bind(utcNow()).execReturningId("adding a protocol template");
        }
        const std::int64_t id = addVersion(*protocolId, version + 1, t, std::nullopt);
        audit_.append(AuditSubject::system(), "create", "protocol", std::to_string(id),
            "template '" + t.name + "' version " + std::to_string(version + 1));
        ++added;
    }
    tx.commit();
    return added;
}

std::vector<ProtocolVersion> ProtocolRepository::list(const Actor& actor)
{
    requirePermission(actor, Permission::ViewPseudonymised, "list protocols");
    std::vector<ProtocolVersion> out;
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query q(connection_,
            kSelect +
                QStringLiteral("WHERE v.version = (SELECT max(w.version) FROM protocol_versions w "
                               "WHERE w.protocol_id = p.id) ORDER BY p.name"));
        q.exec("listing protocols");
        while (q.next()) {
            out.push_back(readVersion(q));
        }
    }
    audit_.append(AuditSubject::of(actor), "view", "protocol", "",
        "list: " + std::to_string(out.size()) + " protocols");
    tx.commit();
    return out;
}

std::vector<ProtocolVersion> ProtocolRepository::versions(
    const Actor& actor, const std::string& name)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view protocols");
    std::vector<ProtocolVersion> out;
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query q(connection_, kSelect + QStringLiteral("WHERE p.name = ? ORDER BY v.version"));
        q.bind(name).exec("reading protocol versions");
        while (q.next()) {
            out.push_back(readVersion(q));
        }
    }
    if (out.empty()) {
        throw DatabaseError(ErrorKind::NotFound, "no protocol named '" + name + "'");
    }
    audit_.append(AuditSubject::of(actor), "view", "protocol", name,
        std::to_string(out.size()) + " versions");
    tx.commit();
    return out;
}

ProtocolVersion ProtocolRepository::latest(const Actor& actor, const std::string& name)
{
    return versions(actor, name).back();
}

ProtocolVersion ProtocolRepository::byId(const Actor& actor, std::int64_t versionId)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view protocols");
    ProtocolVersion v;
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query q(connection_, kSelect + QStringLiteral("WHERE v.id = ?"));
        q.bind(versionId).exec("reading a protocol version");
        if (!q.next()) {
            throw DatabaseError(
                ErrorKind::NotFound, "no protocol version with id " + std::to_string(versionId));
        }
        v = readVersion(q);
    }
    audit_.append(AuditSubject::of(actor), "view", "protocol", std::to_string(versionId), v.name);
    tx.commit();
    return v;
}

ProtocolVersion ProtocolRepository::save(const Actor& actor, const ProtocolVersion& protocol)
{
    requirePermission(actor, Permission::EditClinical, "save protocols");
    validateProtocol(protocol);
    Transaction tx(connection_, TransactionKind::Write);
    std::optional<std::int64_t> protocolId;
    int version = 0;
    {
        Query q(connection_,
            QStringLiteral("SELECT p.id, p.origin, coalesce(max(v.version), 0) FROM protocols p "
                           "LEFT JOIN protocol_versions v ON v.protocol_id = p.id WHERE p.name = ? "
                           "GROUP BY p.id, p.origin"));
        q.bind(protocol.name).exec("looking up a protocol");
        if (q.next()) {
            if (q.text(1) == "template") {
                throw validationError("name",
                    "'" + protocol.name +
                        "' is a shipped template; save your changes under a new name");
            }
            protocolId = q.integer(0);
            version = static_cast<int>(q.integer(2));
        }
    }
    if (!protocolId) {
        Query insert(connection_,
            QStringLiteral("INSERT INTO protocols (name, origin, created_at) VALUES (?, 'clinic', "
                           "?) RETURNING id"));
        protocolId = insert.bind(protocol.name).bind(utcNow()).execReturningId("adding a protocol");
    }
    ProtocolVersion saved = protocol;
    saved.origin = ProtocolOrigin::Clinic;
    saved.version = version + 1;
    saved.parameters = canonicalObject("parameters", protocol.parameters);
    saved.id = addVersion(*protocolId, saved.version, saved, actor.userId);
    audit_.append(AuditSubject::of(actor), "create", "protocol", std::to_string(saved.id),
        "'" + saved.name + "' version " + std::to_string(saved.version));
    tx.commit();
    return saved;
}

} // namespace genu::database
