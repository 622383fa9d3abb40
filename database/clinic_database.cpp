#include "database/clinic_database.hpp"

#include "database/migrations.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

namespace genu::database {

namespace {

// A copy of the SQLite file before its schema changes. VACUUM INTO writes it from this connection's
// own read transaction, so a writer elsewhere cannot tear it; the file is created first, owner-only
// like the database (it holds the same patient data), because VACUUM INTO needs a new or empty
// file.
std::string backupBeforeMigration(Connection& connection, int fromVersion)
{
    const std::string base =
        connection.settings().path + ".schema-" + std::to_string(fromVersion) + ".backup";
    std::string target = base;
    std::error_code error; // a name the system refuses is reported by open() below
    for (int n = 2; std::filesystem::exists(target, error); ++n) {
        target = base + "-" + std::to_string(n);
    }
    const int fd =
        ::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, S_IRUSR | S_IWUSR);
    if (fd < 0) {
        throw DatabaseError(ErrorKind::ReadOnly,
            "cannot create the backup " + target + " before migrating: " + std::strerror(errno));
    }
    ::close(fd);
    try {
        Query q(connection, QStringLiteral("VACUUM INTO ?"));
        q.bind(target).exec("backing the database up to " + target);
    } catch (const DatabaseError&) {
        std::filesystem::remove(target, error);
        throw;
    }
    return target;
}

} // namespace

ClinicDatabase::ClinicDatabase(const ConnectionSettings& settings, DatabaseOptions options)
    : ClinicDatabase(settings, options, OpenMode::Existing, Schema::Current)
{
}

ClinicDatabase::ClinicDatabase(
    const ConnectionSettings& settings, DatabaseOptions options, OpenMode mode, Schema schema)
    : connection_(std::make_unique<Connection>(settings, mode)), hasher_(options.passwordCost),
      audit_(*connection_), users_(*connection_, audit_, hasher_), patients_(*connection_, audit_),
      protocols_(*connection_, audit_), sessions_(*connection_, audit_)
{
    if (schema == Schema::Any) {
        return;
    }
    const int version = schemaVersion(*connection_);
    const int latest = latestSchemaVersion();
    const std::string where = settings.describe();
    if (version == 0) {
        throw DatabaseError(ErrorKind::NotInitialised,
            "database " + where + " has no Genu schema (create it with `genu-cli db init`)");
    }
    if (version < latest) {
        throw DatabaseError(ErrorKind::SchemaOutdated,
            "database " + where + " has schema version " + std::to_string(version) +
                "; this Genu needs " + std::to_string(latest) +
                " (an administrator runs `genu-cli db migrate`)");
    }
    if (version > latest) {
        throw DatabaseError(ErrorKind::SchemaTooNew,
            "database " + where + " has schema version " + std::to_string(version) +
                ", newer than this Genu (" + std::to_string(latest) + "); use a newer Genu");
    }
    interruptedOnOpen_ = sessions_.markInterrupted(options.heartbeatTimeout);
}

std::unique_ptr<ClinicDatabase> ClinicDatabase::initialise(const ConnectionSettings& settings,
    const std::string& adminName, const std::string& adminPassword, DatabaseOptions options)
{
    // Checked before anything is created, so that a refused name or password leaves no file behind.
    checkUserName(adminName);
    checkPasswordStrength(adminPassword);
    {
        std::unique_ptr<ClinicDatabase> db(
            new ClinicDatabase(settings, options, OpenMode::Create, Schema::Any));
        if (schemaVersion(db->connection()) > 0) {
            throw DatabaseError(ErrorKind::AlreadyInitialised,
                "database " + settings.describe() +
                    " already has the Genu schema (use `genu-cli db migrate` to upgrade it)");
        }
        database::migrate(db->connection(), latestSchemaVersion());
        db->users().createFirstAdministrator(adminName, adminPassword);
        db->protocols().installTemplates();
    }
    return std::make_unique<ClinicDatabase>(settings, options);
}

MigrationReport ClinicDatabase::migrate(const ConnectionSettings& settings, const std::string& user,
    const std::string& password, DatabaseOptions options)
{
    ClinicDatabase db(settings, options, OpenMode::Existing, Schema::Any);
    MigrationReport report;
    report.from = schemaVersion(db.connection());
    if (report.from == 0) {
        throw DatabaseError(ErrorKind::NotInitialised,
            "database " + settings.describe() +
                " has no Genu schema (create it with `genu-cli db init`)");
    }
    const Actor actor = db.users().authenticate(user, password);
    requirePermission(actor, Permission::MaintainDatabase, "migrate the database");
    if (settings.driver == Driver::Sqlite && report.from < latestSchemaVersion()) {
        report.backup = backupBeforeMigration(db.connection(), report.from);
    }
    report.applied = database::migrate(db.connection(), latestSchemaVersion());
    report.to = schemaVersion(db.connection());
    report.templateVersionsAdded = db.protocols().installTemplates();
    Transaction tx(db.connection(), TransactionKind::Write);
    db.audit().append(AuditSubject::of(actor), "migrate", "database", settings.describe(),
        "schema " + std::to_string(report.from) + " -> " + std::to_string(report.to));
    tx.commit();
    return report;
}

CheckReport ClinicDatabase::check(const Actor& actor)
{
    requirePermission(actor, Permission::MaintainDatabase, "check the database");
    CheckReport r;
    r.schemaVersion = schemaVersion(*connection_);
    r.latestSchemaVersion = latestSchemaVersion();
    if (connection_->driver() == Driver::Sqlite) {
        Query q(*connection_, QStringLiteral("PRAGMA integrity_check"));
        q.exec("checking integrity");
        std::string problems;
        while (q.next()) {
            const std::string line = q.text(0);
            if (line != "ok") {
                problems += (problems.empty() ? "" : "; ") + line;
            }
        }
        r.integrity = problems.empty() ? "ok" : problems;
    } else {
        // The server keeps its own consistency (WAL, checksums when enabled); reading every table
        // proves access.
        r.integrity = "ok";
    }
    r.audit = audit_.verifyChain();
    r.interruptedNow = interruptedOnOpen_;
    const auto count = [this](const char* sql) {
        Query q(*connection_, QString::fromUtf8(sql));
        q.exec("counting");
        q.next();
        return q.integer(0);
    };
    r.users = count("SELECT count(*) FROM users");
    r.patients = count("SELECT count(*) FROM patients");
    r.sessions = count("SELECT count(*) FROM sessions");
    r.runningSessions = count("SELECT count(*) FROM sessions WHERE status = 'running'");
    r.interruptedSessions = count("SELECT count(*) FROM sessions WHERE status = 'interrupted'");
    Transaction tx(*connection_, TransactionKind::Write);
    audit_.append(AuditSubject::of(actor), "check", "database", connection_->settings().describe(),
        "integrity " + r.integrity + ", audit " + (r.audit.intact ? "intact" : r.audit.problem));
    tx.commit();
    return r;
}

} // namespace genu::database
