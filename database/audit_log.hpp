#pragma once

#include "database/access_control.hpp"
#include "database/connection.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace genu::database {

// Who did something: a logged-in user, or Genu itself (no user id) for actions such as marking an
// interrupted session, or an unknown name that tried to log in.
struct AuditSubject {
    std::optional<std::int64_t> userId;
    std::string name;

    static AuditSubject of(const Actor& actor) { return {actor.userId, actor.name}; }
    static AuditSubject system() { return {std::nullopt, "genu (system)"}; }
};

struct AuditEntry {
    std::int64_t seq = 0;
    std::string at;
    std::optional<std::int64_t> userId;
    std::string userName;
    std::string
        action; // e.g. "create", "update", "view", "export", "archive", "login", "login-failed"
    std::string objectType; // e.g. "patient", "session", "user"
    std::string objectId;
    std::string detail;
    std::string previousHash;
    std::string hash;
};

struct AuditVerification {
    bool intact = true;
    std::int64_t entries = 0;
    std::optional<std::int64_t> firstBadSeq;
    std::string problem; // empty when intact
};

// The append-only, hash-chained audit trail (clinical.md). Every entry's hash is BLAKE2b-256 over
// its fields and the previous entry's hash: a changed, removed or reordered entry breaks the chain
// from there on. Triggers refuse UPDATE and DELETE; the chain catches what bypasses them.
class AuditLog {
public:
    explicit AuditLog(Connection& connection) : connection_(connection) { }

    // Appends one entry. Call inside the caller's write transaction, so that the entry commits (or
    // rolls back) with the change it records.
    void append(const AuditSubject& who, const std::string& action, const std::string& objectType,
        const std::string& objectId, const std::string& detail);

    // Administrator only. Reads from seq FROM on, at most LIMIT entries.
    std::vector<AuditEntry> entries(const Actor& actor, std::int64_t from, std::int64_t limit);
    // Administrator only; the verification is audited itself.
    AuditVerification verify(const Actor& actor);
    // The check without the permission test and without writing (db check, tests).
    AuditVerification verifyChain();

    static std::string entryHash(const AuditEntry& entry);
    static constexpr const char* kGenesisHash =
        "0000000000000000000000000000000000000000000000000000000000000000";

private:
    Connection& connection_;
};

} // namespace genu::database
