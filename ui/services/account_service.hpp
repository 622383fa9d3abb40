#pragma once

// Accounts and the audit trail as the GUI sees them (clinical.md "Accounts and access"): the first
// administrator, signing in and out, the auto-lock's password check, the administrator's user
// management and audit trail. The app implements it over the user repository and the audit log;
// the repositories check the roles and audit every call, as for genu-cli.

#include "core/clinical/role.hpp"
#include "core/clinical/user_record.hpp"
#include "ui/services/service_error.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace genu::ui {

struct SignedInUser {
    std::int64_t id = 0;
    std::string name;
    clinical::Role role = clinical::Role::Researcher;
};

// Why a sign-in was refused, so that the login dialog says it in the user's language.
enum class SignInRefusal {
    WrongCredentials, // unknown user or wrong password (the same answer for both)
    Locked,           // too many failed logins; lockedUntilUtc says until when
    Deactivated,      // the administrator deactivated the account
};

class SignInError : public ServiceError {
public:
    SignInError(SignInRefusal refusal, const std::string& message, std::string lockedUntilUtc = {})
        : ServiceError("password", message), refusal_(refusal),
          lockedUntilUtc_(std::move(lockedUntilUtc))
    {
    }
    SignInRefusal refusal() const noexcept { return refusal_; }
    // ISO 8601 UTC ("2026-12-14T03:10:00.000Z"); empty when not locked.
    const std::string& lockedUntilUtc() const noexcept { return lockedUntilUtc_; }

private:
    SignInRefusal refusal_;
    std::string lockedUntilUtc_;
};

struct AuditRecord {
    std::int64_t seq = 0;
    std::string at; // ISO 8601 UTC
    std::string userName;
    std::string action;     // create, update, view, export, archive, login, login-failed, ...
    std::string objectType; // patient, session, user, ...
    std::string objectId;
    std::string detail;
    std::string hash;
};

struct AuditCheck {
    bool intact = true;
    std::int64_t entries = 0;
    std::optional<std::int64_t> firstBadSeq;
    std::string problem; // empty when intact
};

class AccountService {
public:
    virtual ~AccountService() = default;

    // True until the first administrator exists (the first-run dialog).
    virtual bool needsFirstAdministrator() = 0;
    // Creates the first administrator and signs in as them. ServiceError("name"/"password") when
    // refused.
    virtual SignedInUser createFirstAdministrator(
        const std::string& name, const std::string& password) = 0;
    // Throws SignInError when refused; on success that user is the signed-in actor of every
    // service.
    virtual SignedInUser signIn(const std::string& name, const std::string& password) = 0;
    virtual void signOut() = 0;
    virtual std::optional<SignedInUser> currentUser() const = 0;
    // The password rules (length, valid text); ServiceError("password") naming the rule broken.
    virtual void checkPasswordStrength(const std::string& password) = 0;

    // Administrator.
    virtual std::vector<clinical::UserRecord> users() = 0;
    virtual void createUser(
        const std::string& name, clinical::Role role, const std::string& password) = 0;
    virtual void setActive(const std::string& name, bool active) = 0;
    virtual void unlock(const std::string& name) = 0;
    virtual void resetPassword(const std::string& name, const std::string& newPassword) = 0;

    // Administrator: the audit trail, oldest first, from seq FROM on, at most LIMIT entries.
    virtual std::vector<AuditRecord> auditTrail(std::int64_t from, std::int64_t limit) = 0;
    // Walks the hash chain (the verification is audited itself).
    virtual AuditCheck verifyAuditTrail() = 0;
    // Writes ENTRIES as CSV to PATH whole or not at all (audited as an export); returns the rows.
    virtual std::size_t exportAuditTrail(
        const std::vector<AuditRecord>& entries, const std::string& path) = 0;
};

} // namespace genu::ui
