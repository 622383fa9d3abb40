#pragma once

#include "core/clinical/user_record.hpp"
#include "database/access_control.hpp"
#include "database/audit_log.hpp"
#include "database/connection.hpp"
#include "database/password_hasher.hpp"

#include <string>
#include <vector>

namespace genu::database {

using clinical::UserRecord;

// Accounts: the first-run administrator (no built-in default password), users with roles,
// argon2id hashes, lockout after repeated failures. Every change and every login is audited.
class UserRepository {
public:
    static constexpr int kMaxFailedLogins = 5;
    static constexpr int kLockoutMinutes = 15;

    UserRepository(Connection& connection, AuditLog& audit, const PasswordHasher& hasher)
        : connection_(connection), audit_(audit), hasher_(hasher)
    {
    }

    bool hasUsers();
    // Only while no account exists (first start); throws AlreadyInitialised otherwise.
    Actor createFirstAdministrator(const std::string& name, const std::string& password);
    // Throws AuthenticationFailed (unknown user, wrong password, inactive account) or AccountLocked
    // (kMaxFailedLogins failures in a row lock the account for kLockoutMinutes, even for the right
    // password). The same message for an unknown user and a wrong password.
    Actor authenticate(const std::string& name, const std::string& password);

    std::int64_t createUser(
        const Actor& actor, const std::string& name, Role role, const std::string& password);
    // An administrator for anyone; every user for their own account.
    void changePassword(
        const Actor& actor, const std::string& name, const std::string& newPassword);
    void setActive(const Actor& actor, const std::string& name, bool active);
    void unlock(const Actor& actor, const std::string& name);
    std::vector<UserRecord> list(const Actor& actor);

private:
    std::int64_t insert(const std::string& name, Role role, const std::string& password);
    std::int64_t idOf(const std::string& name);

    Connection& connection_;
    AuditLog& audit_;
    const PasswordHasher& hasher_;
};

void checkUserName(const std::string& name);

} // namespace genu::database
