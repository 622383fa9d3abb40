#pragma once

#include "database/clinic_database.hpp"
#include "tests/support/temporary_directory.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

namespace genu::test {

inline constexpr const char* kAdminPassword = "admin-password-1";
inline constexpr const char* kTherapistPassword = "therapist-password-1";
inline constexpr const char* kResearcherPassword = "researcher-password-1";

// Each test gets a fresh database on the driver it is instantiated for: a new SQLite file in a
// temporary directory, or a new database on the test PostgreSQL server (which, if it cannot be
// started, makes the test fail with the reason).
class DatabaseTest : public ::testing::TestWithParam<database::Driver> {
protected:
    void SetUp() override;

    // Initialises the database with admin/kAdminPassword and accounts therapist and researcher.
    std::unique_ptr<database::ClinicDatabase> initialise();
    database::DatabaseOptions options() const;
    database::Actor login(
        database::ClinicDatabase& db, const std::string& name, const std::string& password);
    database::PatientRecord examplePatient(const std::string& mrn) const;

    TemporaryDirectory dir_{"genu-db-test-"};
    database::ConnectionSettings settings_;
};

// Instantiates a DatabaseTest-derived suite once per driver: Sqlite/SUITE.* and Postgresql/SUITE.*.
#define GENU_DATABASE_TEST_SUITE(Suite)                                                            \
    INSTANTIATE_TEST_SUITE_P(Sqlite, Suite, ::testing::Values(::genu::database::Driver::Sqlite));  \
    INSTANTIATE_TEST_SUITE_P(                                                                      \
        Postgresql, Suite, ::testing::Values(::genu::database::Driver::Postgresql))

} // namespace genu::test
