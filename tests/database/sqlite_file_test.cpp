// The SQLite file itself: permissions, pragmas, and the files Genu must refuse without touching.
#include "database/clinic_database.hpp"
#include "database/migrations.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace genu::database {
namespace {

std::string readAll(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class SqliteFileTest : public test::DatabaseTest {
protected:
    void SetUp() override { settings_ = ConnectionSettings::fromUrl(dir_.file("clinic.db")); }

    // Opens the database and returns the kind of the error (or nullopt when it opened).
    std::optional<ErrorKind> openError(std::string* message = nullptr)
    {
        try {
            ClinicDatabase db(settings_, options());
            return std::nullopt;
        } catch (const DatabaseError& e) {
            if (message) {
                *message = e.what();
            }
            return e.kind();
        }
    }
};

TEST_F(SqliteFileTest, NewFileIsOwnerOnlyInWalModeWithFullSyncAndForeignKeys)
{
    initialise();
    struct stat info { };
    ASSERT_EQ(::stat(settings_.path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600u);
    Connection c(settings_, OpenMode::Existing);
    Query journal(c, QStringLiteral("PRAGMA journal_mode"));
    journal.exec("test");
    ASSERT_TRUE(journal.next());
    EXPECT_EQ(journal.text(0), "wal");
    Query sync(c, QStringLiteral("PRAGMA synchronous"));
    sync.exec("test");
    ASSERT_TRUE(sync.next());
    EXPECT_EQ(sync.integer(0), 2) << "FULL";
    Query fk(c, QStringLiteral("PRAGMA foreign_keys"));
    fk.exec("test");
    ASSERT_TRUE(fk.next());
    EXPECT_EQ(fk.integer(0), 1);
    struct stat wal { };
    if (::stat((settings_.path + "-wal").c_str(), &wal) == 0) {
        EXPECT_EQ(wal.st_mode & 0777, 0600u);
    }
}

TEST_F(SqliteFileTest, MissingFileIsReportedAndNotCreated)
{
    std::string message;
    EXPECT_EQ(openError(&message), ErrorKind::Missing);
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(settings_.path));
}

TEST_F(SqliteFileTest, GarbageFileIsCorruptAndLeftUntouched)
{
    {
        std::ofstream out(settings_.path, std::ios::binary);
        for (int i = 0; i < 5000; ++i) {
            out << "not a database " << i << '\n';
        }
    }
    const std::string before = readAll(settings_.path);
    std::string message;
    EXPECT_EQ(openError(&message), ErrorKind::Corrupt);
    EXPECT_NE(message.find("damaged"), std::string::npos) << message;
    EXPECT_EQ(readAll(settings_.path), before);
    EXPECT_FALSE(std::filesystem::exists(settings_.path + "-wal"));
}

TEST_F(SqliteFileTest, DamagedPagesAreReportedAndTheFileIsNotModified)
{
    {
        auto db = initialise();
        const Actor therapist = db->users().authenticate("therapist", test::kTherapistPassword);
        for (int i = 0; i < 200; ++i) {
            PatientRecord p = examplePatient("MRN-" + std::to_string(i));
            p.notes = std::string(2000, 'n');
            db->patients().add(therapist, p);
        }
    }
    std::string bytes = readAll(settings_.path);
    ASSERT_GT(bytes.size(), 16384u);
    // Overwrite everything after the first page: the schema page survives, the tables do not.
    for (std::size_t i = 4096; i < bytes.size(); ++i) {
        bytes[i] = static_cast<char>(0xA5);
    }
    {
        std::ofstream out(settings_.path, std::ios::binary | std::ios::trunc);
        out << bytes;
    }
    const std::string before = readAll(settings_.path);
    std::string message;
    const auto kind = openError(&message);
    ASSERT_TRUE(kind.has_value()) << "a damaged database opened";
    EXPECT_EQ(*kind, ErrorKind::Corrupt) << message;
    EXPECT_EQ(readAll(settings_.path), before);
}

TEST_F(SqliteFileTest, ForeignSqliteFileIsRefusedAndLeftUntouched)
{
    {
        ConnectionSettings s = settings_;
        Connection c(s, OpenMode::Create);
        c.execute(QStringLiteral("CREATE TABLE other_program (x INTEGER)"), "test");
    }
    const std::string before = readAll(settings_.path);
    EXPECT_EQ(openError(), ErrorKind::NotInitialised);
    EXPECT_THROW(ClinicDatabase::initialise(settings_, "admin", test::kAdminPassword, options()),
        DatabaseError);
    EXPECT_EQ(readAll(settings_.path), before);
}

// Root may write any file, so the read-only case runs in a child process as the nobody user.
TEST_F(SqliteFileTest, ReadOnlyFileIsReportedAndLeftUntouched)
{
    initialise();
    ASSERT_EQ(::chmod(settings_.path.c_str(), 0444), 0);
    ASSERT_EQ(::chmod(dir_.path().c_str(), 0755), 0);
    ::unlink((settings_.path + "-wal").c_str());
    ::unlink((settings_.path + "-shm").c_str());
    const std::string before = readAll(settings_.path);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) {
            ::_exit(90);
        }
        try {
            ClinicDatabase db(settings_, options());
            ::_exit(91);
        } catch (const DatabaseError& e) {
            const bool clear = std::string(e.what()).find("read-only") != std::string::npos;
            ::_exit(e.kind() == ErrorKind::ReadOnly && clear ? 0 : 92);
        } catch (...) {
            ::_exit(93);
        }
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0)
        << "90: cannot drop privileges, 91: opened, 92: wrong error, 93: other exception";
    EXPECT_EQ(readAll(settings_.path), before);
}

