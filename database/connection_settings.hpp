#pragma once

#include <string>

namespace genu::database {

enum class Driver { Sqlite, Postgresql };

// Where the clinic data lives: a SQLite file (the embedded default) or a PostgreSQL server shared
// by several workstations. Parsed from the `--db URL` of cli.md.
struct ConnectionSettings {
    Driver driver = Driver::Sqlite;
    std::string path; // SQLite: the database file
    std::string host; // PostgreSQL: host name, or a directory holding the server's unix socket
    int port = 0;     // 0: the libpq default
    std::string user;
    std::string password;
    std::string database;
    // libpq options passed through as "key=value;key=value" (sslmode, sslrootcert, sslcert, sslkey,
    // connect_timeout, application_name, ...).
    std::string options;
    int busyTimeoutMs = 5000; // SQLite: how long to wait for another writer before reporting Locked

    // "postgresql://[user[:password]@][host][:port][/database][?key=value&...]" (also
    // "postgres://"; ?host=/dir selects a unix-socket directory), anything else is a SQLite file
    // path. Throws DatabaseError(Connection) on a malformed URL.
    static ConnectionSettings fromUrl(const std::string& url);

    // For messages: the file, or the URL without the password.
    std::string describe() const;
};

} // namespace genu::database
