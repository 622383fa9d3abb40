#pragma once

#include "database/audit_log.hpp"
#include "database/connection.hpp"
#include "database/password_hasher.hpp"
#include "database/patient_repository.hpp"
#include "database/protocol_repository.hpp"
#include "database/session_repository.hpp"
#include "database/user_repository.hpp"

#include <chrono>
#include <memory>
#include <vector>

namespace genu::database {

struct DatabaseOptions {
    PasswordCost passwordCost = PasswordCost::Interactive;
    // A 'running' session of another workstation without a heartbeat for this long is interrupted.
    std::chrono::seconds heartbeatTimeout{60};
};

struct CheckReport {
    std::string integrity; // "ok", or what the engine found
    int schemaVersion = 0;
    int latestSchemaVersion = 0;
    AuditVerification audit;
    std::vector<std::int64_t> interruptedNow; // marked interrupted by this open
    std::int64_t interruptedSessions = 0;     // all sessions with status interrupted
    std::int64_t runningSessions = 0;
    std::int64_t users = 0;
    std::int64_t patients = 0;
    std::int64_t sessions = 0;
};

struct MigrationReport {
    int from = 0;
    int to = 0;
    std::vector<int> applied;
    int templateVersionsAdded = 0;
    std::string
        backup; // SQLite: the copy made before the first migration; empty when none was needed
};

// The clinic database of one process (the GUI's or one CLI command's): one connection and the
// repositories over it. Opening requires the current schema, and marks sessions left running by a
// dead process interrupted (clinical.md, cli.md `session list`).
class ClinicDatabase {
public:
    explicit ClinicDatabase(const ConnectionSettings& settings, DatabaseOptions options = {});

    // First run: creates the schema, installs the protocol templates and creates the administrator.
    // Refuses (AlreadyInitialised) a database that already has the Genu schema.
    static std::unique_ptr<ClinicDatabase> initialise(const ConnectionSettings& settings,
        const std::string& adminName, const std::string& adminPassword,
        DatabaseOptions options = {});
    // Upgrades an older schema: an administrator of the database logs in first (audited). A SQLite
    // file is first copied, consistently and owner-only, to <file>.schema-<from>.backup (-2, -3,
    // ... when taken); no migration runs unless the copy succeeded. A server is backed up by its
    // own tools.
    static MigrationReport migrate(const ConnectionSettings& settings, const std::string& user,
        const std::string& password, DatabaseOptions options = {});

    Connection& connection() noexcept { return *connection_; }
    AuditLog& audit() noexcept { return audit_; }
    UserRepository& users() noexcept { return users_; }
    PatientRepository& patients() noexcept { return patients_; }
    ProtocolRepository& protocols() noexcept { return protocols_; }
    SessionRepository& sessions() noexcept { return sessions_; }
    const std::vector<std::int64_t>& interruptedOnOpen() const noexcept
    {
        return interruptedOnOpen_;
    }

    // Administrator: engine integrity check, schema version, audit chain, sessions (audited).
    CheckReport check(const Actor& actor);

private:
    enum class Schema { Current, Any };
    ClinicDatabase(
        const ConnectionSettings& settings, DatabaseOptions options, OpenMode mode, Schema schema);

    std::unique_ptr<Connection> connection_;
    PasswordHasher hasher_;
    AuditLog audit_;
    UserRepository users_;
    PatientRepository patients_;
    ProtocolRepository protocols_;
    SessionRepository sessions_;
    std::vector<std::int64_t> interruptedOnOpen_;
};

} // namespace genu::database
