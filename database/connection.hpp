#pragma once

#include "database/connection_settings.hpp"
#include "database/database_error.hpp"

#include <QByteArray>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>

#include <cstdint>
#include <optional>
#include <string>
#include <sys/types.h>
#include <utility>

namespace genu::database {

enum class OpenMode {
    Existing, // the database must exist (SQLite: the file)
    Create,   // SQLite: create the file (owner-only permissions) when it does not exist
};

// One connection to the clinic database, usable from the thread that made it (Qt SQL's rule; the
// recorder makes its own). SQLite connections run in WAL mode with synchronous=FULL (a power cut
// loses no acknowledged batch, architecture.md), foreign keys on and a busy timeout. Opening never
// modifies a file it refuses: a missing, read-only, corrupt or foreign file is reported by kind
// first.
class Connection {
public:
    Connection(const ConnectionSettings& settings, OpenMode mode);
    ~Connection();
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    Driver driver() const noexcept { return settings_.driver; }
    const ConnectionSettings& settings() const noexcept { return settings_; }
    QSqlDatabase& handle() noexcept { return db_; }
    bool hasTable(const QString& name);

    // Runs one statement without parameters; throws DatabaseError with CONTEXT on failure.
    void execute(const QString& sql, const std::string& context);

    // Turns a Qt SQL error into a DatabaseError of the right kind (busy -> Locked, corrupt ->
    // Corrupt, read-only -> ReadOnly, lost connection -> Connection, constraint -> Query) and
    // throws it.
    [[noreturn]] void fail(const QSqlError& error, const std::string& context) const;

private:
    // Checks the file and registers it as open in this process (connection.cpp says why).
    void checkSqliteFile(OpenMode mode);
    void registerFile(dev_t device, ino_t inode);
    void unregisterFile() noexcept;
    void configureSqlite();

    ConnectionSettings settings_;
    QString name_;
    QSqlDatabase db_;
    std::pair<dev_t, ino_t> file_{};
    bool registered_ = false;
};

// A prepared statement with positional (?) parameters; every failure throws DatabaseError.
class Query {
public:
    Query(Connection& connection, const QString& sql);

    Query& bind(const std::string& text);
    Query& bind(const char* text) { return bind(std::string(text)); }
    Query& bind(std::int64_t value);
    Query& bind(int value) { return bind(static_cast<std::int64_t>(value)); }
    Query& bind(double value);
    Query& bind(std::optional<double> value);
    Query& bind(std::optional<std::int64_t> value);
    Query& bind(const QByteArray& blob);
    Query& bindNull();

    Query& exec(const std::string& context);
    bool next();
    // Runs the query and returns the first column of its first row (INSERT ... RETURNING id).
    std::int64_t execReturningId(const std::string& context);

    bool isNull(int column) const;
    std::string text(int column) const;
    std::int64_t integer(int column) const;
    double real(int column) const;
    std::optional<double> optionalReal(int column) const;
    QByteArray blob(int column) const;
    int rowsAffected() const { return query_.numRowsAffected(); }
    void finish() { query_.finish(); }

private:
    Connection& connection_;
    QSqlQuery query_;
};

// BEGIN ... COMMIT, rolled back when destroyed uncommitted. A write transaction on SQLite starts
// with BEGIN IMMEDIATE so that it waits for other writers at the start (busy timeout) instead of
// failing half-way.
enum class TransactionKind { Read, Write };
class Transaction {
public:
    Transaction(Connection& connection, TransactionKind kind);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Connection& connection_;
    bool active_ = false;
};

// The current time as ISO 8601 UTC with milliseconds ("2026-12-13T23:31:31.123Z"): sortable text,
// the same on both drivers.
std::string utcNow();

} // namespace genu::database
