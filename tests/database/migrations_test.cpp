#include "database/migrations.hpp"

#include "database/clinic_database.hpp"
#include "database/embedded_resources.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

namespace genu::database {
namespace {

using test::DatabaseTest;

TEST(MigrationText, SplitsAtSemicolonsAtLineEndsAndKeepsDollarBodiesWhole)
{
    const auto s = splitStatements("-- comment\nCREATE TABLE a (x INTEGER);\n\nCREATE FUNCTION f() "
                                   "RETURNS trigger AS $$\nBEGIN\n"
                                   "  RAISE EXCEPTION 'no';\nEND;\n$$;\nSELECT 'a;b' ; \n");
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0], "CREATE TABLE a (x INTEGER)");
    EXPECT_NE(s[1].find("RAISE EXCEPTION 'no';\nEND;\n$$"), std::string::npos);
    EXPECT_EQ(s[2], "SELECT 'a;b' ");
}

TEST(MigrationText, RefusesTextEndingInsideAStatement)
{
    EXPECT_THROW(splitStatements("CREATE TABLE a (x INTEGER)\n"), std::logic_error);
}

TEST(MigrationFiles, AreNumberedWithoutGapsForBothDrivers)
{
    const auto sqlite = migrationsFor(Driver::Sqlite);
    const auto postgresql = migrationsFor(Driver::Postgresql);
    ASSERT_GE(sqlite.size(), 3u);
    ASSERT_EQ(sqlite.size(), postgresql.size());
    for (std::size_t i = 0; i < sqlite.size(); ++i) {
        EXPECT_EQ(sqlite[i].version, static_cast<int>(i + 1));
        EXPECT_EQ(sqlite[i].name, postgresql[i].name);
        for (const std::string& statement : sqlite[i].statements) {
            EXPECT_EQ(statement.find("${"), std::string::npos) << statement;
        }
    }
    EXPECT_EQ(latestSchemaVersion(), static_cast<int>(sqlite.size()));
}

class MigrationTest : public DatabaseTest { };

TEST_P(MigrationTest, FromEmptyReachesTheLatestVersionAndRecordsEachStep)
{
    Connection c(settings_, OpenMode::Create);
    EXPECT_EQ(schemaVersion(c), 0);
    const std::vector<int> applied = migrate(c, latestSchemaVersion());
    ASSERT_EQ(static_cast<int>(applied.size()), latestSchemaVersion());
    EXPECT_EQ(schemaVersion(c), latestSchemaVersion());
    Query q(c, QStringLiteral("SELECT version, name FROM schema_version ORDER BY version"));
    q.exec("test");
    int expected = 1;
    while (q.next()) {
        EXPECT_EQ(q.integer(0), expected++);
        EXPECT_FALSE(q.text(1).empty());
    }
    EXPECT_EQ(expected, latestSchemaVersion() + 1);
    EXPECT_TRUE(migrate(c, latestSchemaVersion()).empty()) << "a second run applies nothing";
}

// From every earlier version, with data written at that version, to the latest: the data survives
// and the result is the same schema as a database created at the latest version.
TEST_P(MigrationTest, FromEachEarlierVersionKeepsDataAndReachesTheLatestSchema)
{
    for (int start = 1; start < latestSchemaVersion(); ++start) {
        SCOPED_TRACE("from version " + std::to_string(start));
        if (GetParam() == Driver::Sqlite) {
            settings_.path = dir_.file("from-" + std::to_string(start) + ".db");
        } else {
            SetUp();
        }
        {
            Connection c(settings_, OpenMode::Create);
            migrate(c, start);
            ASSERT_EQ(schemaVersion(c), start);
            AuditLog audit(c);
            PasswordHasher hasher(PasswordCost::Minimum);
            UserRepository users(c, audit, hasher);
            users.createFirstAdministrator("admin", test::kAdminPassword);
        }
        EXPECT_THROW(
            {
                try {
                    ClinicDatabase db(settings_, options());
                } catch (const DatabaseError& e) {
                    EXPECT_EQ(e.kind(), ErrorKind::SchemaOutdated);
                    EXPECT_NE(std::string(e.what()).find("db migrate"), std::string::npos)
                        << e.what();
                    throw;
                }
            },
            DatabaseError);
        EXPECT_THROW(ClinicDatabase::migrate(settings_, "admin", "wrong-password-0", options()),
            DatabaseError);
        const MigrationReport report =
            ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options());
        EXPECT_EQ(report.from, start);
        EXPECT_EQ(report.to, latestSchemaVersion());
        EXPECT_EQ(static_cast<int>(report.applied.size()), latestSchemaVersion() - start);
        EXPECT_GE(report.templateVersionsAdded, 7);
        ClinicDatabase db(settings_, options());
        const Actor admin = db.users().authenticate("admin", test::kAdminPassword);
        EXPECT_EQ(admin.role, Role::Administrator);
        const CheckReport check = db.check(admin);
        EXPECT_EQ(check.integrity, "ok");
        EXPECT_TRUE(check.audit.intact) << check.audit.problem;
        EXPECT_EQ(check.schemaVersion, latestSchemaVersion());
        for (const char* table : {"users", "audit_log", "patients", "protocols",
                 "protocol_versions", "sessions", "sample_chunks", "session_events"}) {
            EXPECT_TRUE(db.connection().hasTable(QString::fromUtf8(table))) << table;
        }
    }
}

TEST_P(MigrationTest, RefusesADatabaseFromANewerGenuWithoutChangingIt)
{
    {
        Connection c(settings_, OpenMode::Create);
        migrate(c, latestSchemaVersion());
        Query q(c,
            QStringLiteral("INSERT INTO schema_version (version, name, applied_at) VALUES (?, "
                           "'future', 'x')"));
        q.bind(latestSchemaVersion() + 1).exec("test");
    }
    try {
        ClinicDatabase db(settings_, options());
        FAIL() << "opened a newer schema";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::SchemaTooNew) << e.what();
    }
    Connection c(settings_, OpenMode::Existing);
    EXPECT_THROW(migrate(c, latestSchemaVersion() + 5), DatabaseError);
    EXPECT_EQ(schemaVersion(c), latestSchemaVersion() + 1);
}

TEST_P(MigrationTest, InitialiseTwiceIsRefused)
{
    initialise();
    try {
        ClinicDatabase::initialise(settings_, "admin2", test::kAdminPassword, options());
        FAIL() << "initialised twice";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::AlreadyInitialised) << e.what();
    }
}

TEST_P(MigrationTest, OpeningAnEmptyDatabaseSaysToInitialiseIt)
{
    if (GetParam() == Driver::Sqlite) {
        try {
            ClinicDatabase db(settings_, options());
            FAIL() << "opened a missing file";
        } catch (const DatabaseError& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Missing) << e.what();
            EXPECT_NE(std::string(e.what()).find("db init"), std::string::npos) << e.what();
        }
        return;
    }
    try {
        ClinicDatabase db(settings_, options());
        FAIL() << "opened an empty database";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::NotInitialised) << e.what();
    }
}

GENU_DATABASE_TEST_SUITE(MigrationTest);

} // namespace
} // namespace genu::database
