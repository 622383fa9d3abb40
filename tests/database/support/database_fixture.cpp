#include "tests/database/support/database_fixture.hpp"

#include "tests/database/support/postgres_server.hpp"

namespace genu::test {

void DatabaseTest::SetUp()
{
    if (GetParam() == database::Driver::Sqlite) {
        settings_.driver = database::Driver::Sqlite;
        settings_.path = dir_.file("clinic.db");
        return;
    }
    try {
        settings_ = PostgresServer::instance().createDatabase();
    } catch (const std::exception& e) {
        GTEST_FAIL() << "the PostgreSQL test server is not available: " << e.what();
    }
}

database::DatabaseOptions DatabaseTest::options() const
{
    database::DatabaseOptions o;
    o.passwordCost = database::PasswordCost::Minimum;
    return o;
}

std::unique_ptr<database::ClinicDatabase> DatabaseTest::initialise()
{
    auto db = database::ClinicDatabase::initialise(settings_, "admin", kAdminPassword, options());
    const database::Actor admin = db->users().authenticate("admin", kAdminPassword);
    db->users().createUser(admin, "therapist", database::Role::Therapist, kTherapistPassword);
    db->users().createUser(admin, "researcher", database::Role::Researcher, kResearcherPassword);
    return db;
}

database::Actor DatabaseTest::login(
    database::ClinicDatabase& db, const std::string& name, const std::string& password)
{
    return db.users().authenticate(name, password);
}

database::PatientRecord DatabaseTest::examplePatient(const std::string& mrn) const
{
    database::PatientRecord p;
    p.mrn = mrn;
    p.givenName = "Ana";
    p.familyName = "García";
    p.birthDate = "1980-02-29";
    p.sex = "f";
    p.affectedSide = "left";
    p.diagnosis = "ACL rupture, 2025";
    p.diagnosisCategory = "acl-deficient";
    p.bodyMassKg = 64.5;
    p.heightM = 1.68;
    p.tibiaLengthM = 0.41;
    p.footLengthM = 0.25;
    p.notes = "";
    p.consent = true;
    return p;
}

} // namespace genu::test
