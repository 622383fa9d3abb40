#include "database/connection.hpp"

#include "database/qt_text.hpp"

#include <QDateTime>
#include <QSqlError>
#include <QSqlRecord>
#include <QStringList>
#include <QVariant>

#include <atomic>
#include <map>
#include <mutex>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace genu::database {

namespace {

std::atomic<unsigned> connectionCounter{0};

// The SQLite files this process has open (or is opening), by device and inode, with how many
// connections. SQLite's locks are POSIX advisory locks, which the kernel drops for the whole
// process when ANY descriptor of the file is closed: a raw open()/close() of the file to check its
// header, made while another connection of this process had it open, released that connection's
// lock; a program that then closed its own last connection took the WAL for unused, checkpointed it
// and deleted it under the first one, and the clinic's database was corrupt (a live session on the
// twin beside short sessions of another genu-cli). So the raw check is made by the first
// connection only, under the mutex, before any connection of this process has the file.
std::mutex openFilesMutex;
std::map<std::pair<dev_t, ino_t>, int> openFiles;

std::string folderOf(const std::string& path)
{
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

// SQLite primary result codes (sqlite3.h); Qt reports them as the native error code.
enum SqliteCode : int {
    kSqliteBusy = 5,
    kSqliteLocked = 6,
    kSqliteReadOnly = 8,
    kSqliteIoError = 10,
    kSqliteCorrupt = 11,
    kSqliteFull = 13,
    kSqliteCannotOpen = 14,
    kSqliteConstraint = 19,
    kSqliteNotADatabase = 26,
};

} // namespace

Connection::Connection(const ConnectionSettings& settings, OpenMode mode)
    : settings_(settings), name_(QStringLiteral("genu-%1").arg(connectionCounter.fetch_add(1)))
{
    if (settings_.driver == Driver::Sqlite) {
        checkSqliteFile(mode);
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name_);
        db_.setDatabaseName(toQt(settings_.path));
        db_.setConnectOptions(
            QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(settings_.busyTimeoutMs));
    } else {
        db_ = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name_);
        db_.setHostName(toQt(settings_.host));
        if (settings_.port != 0) {
            db_.setPort(settings_.port);
        }
        db_.setDatabaseName(toQt(settings_.database));
        db_.setUserName(toQt(settings_.user));
        db_.setPassword(toQt(settings_.password));
        db_.setConnectOptions(toQt(settings_.options));
    }
    if (!db_.isValid()) {
        const std::string driver = settings_.driver == Driver::Sqlite ? "QSQLITE" : "QPSQL";
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
        unregisterFile();
        throw DatabaseError(
            ErrorKind::Connection, "the Qt SQL driver " + driver + " is not installed");
    }
    if (!db_.open()) {
        const QSqlError error = db_.lastError();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
        unregisterFile();
        throw DatabaseError(ErrorKind::Connection,
            "cannot connect to " + settings_.describe() + ": " + toStd(error.text()));
    }
    try {
        if (settings_.driver == Driver::Sqlite) {
            configureSqlite();
        } else {
            // Every batch is durable once acknowledged (architecture.md), whatever the server
            // default.
            execute(QStringLiteral("SET synchronous_commit = on"), "configuring the session");
            execute(QStringLiteral("SET client_min_messages = warning"), "configuring the session");
            // The same meaning as SQLite's busy timeout: wait this long for another writer, then
            // Locked.
            execute(QStringLiteral("SET lock_timeout = %1").arg(settings_.busyTimeoutMs),
                "configuring the session");
        }
    } catch (...) {
        db_.close();
        db_ = QSqlDatabase();
        QSqlDatabase::removeDatabase(name_);
        unregisterFile();
        throw;
    }
}

Connection::~Connection()
{
    db_.close();
    db_ = QSqlDatabase();
    QSqlDatabase::removeDatabase(name_);
    unregisterFile(); // after SQLite has closed its own descriptors
}

