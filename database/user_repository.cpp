#include "database/user_repository.hpp"

#include "database/qt_text.hpp"
#include "database/text_field.hpp"

#include <QDateTime>

#include <cctype>

namespace genu::database {

namespace {

std::string utcInMinutes(int minutes)
{
    return toStd(
        QDateTime::currentDateTimeUtc().addSecs(60LL * minutes).toString(Qt::ISODateWithMs));
}

} // namespace

void checkUserName(const std::string& name)
{
    checkTextField("user", name, 64, Presence::Required);
    for (const char c : name) {
        const auto b = static_cast<unsigned char>(c);
        if (!(std::isalnum(b) || c == '.' || c == '_' || c == '-' || c == '@')) {
            throw validationError(
                "user", "may contain only letters, digits and . _ - @ (got '" + name + "')");
        }
    }
}

bool UserRepository::hasUsers()
{
    Query q(connection_, QStringLiteral("SELECT count(*) FROM users"));
    q.exec("counting users");
    q.next();
    return q.integer(0) > 0;
}

std::int64_t UserRepository::insert(const std::string& name, Role role, const std::string& password)
{
    checkUserName(name);
    checkPasswordStrength(password);
    Query existing(connection_, QStringLiteral("SELECT count(*) FROM users WHERE name = ?"));
    existing.bind(name).exec("looking up a user");
    existing.next();
    if (existing.integer(0) > 0) {
        throw validationError("user", "an account named '" + name + "' already exists");
    }
    existing.finish();
    const std::string now = utcNow();
    Query q(connection_,
        QStringLiteral("INSERT INTO users (name, role, password_hash, created_at, updated_at) "
                       "VALUES (?, ?, ?, ?, ?) RETURNING id"));
    return q.bind(name)
        .bind(roleName(role))
        .bind(hasher_.hash(password))
        .bind(now)
        .bind(now)
        .execReturningId("creating a user");
}

std::int64_t UserRepository::idOf(const std::string& name)
{
    Query q(connection_, QStringLiteral("SELECT id FROM users WHERE name = ?"));
    q.bind(name).exec("looking up a user");
    if (!q.next()) {
        throw DatabaseError(ErrorKind::NotFound, "no user named '" + name + "'");
    }
    return q.integer(0);
}

Actor UserRepository::createFirstAdministrator(const std::string& name, const std::string& password)
{
    Transaction tx(connection_, TransactionKind::Write);
    if (hasUsers()) {
        throw DatabaseError(ErrorKind::AlreadyInitialised,
            "the database already has accounts; an administrator creates more");
    }
    const std::int64_t id = insert(name, Role::Administrator, password);
    const Actor admin{id, name, Role::Administrator};
    audit_.append(AuditSubject::of(admin), "create", "user", name, "first administrator");
    tx.commit();
    return admin;
}

Actor UserRepository::authenticate(const std::string& name, const std::string& password)
{
    const std::string refused =
        "login refused for user '" + name + "': unknown user or wrong password";
    Transaction tx(connection_, TransactionKind::Write);
    Query q(connection_,
        QStringLiteral("SELECT id, role, password_hash, failed_logins, locked_until, active FROM "
                       "users WHERE name = ?"));
    q.bind(name).exec("looking up a user");
    if (!q.next()) {
        q.finish();
        audit_.append({std::nullopt, name}, "login-failed", "user", name, "unknown user");
        tx.commit();
        throw DatabaseError(ErrorKind::AuthenticationFailed, refused);
    }
    const std::int64_t id = q.integer(0);
    const std::optional<Role> role = roleFromName(q.text(1));
    const std::string hash = q.text(2);
    const int failed = static_cast<int>(q.integer(3));
    const std::string lockedUntil = q.isNull(4) ? std::string() : q.text(4);
    const bool active = q.integer(5) != 0;
    q.finish();
    const std::string now = utcNow();
    if (!lockedUntil.empty() && lockedUntil > now) {
        audit_.append(
            {id, name}, "login-refused", "user", name, "account locked until " + lockedUntil);
        tx.commit();
        throw DatabaseError(ErrorKind::AccountLocked,
            "account '" + name + "' is locked after " + std::to_string(kMaxFailedLogins) +
                " failed logins, until " + lockedUntil + " (or an administrator unlocks it)");
    }
    if (!active || !role) {
        audit_.append({id, name}, "login-failed", "user", name, "inactive account");
        tx.commit();
        throw DatabaseError(ErrorKind::AuthenticationFailed,
            "login refused for user '" + name + "': the account is deactivated");
    }
    if (!hasher_.verify(hash, password)) {
        const int count = failed + 1;
        const bool lock = count >= kMaxFailedLogins;
        Query update(connection_,
            QStringLiteral("UPDATE users SET failed_logins = ?, locked_until = ? WHERE id = ?"));
        update.bind(lock ? 0 : count);
        if (lock) {
            update.bind(utcInMinutes(kLockoutMinutes));
        } else {
            update.bindNull();
        }
        update.bind(id).exec("counting a failed login");
        audit_.append({id, name}, lock ? "lock" : "login-failed", "user", name,
            lock ? "locked after " + std::to_string(count) + " failed logins" : "wrong password");
        tx.commit();
        throw DatabaseError(lock ? ErrorKind::AccountLocked : ErrorKind::AuthenticationFailed,
            lock ? "account '" + name + "' is now locked for " + std::to_string(kLockoutMinutes) +
                    " minutes after " + std::to_string(count) + " failed logins"
                 : refused);
    }
    Query reset(connection_,
        QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = NULL WHERE id = ?"));
    reset.bind(id).exec("recording a login");
    const Actor actor{id, name, *role};
    audit_.append(AuditSubject::of(actor), "login", "user", name, roleName(*role));
    tx.commit();
    return actor;
}

std::int64_t UserRepository::createUser(
    const Actor& actor, const std::string& name, Role role, const std::string& password)
{
    requirePermission(actor, Permission::ManageAccounts, "create accounts");
    Transaction tx(connection_, TransactionKind::Write);
    const std::int64_t id = insert(name, role, password);
    audit_.append(AuditSubject::of(actor), "create", "user", name, roleName(role));
    tx.commit();
    return id;
}

void UserRepository::changePassword(
    const Actor& actor, const std::string& name, const std::string& newPassword)
{
    if (actor.name != name) {
        requirePermission(actor, Permission::ManageAccounts, "change another user's password");
    }
    checkPasswordStrength(newPassword);
    Transaction tx(connection_, TransactionKind::Write);
    const std::int64_t id = idOf(name);
    Query q(connection_,
        QStringLiteral("UPDATE users SET password_hash = ?, updated_at = ? WHERE id = ?"));
    q.bind(hasher_.hash(newPassword)).bind(utcNow()).bind(id).exec("changing a password");
    audit_.append(AuditSubject::of(actor), "update", "user", name, "password changed");
    tx.commit();
}

void UserRepository::setActive(const Actor& actor, const std::string& name, bool active)
{
    requirePermission(actor, Permission::ManageAccounts, "activate or deactivate accounts");
    if (actor.name == name && !active) {
        throw validationError("user", "an administrator cannot deactivate their own account");
    }
    Transaction tx(connection_, TransactionKind::Write);
    const std::int64_t id = idOf(name);
    Query q(
        connection_, QStringLiteral("UPDATE users SET active = ?, updated_at = ? WHERE id = ?"));
    q.bind(active ? 1 : 0).bind(utcNow()).bind(id).exec("changing an account");
    audit_.append(AuditSubject::of(actor), active ? "activate" : "deactivate", "user", name, "");
    tx.commit();
}

void UserRepository::unlock(const Actor& actor, const std::string& name)
{
    requirePermission(actor, Permission::ManageAccounts, "unlock accounts");
    Transaction tx(connection_, TransactionKind::Write);
    const std::int64_t id = idOf(name);
    Query q(connection_,
        QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = NULL, updated_at = ? "
                       "WHERE id = ?"));
    q.bind(utcNow()).bind(id).exec("unlocking an account");
    audit_.append(AuditSubject::of(actor), "unlock", "user", name, "");
    tx.commit();
}

std::vector<UserRecord> UserRepository::list(const Actor& actor)
{
    requirePermission(actor, Permission::ManageAccounts, "list accounts");
    std::vector<UserRecord> out;
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query q(connection_,
            QStringLiteral("SELECT id, name, role, active, failed_logins, locked_until, created_at "
                           "FROM users ORDER BY name"));
        q.exec("listing users");
        while (q.next()) {
            UserRecord u;
            u.id = q.integer(0);
            u.name = q.text(1);
            u.role = roleFromName(q.text(2)).value_or(Role::Researcher);
            u.active = q.integer(3) != 0;
            u.failedLogins = static_cast<int>(q.integer(4));
            u.lockedUntil = q.isNull(5) ? std::string() : q.text(5);
            u.createdAt = q.text(6);
            out.push_back(u);
        }
    }
    audit_.append(
        AuditSubject::of(actor), "view", "user", "", std::to_string(out.size()) + " accounts");
    tx.commit();
    return out;
}

} // namespace genu::database
