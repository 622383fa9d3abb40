#include "app/gui/account_service_adapter.hpp"

#include "app/gui/service_call.hpp"
#include "database/password_hasher.hpp"

#include <QDateTime>
#include <QRegularExpression>
#include <QSaveFile>
#include <QString>

namespace genu::gui {

namespace {

ui::SignedInUser userOf(const database::Actor& actor)
{
    return {actor.userId, actor.name, actor.role};
}

// The repository names the lock's end inside its message (ISO 8601 UTC) when the account was
// already locked, and the lockout length when this attempt locked it.
std::string lockedUntil(const std::string& message)
{
    static const QRegularExpression iso(
        QStringLiteral("\\d{4}-\\d{2}-\\d{2}T\\d{2}:\\d{2}:\\d{2}(\\.\\d+)?Z"));
    const QRegularExpressionMatch match = iso.match(QString::fromStdString(message));
    if (match.hasMatch()) {
        return match.captured(0).toStdString();
    }
    return QDateTime::currentDateTimeUtc()
        .addSecs(static_cast<qint64>(database::UserRepository::kLockoutMinutes) * 60)
        .toString(Qt::ISODateWithMs)
        .toStdString();
}

QByteArray csvField(const std::string& text)
{
    QByteArray field = QByteArray::fromStdString(text);
    if (field.contains(',') || field.contains('"') || field.contains('\n') ||
        field.contains('\r')) {
        field.replace("\"", "\"\"");
        field = '"' + field + '"';
    }
    return field;
}

} // namespace

ClinicConnection::ClinicConnection(
    database::ConnectionSettings settings, database::DatabaseOptions options)
    : settings_(std::move(settings)), options_(options)
{
}

ClinicConnection::ClinicConnection(database::ClinicDatabase& database)
    : settings_(database.connection().settings()), database_(&database)
{
}

bool ClinicConnection::open()
{
    if (database_ != nullptr) {
        return true;
    }
    try {
        owned_ = std::make_unique<database::ClinicDatabase>(settings_, options_);
    } catch (const database::DatabaseError& error) {
        if (error.kind() == database::ErrorKind::Missing ||
            error.kind() == database::ErrorKind::NotInitialised) {
            return false;
        }
        throw;
    }
    database_ = owned_.get();
    return true;
}

database::ClinicDatabase& ClinicConnection::database() const
{
    if (database_ == nullptr) {
        throw ui::ServiceError("the clinic database is not open");
    }
    return *database_;
}

void ClinicConnection::initialise(const std::string& adminName, const std::string& adminPassword)
{
    owned_ = database::ClinicDatabase::initialise(settings_, adminName, adminPassword, options_);
    database_ = owned_.get();
}

AccountServiceAdapter::AccountServiceAdapter(ClinicConnection& connection, SignedInActor& actor)
    : connection_(connection), actor_(actor)
{
}

bool AccountServiceAdapter::needsFirstAdministrator()
{
    return serviceCall("opening the clinic database", [&] {
        if (!connection_.open()) {
            return true;
        }
        return !connection_.database().users().hasUsers();
    });
}

ui::SignedInUser AccountServiceAdapter::createFirstAdministrator(
    const std::string& name, const std::string& password)
{
    return serviceCall("creating the administrator", [&] {
        if (!connection_.open()) {
            connection_.initialise(name, password);
            const database::Actor actor =
                connection_.database().users().authenticate(name, password);
            actor_.signIn(actor);
            return userOf(actor);
        }
        const database::Actor actor =
            connection_.database().users().createFirstAdministrator(name, password);
        actor_.signIn(actor);
        return userOf(actor);
    });
}

ui::SignedInUser AccountServiceAdapter::signIn(const std::string& name, const std::string& password)
{
    try {
        const database::Actor actor = connection_.database().users().authenticate(name, password);
        actor_.signIn(actor);
        return userOf(actor);
    } catch (const database::DatabaseError& error) {
        if (error.kind() == database::ErrorKind::AccountLocked) {
            throw ui::SignInError(
                ui::SignInRefusal::Locked, error.what(), lockedUntil(error.what()));
        }
        if (error.kind() == database::ErrorKind::AuthenticationFailed) {
            const bool deactivated =
                std::string(error.what()).find("deactivated") != std::string::npos;
            throw ui::SignInError(
                deactivated ? ui::SignInRefusal::Deactivated : ui::SignInRefusal::WrongCredentials,
                error.what());
        }
        throw ui::ServiceError(error.field(), error.what());
    } catch (const ui::ServiceError&) {
        throw;
    } catch (const std::exception& error) {
        throw ui::ServiceError(std::string("signing in: ") + error.what());
    }
}

void AccountServiceAdapter::signOut() { actor_.signOut(); }

std::optional<ui::SignedInUser> AccountServiceAdapter::currentUser() const
{
    if (!actor_.signedIn()) {
        return std::nullopt;
    }
    return userOf(actor_.actor());
}

void AccountServiceAdapter::checkPasswordStrength(const std::string& password)
{
    serviceCall("checking the password", [&] { database::checkPasswordStrength(password); });
}

std::vector<clinical::UserRecord> AccountServiceAdapter::users()
{
    return serviceCall(
        "listing the users", [&] { return connection_.database().users().list(actor_.actor()); });
}

void AccountServiceAdapter::createUser(
    const std::string& name, clinical::Role role, const std::string& password)
{
    serviceCall("creating a user",
        [&] { connection_.database().users().createUser(actor_.actor(), name, role, password); });
}

void AccountServiceAdapter::setActive(const std::string& name, bool active)
{
    serviceCall(active ? "activating a user" : "deactivating a user",
        [&] { connection_.database().users().setActive(actor_.actor(), name, active); });
}

void AccountServiceAdapter::unlock(const std::string& name)
{
    serviceCall(
        "unlocking a user", [&] { connection_.database().users().unlock(actor_.actor(), name); });
}

void AccountServiceAdapter::resetPassword(const std::string& name, const std::string& newPassword)
{
    serviceCall("setting a password",
        [&] { connection_.database().users().changePassword(actor_.actor(), name, newPassword); });
}

std::vector<ui::AuditRecord> AccountServiceAdapter::auditTrail(
    std::int64_t from, std::int64_t limit)
{
    return serviceCall("reading the audit trail", [&] {
        std::vector<ui::AuditRecord> records;
        for (const database::AuditEntry& e :
            connection_.database().audit().entries(actor_.actor(), from, limit)) {
            records.push_back(
                {e.seq, e.at, e.userName, e.action, e.objectType, e.objectId, e.detail, e.hash});
        }
        return records;
    });
}

ui::AuditCheck AccountServiceAdapter::verifyAuditTrail()
{
    return serviceCall("verifying the audit trail", [&] {
        const database::AuditVerification v = connection_.database().audit().verify(actor_.actor());
        return ui::AuditCheck{v.intact, v.entries, v.firstBadSeq, v.problem};
    });
}

std::size_t AccountServiceAdapter::exportAuditTrail(
    const std::vector<ui::AuditRecord>& entries, const std::string& path)
{
    return serviceCall("exporting the audit trail", [&] {
        const database::Actor& actor = actor_.actor();
        database::requirePermission(
            actor, database::Permission::ViewAudit, "export the audit trail");
        database::ClinicDatabase& db = connection_.database();
        // The export is recorded in the same transaction, committed only once the file is complete.
        database::Transaction tx(db.connection(), database::TransactionKind::Write);
        db.audit().append(database::AuditSubject::of(actor), "export", "audit", "",
            std::to_string(entries.size()) + " entries to " + path);
        QSaveFile file(QString::fromStdString(path));
        if (!file.open(QIODevice::WriteOnly)) {
            throw ui::ServiceError(
                "path", "cannot write " + path + ": " + file.errorString().toStdString());
        }
        file.write("seq,at,user,action,object_type,object_id,detail,hash\n");
        for (const ui::AuditRecord& e : entries) {
            file.write(QByteArray::number(static_cast<qlonglong>(e.seq)) + ',' + csvField(e.at) +
                ',' + csvField(e.userName) + ',' + csvField(e.action) + ',' +
                csvField(e.objectType) + ',' + csvField(e.objectId) + ',' + csvField(e.detail) +
                ',' + csvField(e.hash) + '\n');
        }
        if (!file.commit()) {
            throw ui::ServiceError(
                "path", "cannot write " + path + ": " + file.errorString().toStdString());
        }
        tx.commit();
        return entries.size();
    });
}

} // namespace genu::gui