void Connection::checkSqliteFile(OpenMode mode)
{
    const std::string& path = settings_.path;
    const std::lock_guard<std::mutex> guard(openFilesMutex);
    struct stat info { };
    if (::stat(path.c_str(), &info) != 0) {
        if (errno != ENOENT) {
            throw DatabaseError(ErrorKind::Missing,
                "cannot read database file '" + path + "': " + std::strerror(errno));
        }
        if (mode == OpenMode::Existing) {
            throw DatabaseError(ErrorKind::Missing,
                "database file '" + path + "' does not exist (create it with `genu-cli db init`)");
        }
        // Owner-only from the first byte: patient data must not be readable by other accounts.
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd < 0) {
            const int err = errno;
            throw DatabaseError(err == ENOENT ? ErrorKind::Missing : ErrorKind::ReadOnly,
                "cannot create database file '" + path + "': " + std::strerror(err));
        }
        struct stat created { };
        const int statResult = ::fstat(fd, &created);
        ::close(fd); // nobody has the new file open yet
        if (statResult != 0) {
            throw DatabaseError(ErrorKind::ReadOnly,
                "cannot read database file '" + path + "': " + std::strerror(errno));
        }
        registerFile(created.st_dev, created.st_ino);
        return;
    }
    if (!S_ISREG(info.st_mode)) {
        throw DatabaseError(ErrorKind::Corrupt, "'" + path + "' is not a database file");
    }
    const bool openHere = openFiles.count({info.st_dev, info.st_ino}) > 0;
    if (info.st_size > 0 && !openHere) {
        char header[16] = {};
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) {
            throw DatabaseError(ErrorKind::ReadOnly,
                "cannot read database file '" + path + "': " + std::strerror(errno));
        }
        const ssize_t n = ::read(fd, header, sizeof header);
        ::close(fd);
        if (n != static_cast<ssize_t>(sizeof header) ||
            std::memcmp(header, "SQLite format 3", 16) != 0) {
            throw DatabaseError(ErrorKind::Corrupt,
                "database file '" + path +
                    "' is damaged or not a Genu database (no SQLite header); it was left "
                    "untouched");
        }
    }
    if (::access(path.c_str(), R_OK | W_OK) != 0 ||
        ::access(folderOf(path).c_str(), W_OK | X_OK) != 0) {
        throw DatabaseError(ErrorKind::ReadOnly,
            "database file '" + path +
                "' is read-only for this user (Genu needs write access to the file and its "
                "folder); it was left untouched");
    }
    registerFile(info.st_dev, info.st_ino);
}

void Connection::registerFile(dev_t device, ino_t inode)
{
    file_ = {device, inode};
    ++openFiles[file_];
    registered_ = true;
}

void Connection::unregisterFile() noexcept
{
    if (!registered_) {
        return;
    }
    const std::lock_guard<std::mutex> guard(openFilesMutex);
    const auto it = openFiles.find(file_);
    if (it != openFiles.end() && --it->second <= 0) {
        openFiles.erase(it);
    }
    registered_ = false;
}

void Connection::configureSqlite()
{
    // A read first: damage, a foreign file or another program's exclusive lock show here, before
    // anything is written.
    QSqlQuery probe(db_);
    if (!probe.exec(
            QStringLiteral("SELECT count(*), sum(name = 'schema_version') FROM sqlite_master"))) {
        fail(probe.lastError(), "reading database file '" + settings_.path + "'");
    }
    probe.next();
    const qlonglong objects = probe.value(0).toLongLong();
    const bool genuSchema = probe.value(1).toLongLong() > 0;
    probe.finish();
    if (objects > 0 && !genuSchema) {
        throw DatabaseError(ErrorKind::NotInitialised,
            "'" + settings_.path +
                "' is an SQLite file of another program (no Genu schema); it was left untouched");
    }
    execute(QStringLiteral("PRAGMA foreign_keys = ON"), "enabling foreign keys");
    QSqlQuery mode(db_);
    if (!mode.exec(QStringLiteral("PRAGMA journal_mode = WAL"))) {
        fail(mode.lastError(), "switching '" + settings_.path + "' to WAL mode");
    }
    mode.next();
    const QString journal = mode.value(0).toString();
    mode.finish();
    if (journal.compare(QStringLiteral("wal"), Qt::CaseInsensitive) != 0) {
        throw DatabaseError(ErrorKind::Query,
            "database file '" + settings_.path + "' cannot use WAL mode (journal mode " +
                toStd(journal) + ")");
    }
    execute(QStringLiteral("PRAGMA synchronous = FULL"), "setting synchronous = FULL");
}

