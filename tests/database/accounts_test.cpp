#include "database/clinic_database.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

namespace genu::database {
namespace {

class AccountsTest : public test::DatabaseTest { };

std::optional<ErrorKind> errorOf(const std::function<void()>& action)
{
    try {
        action();
        return std::nullopt;
    } catch (const DatabaseError& e) {
        return e.kind();
    }
}

TEST_P(AccountsTest, FirstAdministratorIsCreatedOnceWithAnArgon2idHash)
{
    auto db = initialise();
    Query q(db->connection(),
        QStringLiteral("SELECT password_hash, role FROM users WHERE name = 'admin'"));
    q.exec("test");
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.text(0).rfind("$argon2id$", 0), 0u) << q.text(0);
    EXPECT_EQ(q.text(1), "administrator");
    EXPECT_EQ(q.text(0).find(test::kAdminPassword), std::string::npos);
    q.finish();
    EXPECT_EQ(
        errorOf([&] { db->users().createFirstAdministrator("second", test::kAdminPassword); }),
        ErrorKind::AlreadyInitialised);
}

TEST_P(AccountsTest, InitialiseRefusesWeakPasswordsAndBadNamesBeforeCreatingAnything)
{
    EXPECT_EQ(errorOf([&] { ClinicDatabase::initialise(settings_, "admin", "short", options()); }),
        ErrorKind::Validation);
    EXPECT_EQ(errorOf([&] {
        ClinicDatabase::initialise(settings_, "bad name'; --", test::kAdminPassword, options());
    }),
        ErrorKind::Validation);
    if (GetParam() == Driver::Sqlite) {
        EXPECT_FALSE(std::filesystem::exists(settings_.path));
    }
}

TEST_P(AccountsTest, LoginFailsAlikeForUnknownUsersAndWrongPasswordsAndIsAudited)
{
    auto db = initialise();
    std::string unknown;
    std::string wrong;
    try {
        db->users().authenticate("nobody", "whatever-password");
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::AuthenticationFailed);
        unknown = e.what();
    }
    try {
        db->users().authenticate("therapist", "wrong-password-1");
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::AuthenticationFailed);
        wrong = e.what();
    }
    EXPECT_NE(unknown.find("unknown user or wrong password"), std::string::npos) << unknown;
    EXPECT_NE(wrong.find("unknown user or wrong password"), std::string::npos) << wrong;
    const Actor admin = login(*db, "admin", test::kAdminPassword);
    int failures = 0;
    for (const AuditEntry& e : db->audit().entries(admin, 1, 1000)) {
        failures += e.action == "login-failed" ? 1 : 0;
    }
    EXPECT_EQ(failures, 2);
}

TEST_P(AccountsTest, RepeatedFailuresLockTheAccountEvenForTheRightPasswordUntilUnlocked)
{
    auto db = initialise();
    for (int i = 1; i < UserRepository::kMaxFailedLogins; ++i) {
        EXPECT_EQ(errorOf([&] { db->users().authenticate("therapist", "wrong-password-1"); }),
            ErrorKind::AuthenticationFailed);
    }
    EXPECT_EQ(errorOf([&] { db->users().authenticate("therapist", "wrong-password-1"); }),
        ErrorKind::AccountLocked);
    EXPECT_EQ(errorOf([&] { db->users().authenticate("therapist", test::kTherapistPassword); }),
        ErrorKind::AccountLocked);
    const Actor admin = login(*db, "admin", test::kAdminPassword);
    const Actor therapistBefore{0, "therapist", Role::Therapist};
    EXPECT_EQ(errorOf([&] { db->users().unlock(therapistBefore, "therapist"); }),
        ErrorKind::PermissionDenied);
    db->users().unlock(admin, "therapist");
    EXPECT_EQ(login(*db, "therapist", test::kTherapistPassword).role, Role::Therapist);
}

TEST_P(AccountsTest, SuccessfulLoginResetsTheFailureCount)
{
    auto db = initialise();
    for (int round = 0; round < 3; ++round) {
        for (int i = 1; i < UserRepository::kMaxFailedLogins; ++i) {
            EXPECT_EQ(errorOf([&] { db->users().authenticate("therapist", "wrong-password-1"); }),
                ErrorKind::AuthenticationFailed);
        }
        EXPECT_NO_THROW(login(*db, "therapist", test::kTherapistPassword));
    }
}