TEST_F(SqliteFileTest, LockedDatabaseIsReportedAfterTheBusyTimeout)
{
    initialise();
    settings_.busyTimeoutMs = 200;
    Connection holder(settings_, OpenMode::Existing);
    // An exclusive lock in WAL mode keeps every other connection out, readers included.
    holder.execute(QStringLiteral("PRAGMA locking_mode = EXCLUSIVE"), "test");
    holder.execute(QStringLiteral("BEGIN EXCLUSIVE"), "test");
    std::string message;
    EXPECT_EQ(openError(&message), ErrorKind::Locked);
    EXPECT_NE(message.find("locked by another program"), std::string::npos) << message;
    holder.execute(QStringLiteral("COMMIT"), "test");
}

// Whether another process sees a lock on the SQLite file's shared-lock bytes (F_GETLK reports
// only other processes' locks, so a child asks).
bool lockedForOthers(const std::string& path)
{
    const pid_t child = ::fork();
    if (child == 0) {
        const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
        struct flock probe { };
        probe.l_type = F_WRLCK;
        probe.l_whence = SEEK_SET;
        probe.l_start = 0x40000002; // SQLite's SHARED_FIRST (PENDING_BYTE + 2)
        probe.l_len = 510;          // SHARED_SIZE
        const bool locked = fd >= 0 && ::fcntl(fd, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK;
        ::_exit(locked ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// SQLite's locks are POSIX advisory locks, which the kernel drops for the whole process when any
// descriptor of the file is closed. A second connection of the same process (the recorder's, a
// session's) once read the file's header with open()/close() and so released the first one's lock;
// another program then took the WAL for unused, checkpointed and deleted it under the first, and
// the database was corrupt. The first connection's lock must survive a second opening and closing.
TEST_F(SqliteFileTest, ASecondConnectionOfThisProcessKeepsTheFirstOnesLock)
{
    initialise();
    Connection first(settings_, OpenMode::Existing);
    first.execute(QStringLiteral("SELECT count(*) FROM sqlite_master"), "test");
    ASSERT_TRUE(lockedForOthers(settings_.path))
        << "an open WAL connection holds a shared lock on the file";
    {
        Connection second(settings_, OpenMode::Existing);
        second.execute(QStringLiteral("SELECT count(*) FROM sqlite_master"), "test");
        EXPECT_TRUE(lockedForOthers(settings_.path))
            << "opening a second connection released the first's lock";
    }
    EXPECT_TRUE(lockedForOthers(settings_.path))
        << "closing the second connection released the first's lock";
}

TEST_F(SqliteFileTest, WriterBusyElsewhereGivesLockedOnWriteNotCorruption)
{
    auto db = initialise();
    settings_.busyTimeoutMs = 200;
    ClinicDatabase mine(settings_, options());
    const Actor therapist = mine.users().authenticate("therapist", test::kTherapistPassword);
    Connection other(settings_, OpenMode::Existing);
    other.execute(QStringLiteral("BEGIN IMMEDIATE"), "test");
    try {
        mine.patients().add(therapist, examplePatient("MRN-LOCK"));
        FAIL() << "wrote while another writer held the database";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Locked) << e.what();
    }
    other.execute(QStringLiteral("COMMIT"), "test");
    EXPECT_NO_THROW(mine.patients().add(therapist, examplePatient("MRN-LOCK")));
}

TEST(ConnectionUrl, ParsesPostgresqlUrlsAndPassesTlsOptionsThrough)
{
    const ConnectionSettings s =
        ConnectionSettings::fromUrl("postgresql://therapy:s%40cret@db.clinic.example:6543/"
                                    "genu?sslmode=verify-full&sslrootcert=/etc/ca.pem");
    EXPECT_EQ(s.driver, Driver::Postgresql);
    EXPECT_EQ(s.user, "therapy");
    EXPECT_EQ(s.password, "s@cret");
    EXPECT_EQ(s.host, "db.clinic.example");
    EXPECT_EQ(s.port, 6543);
    EXPECT_EQ(s.database, "genu");
    EXPECT_EQ(s.options, "sslmode=verify-full;sslrootcert=/etc/ca.pem");
    EXPECT_EQ(s.describe().find("s@cret"), std::string::npos);
    const ConnectionSettings socket =
        ConnectionSettings::fromUrl("postgres:///genu?host=/run/postgresql");
    EXPECT_EQ(socket.host, "/run/postgresql");
    EXPECT_EQ(socket.database, "genu");
}

TEST(ConnectionUrl, AnythingElseIsASqlitePathAndBadUrlsAreRefused)
{
    EXPECT_EQ(ConnectionSettings::fromUrl("clinic.db").driver, Driver::Sqlite);
    EXPECT_EQ(ConnectionSettings::fromUrl("/data/my clinic.db").path, "/data/my clinic.db");
    EXPECT_THROW(ConnectionSettings::fromUrl("postgresql://host:99999/genu"), DatabaseError);
    EXPECT_THROW(ConnectionSettings::fromUrl("postgresql://host"), DatabaseError);
    EXPECT_THROW(ConnectionSettings::fromUrl("postgresql://host/genu?sslmode"), DatabaseError);
    EXPECT_THROW(ConnectionSettings::fromUrl("postgresql://host/genu?x=a;b"), DatabaseError);
    EXPECT_THROW(ConnectionSettings::fromUrl("postgresql://host/ge%zznu"), DatabaseError);
    EXPECT_THROW(ConnectionSettings::fromUrl(""), DatabaseError);
}

TEST(PostgresqlConnection, UnreachableServerGivesAConnectionError)
{
    ConnectionSettings s = ConnectionSettings::fromUrl(
        "postgresql:///genu?host=/nonexistent-genu-socket-dir&connect_timeout=2");
    try {
        Connection c(s, OpenMode::Existing);
        FAIL() << "connected to nothing";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Connection) << e.what();
    }
}

} // namespace
} // namespace genu::database