bool Connection::hasTable(const QString& name)
{
    if (settings_.driver == Driver::Sqlite) {
        Query q(*this,
            QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?"));
        q.bind(toStd(name)).exec("looking for table " + toStd(name));
        q.next();
        return q.integer(0) > 0;
    }
    Query q(*this,
        QStringLiteral("SELECT count(*) FROM information_schema.tables "
                       "WHERE table_schema = current_schema() AND table_name = ?"));
    q.bind(toStd(name)).exec("looking for table " + toStd(name));
    q.next();
    return q.integer(0) > 0;
}

void Connection::execute(const QString& sql, const std::string& context)
{
    QSqlQuery query(db_);
    if (!query.exec(sql)) {
        fail(query.lastError(), context);
    }
}

void Connection::fail(const QSqlError& error, const std::string& context) const
{
    const std::string where = settings_.describe();
    std::string detail = toStd(error.databaseText());
    if (detail.empty()) {
        detail = toStd(error.driverText());
    }
    // One line: libpq's messages span several.
    for (char& c : detail) {
        if (c == '\n' || c == '\r' || c == '\t') {
            c = ' ';
        }
    }
    while (!detail.empty() && detail.back() == ' ') {
        detail.pop_back();
    }
    const std::string message = context + " (" + where + "): " + detail;
    const QString code = error.nativeErrorCode();
    if (settings_.driver == Driver::Sqlite) {
        bool ok = false;
        const int primary = code.toInt(&ok) & 0xFF;
        if (ok) {
            switch (primary) {
            case kSqliteBusy:
            case kSqliteLocked:
                throw DatabaseError(ErrorKind::Locked,
                    "database '" + where + "' is locked by another program (waited " +
                        std::to_string(settings_.busyTimeoutMs) + " ms): " + context);
            case kSqliteReadOnly:
                throw DatabaseError(ErrorKind::ReadOnly, message);
            case kSqliteCorrupt:
            case kSqliteNotADatabase:
                throw DatabaseError(ErrorKind::Corrupt,
                    "database file '" + where + "' is damaged: " + detail + " (while " + context +
                        ")");
            case kSqliteFull:
            case kSqliteIoError:
            case kSqliteCannotOpen:
                throw DatabaseError(ErrorKind::ReadOnly, message);
            case kSqliteConstraint:
            default:
                break;
            }
        }
        throw DatabaseError(ErrorKind::Query, message);
    }
    // PostgreSQL: SQLSTATE class 08 (connection), 57P0x (server shutting down), or a lost
    // connection.
    if (error.type() == QSqlError::ConnectionError || code.startsWith(QStringLiteral("08")) ||
        code.startsWith(QStringLiteral("57P")) || !db_.isOpen()) {
        throw DatabaseError(ErrorKind::Connection, message);
    }
    if (code == QStringLiteral("55P03") || code == QStringLiteral("40P01")) {
        throw DatabaseError(ErrorKind::Locked, message);
    }
    if (code == QStringLiteral("25006")) {
        throw DatabaseError(ErrorKind::ReadOnly, message);
    }
    throw DatabaseError(ErrorKind::Query, message);
}

Query::Query(Connection& connection, const QString& sql)
    : connection_(connection), query_(connection.handle())
{
    if (!query_.prepare(sql)) {
        connection_.fail(query_.lastError(), "preparing a statement");
    }
}

Query& Query::bind(const std::string& text)
{
    query_.addBindValue(toQt(text));
    return *this;
}

Query& Query::bind(std::int64_t value)
{
    query_.addBindValue(QVariant::fromValue<qlonglong>(value));
    return *this;
}

Query& Query::bind(double value)
{
    query_.addBindValue(QVariant(value));
    return *this;
}

Query& Query::bind(std::optional<double> value)
{
    query_.addBindValue(value ? QVariant(*value) : QVariant(QMetaType::fromType<double>()));
    return *this;
}

Query& Query::bind(std::optional<std::int64_t> value)
{
    query_.addBindValue(value ? QVariant::fromValue<qlonglong>(*value)
                              : QVariant(QMetaType::fromType<qlonglong>()));
    return *this;
}

Query& Query::bind(const QByteArray& blob)
{
    query_.addBindValue(blob);
    return *this;
}

Query& Query::bindNull()
{
    query_.addBindValue(QVariant(QMetaType::fromType<QString>()));
    return *this;
}

Query& Query::exec(const std::string& context)
{
    if (!query_.exec()) {
        connection_.fail(query_.lastError(), context);
    }
    return *this;
}

bool Query::next() { return query_.next(); }

std::int64_t Query::execReturningId(const std::string& context)
{
    exec(context);
    if (!query_.next()) {
        throw DatabaseError(ErrorKind::Query, context + ": no id returned");
    }
    const std::int64_t id = integer(0);
    query_.finish();
    return id;
}

bool Query::isNull(int column) const { return query_.isNull(column); }

std::string Query::text(int column) const { return toStd(query_.value(column).toString()); }

std::int64_t Query::integer(int column) const { return query_.value(column).toLongLong(); }

double Query::real(int column) const { return query_.value(column).toReal(); }

std::optional<double> Query::optionalReal(int column) const
{
    if (query_.isNull(column)) {
        return std::nullopt;
    }
    return query_.value(column).toReal();
}

QByteArray Query::blob(int column) const { return query_.value(column).toByteArray(); }

Transaction::Transaction(Connection& connection, TransactionKind kind) : connection_(connection)
{
    const bool immediate = kind == TransactionKind::Write && connection.driver() == Driver::Sqlite;
    connection_.execute(immediate ? QStringLiteral("BEGIN IMMEDIATE") : QStringLiteral("BEGIN"),
        "starting a transaction");
    active_ = true;
}

Transaction::~Transaction()
{
    if (active_) {
        QSqlQuery rollback(connection_.handle());
        rollback.exec(QStringLiteral("ROLLBACK"));
    }
}

void Transaction::commit()
{
    connection_.execute(QStringLiteral("COMMIT"), "committing a transaction");
    active_ = false;
}

std::string utcNow() { return toStd(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)); }

} // namespace genu::database
