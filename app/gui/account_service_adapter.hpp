#pragma once

#include "app/gui/signed_in_actor.hpp"
#include "database/clinic_database.hpp"
#include "ui/services/account_service.hpp"

#include <memory>

namespace genu::gui {

// The clinic database the GUI works on. On a first start it does not exist yet (or has no Genu
// schema): it is created when the first administrator is, so that no database ever exists without
// an administrator and nothing is written before the clinic chose the name and the password.
class ClinicConnection {
public:
    ClinicConnection(database::ConnectionSettings settings, database::DatabaseOptions options);
    // Over a database someone else opened and owns (tests, the demo clinic).
    explicit ClinicConnection(database::ClinicDatabase& database);

    // Opens the database when it exists with the current schema. Returns false when it is missing
    // or has no schema (first run); throws DatabaseError for anything else (damaged, locked,
    // outdated).
    bool open();
    bool isOpen() const noexcept { return database_ != nullptr; }
    // Throws ServiceError when the database is not open.
    database::ClinicDatabase& database() const;
    const database::ConnectionSettings& settings() const noexcept { return settings_; }

    // First run: creates the schema, the templates and the administrator.
    void initialise(const std::string& adminName, const std::string& adminPassword);

private:
    database::ConnectionSettings settings_;
    database::DatabaseOptions options_;
    std::unique_ptr<database::ClinicDatabase> owned_;
    database::ClinicDatabase* database_ = nullptr;
};

// ui::AccountService over the user repository and the audit log. Signing in sets the actor every
// other adapter uses; signing out clears it.
class AccountServiceAdapter : public ui::AccountService {
public:
    AccountServiceAdapter(ClinicConnection& connection, SignedInActor& actor);

    bool needsFirstAdministrator() override;
    ui::SignedInUser createFirstAdministrator(
        const std::string& name, const std::string& password) override;
    ui::SignedInUser signIn(const std::string& name, const std::string& password) override;
    void signOut() override;
    std::optional<ui::SignedInUser> currentUser() const override;
    void checkPasswordStrength(const std::string& password) override;

    std::vector<clinical::UserRecord> users() override;
    void createUser(
        const std::string& name, clinical::Role role, const std::string& password) override;
    void setActive(const std::string& name, bool active) override;
    void unlock(const std::string& name) override;
    void resetPassword(const std::string& name, const std::string& newPassword) override;

    std::vector<ui::AuditRecord> auditTrail(std::int64_t from, std::int64_t limit) override;
    ui::AuditCheck verifyAuditTrail() override;
    std::size_t exportAuditTrail(
        const std::vector<ui::AuditRecord>& entries, const std::string& path) override;

private:
    ClinicConnection& connection_;
    SignedInActor& actor_;
};

} // namespace genu::gui
