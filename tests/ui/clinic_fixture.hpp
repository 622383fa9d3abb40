#pragma once

// A clinic for the UI tests: a temporary SQLite database initialised with an administrator and a
// therapist (argon2id at its minimum cost, so that many sign-ins stay fast), and the GUI's
// signed-in actor signed in as the therapist. Pages and adapters under test take db() and actor()
// exactly as app/gui/application.cpp hands them over.

#include "app/gui/signed_in_actor.hpp"
#include "database/clinic_database.hpp"
#include "tests/support/temporary_directory.hpp"

#include <memory>
#include <string>

namespace genu::test {

class ClinicFixture {
public:
    static constexpr const char* kAdministratorName = "admin";
    static constexpr const char* kAdministratorPassword = "admin-password-1";
    static constexpr const char* kTherapistName = "therapist";
    static constexpr const char* kTherapistPassword = "therapist-password-1";

    ClinicFixture()
        : directory_("genu-ui-test-"), databasePath_(directory_.file("clinic.sqlite")),
          db_(database::ClinicDatabase::initialise(
              database::ConnectionSettings::fromUrl(databasePath_), kAdministratorName,
              kAdministratorPassword, options()))
    {
        administrator_ = db_->users().authenticate(kAdministratorName, kAdministratorPassword);
        db_->users().createUser(
            administrator_, kTherapistName, clinical::Role::Therapist, kTherapistPassword);
        therapist_ = db_->users().authenticate(kTherapistName, kTherapistPassword);
        actor_.signIn(therapist_);
    }

    static database::DatabaseOptions options()
    {
        database::DatabaseOptions o;
        o.passwordCost = database::PasswordCost::Minimum;
        return o;
    }

    database::ClinicDatabase& db() noexcept { return *db_; }
    gui::SignedInActor& actor() noexcept { return actor_; }
    const database::Actor& administrator() const noexcept { return administrator_; }
    const database::Actor& therapist() const noexcept { return therapist_; }
    const std::string& databasePath() const noexcept { return databasePath_; }
    const TemporaryDirectory& directory() const noexcept { return directory_; }

    void signInAsAdministrator() { actor_.signIn(administrator_); }
    void signInAsTherapist() { actor_.signIn(therapist_); }

    // A further account (e.g. a researcher), created by the administrator; returns it signed in.
    database::Actor addUser(const std::string& name, clinical::Role role,
        const std::string& password = "user-password-1")
    {
        db_->users().createUser(administrator_, name, role, password);
        return db_->users().authenticate(name, password);
    }

private:
    TemporaryDirectory directory_;
    std::string databasePath_;
    std::unique_ptr<database::ClinicDatabase> db_;
    gui::SignedInActor actor_;
    database::Actor administrator_;
    database::Actor therapist_;
};

} // namespace genu::test
