// Upgrading keeps a way back: ClinicDatabase::migrate copies a SQLite file before the first
// migration runs (README "Upgrading").
#include "database/clinic_database.hpp"
#include "database/migrations.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sys/stat.h>

namespace genu::database {
namespace {

using test::DatabaseTest;

class MigrationBackupTest : public DatabaseTest {
protected:
    // A database at schema version 1 with the administrator, as an older Genu left it.
    void createAtVersion1()
    {
        Connection c(settings_, OpenMode::Create);
        migrate(c, 1);
        AuditLog audit(c);
        PasswordHasher hasher(PasswordCost::Minimum);
        UserRepository users(c, audit, hasher);
        users.createFirstAdministrator("admin", test::kAdminPassword);
    }

    static unsigned permissions(const std::string& path)
    {
        struct stat info { };
        EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
        return static_cast<unsigned>(info.st_mode & 0777U);
    }
};

TEST_P(MigrationBackupTest, OnlyASqliteFileIsCopied)
{
    // A server is backed up with pg_dump by its administrators (README); migrate makes no copy
    // there.
    createAtVersion1();
    const MigrationReport report =
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options());
    EXPECT_EQ(report.to, latestSchemaVersion());
    if (GetParam() == Driver::Sqlite) {
        EXPECT_TRUE(std::filesystem::exists(report.backup)) << report.backup;
    } else {
        EXPECT_TRUE(report.backup.empty()) << report.backup;
    }
}

TEST_P(MigrationBackupTest, NoCopyWhenTheSchemaIsCurrent)
{
    initialise();
    const MigrationReport report =
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options());
    EXPECT_TRUE(report.applied.empty());
    EXPECT_TRUE(report.backup.empty());
}

// The copy itself: SQLite files only.
class SqliteMigrationBackupTest : public MigrationBackupTest { };

TEST_P(SqliteMigrationBackupTest, FileIsCopiedOwnerOnlyAtItsOldVersionBeforeMigrating)
{
    ASSERT_GT(latestSchemaVersion(), 1);
    createAtVersion1();
    const MigrationReport report =
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options());
    EXPECT_EQ(report.backup, settings_.path + ".schema-1.backup");
    ASSERT_TRUE(std::filesystem::exists(report.backup));
    EXPECT_EQ(permissions(report.backup), 0600U);

    // The copy is the database as it was: version 1, the same account, and it migrates itself.
    ConnectionSettings copy = settings_;
    copy.path = report.backup;
    {
        Connection c(copy, OpenMode::Existing);
        EXPECT_EQ(schemaVersion(c), 1);
    }
    ConnectionSettings restored = settings_;
    restored.path = dir_.file("restored.db");
    std::filesystem::copy_file(report.backup, restored.path);
    EXPECT_EQ(ClinicDatabase::migrate(restored, "admin", test::kAdminPassword, options()).to,
        latestSchemaVersion());

    ClinicDatabase db(settings_, options());
    EXPECT_EQ(schemaVersion(db.connection()), latestSchemaVersion());
}

TEST_P(SqliteMigrationBackupTest, AnEarlierBackupIsNeverOverwritten)
{
    createAtVersion1();
    std::filesystem::copy_file(settings_.path, dir_.file("version1.db"));
    const std::string first =
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options()).backup;
    // The version-1 file comes back (a restore) and is migrated once more.
    std::filesystem::copy_file(dir_.file("version1.db"), settings_.path,
        std::filesystem::copy_options::overwrite_existing);
    const std::uintmax_t firstSize = std::filesystem::file_size(first);
    const std::string second =
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options()).backup;
    EXPECT_EQ(second, first + "-2");
    EXPECT_EQ(std::filesystem::file_size(first), firstSize);
    EXPECT_TRUE(std::filesystem::exists(second));
}

TEST_P(SqliteMigrationBackupTest, NoMigrationWhenTheCopyCannotBeMade)
{
    // A file name so long that the copy's name (16 characters more) exceeds the system's limit of
    // 255: refused even for root, which directory permissions would not stop.
    settings_.path = dir_.file(std::string(240, 'g') + ".db");
    createAtVersion1();
    try {
        ClinicDatabase::migrate(settings_, "admin", test::kAdminPassword, options());
        FAIL() << "migrated without a backup";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::ReadOnly) << e.what();
        EXPECT_NE(std::string(e.what()).find("backup"), std::string::npos) << e.what();
    }
    Connection c(settings_, OpenMode::Existing);
    EXPECT_EQ(schemaVersion(c), 1);
}

TEST_P(SqliteMigrationBackupTest, DbMigrateNamesTheBackupInItsJson)
{
    createAtVersion1();
    test::ProcessOptions o;
    o.environment = {{"GENU_PASSWORD", test::kAdminPassword}};
    const test::ProcessResult r =
        test::runCli({"db", "migrate", "--db", settings_.path, "--user", "admin"}, o);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(
        r.out.find("\"backup\":\"" + settings_.path + ".schema-1.backup\""), std::string::npos)
        << r.out;
    const test::ProcessResult again =
        test::runCli({"db", "migrate", "--db", settings_.path, "--user", "admin"}, o);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("\"backup\":null"), std::string::npos) << again.out;
}

GENU_DATABASE_TEST_SUITE(MigrationBackupTest);
INSTANTIATE_TEST_SUITE_P(Sqlite, SqliteMigrationBackupTest, ::testing::Values(Driver::Sqlite));

} // namespace
} // namespace genu::database