TEST_P(AccountsTest, RolesAreEnforcedInTheRepositories)
{
    auto db = initialise();
    const Actor admin = login(*db, "admin", test::kAdminPassword);
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    const Actor researcher = login(*db, "researcher", test::kResearcherPassword);
    // Accounts: administrator only.
    EXPECT_EQ(errorOf([&] {
        db->users().createUser(therapist, "x1", Role::Therapist, "password-long-1");
    }),
        ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] {
        db->users().createUser(researcher, "x2", Role::Administrator, "password-long-1");
    }),
        ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->users().list(therapist); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->audit().entries(therapist, 1, 10); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->audit().verify(researcher); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->check(therapist); }), ErrorKind::PermissionDenied);
    // Clinical data: therapists write; researchers read pseudonymised; administrators neither.
    const std::int64_t id = db->patients().add(therapist, examplePatient("MRN-1"));
    EXPECT_EQ(errorOf([&] { db->patients().add(admin, examplePatient("MRN-2")); }),
        ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->patients().add(researcher, examplePatient("MRN-3")); }),
        ErrorKind::PermissionDenied);
    EXPECT_EQ(
        errorOf([&] { db->patients().archive(researcher, "MRN-1"); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->patients().search(admin, {}); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(
        errorOf([&] { db->patients().get(researcher, "MRN-1"); }), ErrorKind::PermissionDenied);
    const PatientRecord seen = db->patients().getById(researcher, id);
    EXPECT_EQ(seen.mrn, PatientRepository::pseudonym(id));
    EXPECT_TRUE(seen.givenName.empty());
    EXPECT_TRUE(seen.familyName.empty());
    EXPECT_EQ(seen.birthDate, "1980");
    ProtocolVersion custom = db->protocols().latest(therapist, "Tibial rotation");
    custom.name = "Clinic tibial rotation";
    EXPECT_EQ(
        errorOf([&] { db->protocols().save(researcher, custom); }), ErrorKind::PermissionDenied);
    EXPECT_EQ(errorOf([&] { db->protocols().list(admin); }), ErrorKind::PermissionDenied);
    EXPECT_NO_THROW(db->protocols().list(researcher));
    // A therapist changes their own password only.
    EXPECT_EQ(
        errorOf([&] { db->users().changePassword(therapist, "researcher", "new-password-12"); }),
        ErrorKind::PermissionDenied);
    EXPECT_NO_THROW(db->users().changePassword(therapist, "therapist", "new-password-12"));
    EXPECT_NO_THROW(login(*db, "therapist", "new-password-12"));
}

TEST_P(AccountsTest, DeactivatedAccountsCannotLogIn)
{
    auto db = initialise();
    const Actor admin = login(*db, "admin", test::kAdminPassword);
    db->users().setActive(admin, "researcher", false);
    EXPECT_EQ(errorOf([&] { login(*db, "researcher", test::kResearcherPassword); }),
        ErrorKind::AuthenticationFailed);
    EXPECT_EQ(
        errorOf([&] { db->users().setActive(admin, "admin", false); }), ErrorKind::Validation);
    db->users().setActive(admin, "researcher", true);
    EXPECT_NO_THROW(login(*db, "researcher", test::kResearcherPassword));
    const auto users = db->users().list(admin);
    ASSERT_EQ(users.size(), 3u);
}

GENU_DATABASE_TEST_SUITE(AccountsTest);

class AuditTest : public test::DatabaseTest {
protected:
    // Changes the stored audit trail the way someone with direct access to the database would:
    // around the append-only triggers.
    void tamper(ClinicDatabase& db, const QString& statement)
    {
        Connection& c = db.connection();
        if (GetParam() == Driver::Sqlite) {
            c.execute(QStringLiteral("DROP TRIGGER audit_log_no_update"), "test");
            c.execute(QStringLiteral("DROP TRIGGER audit_log_no_delete"), "test");
            c.execute(statement, "test");
        } else {
            c.execute(QStringLiteral("ALTER TABLE audit_log DISABLE TRIGGER USER"), "test");
            c.execute(statement, "test");
            c.execute(QStringLiteral("ALTER TABLE audit_log ENABLE TRIGGER USER"), "test");
        }
    }

    std::unique_ptr<ClinicDatabase> withHistory(Actor& admin)
    {
        auto db = initialise();
        const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
        db->patients().add(therapist, examplePatient("MRN-A"));
        db->patients().add(therapist, examplePatient("MRN-B"));
        db->patients().search(therapist, {});
        admin = login(*db, "admin", test::kAdminPassword);
        return db;
    }
};

TEST_P(AuditTest, EveryChangeLoginAndViewIsRecordedWithAnIntactChain)
{
    Actor admin;
    auto db = withHistory(admin);
    const AuditVerification v = db->audit().verify(admin);
    EXPECT_TRUE(v.intact) << v.problem;
    EXPECT_GT(v.entries, 10);
    bool created = false;
    bool viewed = false;
    bool loggedIn = false;
    for (const AuditEntry& e : db->audit().entries(admin, 1, 10000)) {
        created = created ||
            (e.action == "create" && e.objectType == "patient" && e.userName == "therapist");
        viewed = viewed || (e.action == "view" && e.objectType == "patient");
        loggedIn = loggedIn || (e.action == "login" && e.userName == "admin");
    }
    EXPECT_TRUE(created);
    EXPECT_TRUE(viewed);
    EXPECT_TRUE(loggedIn);
}

TEST_P(AuditTest, TriggersRefuseUpdatesAndDeletes)
{
    Actor admin;
    auto db = withHistory(admin);
    EXPECT_THROW(db->connection().execute(
                     QStringLiteral("UPDATE audit_log SET detail = 'x' WHERE seq = 2"), "test"),
        DatabaseError);
    EXPECT_THROW(
        db->connection().execute(QStringLiteral("DELETE FROM audit_log WHERE seq = 2"), "test"),
        DatabaseError);
    EXPECT_TRUE(db->audit().verifyChain().intact);
}

TEST_P(AuditTest, AChangedEntryIsDetected)
{
    Actor admin;
    auto db = withHistory(admin);
    tamper(*db, QStringLiteral("UPDATE audit_log SET user_name = 'someone else' WHERE seq = 3"));
    const AuditVerification v = db->audit().verify(admin);
    EXPECT_FALSE(v.intact);
    ASSERT_TRUE(v.firstBadSeq.has_value());
    EXPECT_EQ(*v.firstBadSeq, 3);
    EXPECT_NE(v.problem.find("changed"), std::string::npos) << v.problem;
}

TEST_P(AuditTest, AChangedEntryWithARecomputedOwnHashBreaksTheNextLink)
{
    Actor admin;
    auto db = withHistory(admin);
    AuditEntry e;
    {
        Query q(db->connection(),
            QStringLiteral(
                "SELECT seq, at, user_id, user_name, action, object_type, object_id, detail, "
                "previous_hash FROM audit_log WHERE seq = 4"));
        q.exec("test");
        ASSERT_TRUE(q.next());
        e.seq = q.integer(0);
        e.at = q.text(1);
        if (!q.isNull(2)) {
            e.userId = q.integer(2);
        }
        e.userName = q.text(3);
        e.action = q.text(4);
        e.objectType = q.text(5);
        e.objectId = q.text(6);
        e.detail = "forged";
        e.previousHash = q.text(8);
    }
    const std::string forged = AuditLog::entryHash(e);
    tamper(*db,
        QString::fromStdString(
            "UPDATE audit_log SET detail = 'forged', hash = '" + forged + "' WHERE seq = 4"));
    const AuditVerification v = db->audit().verifyChain();
    EXPECT_FALSE(v.intact);
    ASSERT_TRUE(v.firstBadSeq.has_value());
    EXPECT_EQ(*v.firstBadSeq, 5);
}

TEST_P(AuditTest, ARemovedEntryIsDetected)
{
    Actor admin;
    auto db = withHistory(admin);
    tamper(*db, QStringLiteral("DELETE FROM audit_log WHERE seq = 2"));
    const AuditVerification v = db->audit().verifyChain();
    EXPECT_FALSE(v.intact);
    ASSERT_TRUE(v.firstBadSeq.has_value());
    EXPECT_EQ(*v.firstBadSeq, 2);
    EXPECT_NE(v.problem.find("missing"), std::string::npos) << v.problem;
}

TEST_P(AuditTest, TheFirstEntryRemovedIsDetected)
{
    Actor admin;
    auto db = withHistory(admin);
    tamper(*db, QStringLiteral("DELETE FROM audit_log WHERE seq = 1"));
    EXPECT_FALSE(db->audit().verifyChain().intact);
}

GENU_DATABASE_TEST_SUITE(AuditTest);

} // namespace
} // namespace genu::database
