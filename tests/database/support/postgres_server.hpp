#pragma once

#include "database/connection_settings.hpp"

#include <string>
#include <vector>

namespace genu::test {

// A throw-away PostgreSQL server for the database tests: initdb + pg_ctl (GENU_POSTGRES_BIN_DIR) in
// a temporary directory, listening only on a unix socket there, run as the `postgres` system user
// when the tests run as root (PostgreSQL refuses root). Started on first use, stopped and removed
// at exit. Throws std::runtime_error with the server's log when it cannot start: the PostgreSQL
// tests then fail, they never skip.
class PostgresServer {
public:
    // The process's server (one per test process: starting one takes seconds).
    static PostgresServer& instance();
    ~PostgresServer();

    // A new empty database on the server.
    database::ConnectionSettings createDatabase();
    // For the "server gone" tests.
    void stop();
    void start();

private:
    PostgresServer();
    std::string run(const std::vector<std::string>& command, const std::string& what);

    std::string dir_;
    std::string dataDir_;
    std::string logFile_;
    bool running_ = false;
    int databases_ = 0;
};

} // namespace genu::test
