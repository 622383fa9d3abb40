#include "tests/database/support/postgres_server.hpp"

#include "database/connection.hpp"
#include "tests/support/process_runner.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <pwd.h>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace genu::test {

namespace {

std::string tail(const std::string& file)
{
    std::ifstream in(file);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    return text.size() > 2000 ? text.substr(text.size() - 2000) : text;
}

} // namespace

PostgresServer& PostgresServer::instance()
{
    // Function-local: started by the first PostgreSQL test, stopped at process exit.
    static PostgresServer server;
    return server;
}

std::string PostgresServer::run(const std::vector<std::string>& command, const std::string& what)
{
    // PostgreSQL refuses to run as root: as root, run the tools as the postgres system user.
    std::string program = command.front();
    std::vector<std::string> args(command.begin() + 1, command.end());
    if (::geteuid() == 0) {
        args.insert(args.begin(), {"-u", "postgres", "--", program});
        program = "/usr/sbin/runuser";
    }
    const ProcessResult r = runProcess(program, args);
    const std::string output = r.out + r.err;
    if (r.exitCode != 0) {
        throw std::runtime_error("PostgreSQL test server: " + what + " failed (exit " +
            std::to_string(r.exitCode) + "): " + output +
            (logFile_.empty() ? std::string() : "\nserver log:\n" + tail(logFile_)));
    }
    return output;
}

PostgresServer::PostgresServer()
{
    const std::string bin = GENU_POSTGRES_BIN_DIR;
    if (!std::filesystem::exists(bin + "/initdb") || !std::filesystem::exists(bin + "/pg_ctl")) {
        throw std::runtime_error("PostgreSQL test server: no initdb/pg_ctl in " + bin +
            " (install the postgresql package: packaging/install-deps.sh)");
    }
    std::string pattern = "/tmp/genu-pg-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error(
            "PostgreSQL test server: mkdtemp: " + std::string(std::strerror(errno)));
    }
    dir_ = pattern;
    if (::geteuid() == 0) {
        const passwd* pg = ::getpwnam("postgres");
        if (pg == nullptr) {
            throw std::runtime_error(
                "PostgreSQL test server: running as root, but there is no `postgres` system user "
                "to run the server as (install the postgresql package)");
        }
        if (::chown(dir_.c_str(), pg->pw_uid, pg->pw_gid) != 0) {
            throw std::runtime_error(
                "PostgreSQL test server: chown " + dir_ + ": " + std::strerror(errno));
        }
    }
    dataDir_ = dir_ + "/data";
    run({bin + "/initdb", "-D", dataDir_, "-U", "genu", "-A", "trust", "-E", "UTF8", "--no-locale",
            "-N"},
        "initdb");
    logFile_ = dir_ + "/server.log";
    start();
}

void PostgresServer::start()
{
    // Unix socket only (no port to collide with); fsync off: these tests check logic, not power
    // cuts.
    run({std::string(GENU_POSTGRES_BIN_DIR) + "/pg_ctl", "-D", dataDir_, "-l", logFile_, "-w", "-t",
            "60", "-o",
            "-k " + dir_ +
                " -c listen_addresses='' -c fsync=off -c full_page_writes=off -c "
                "max_connections=100",
            "start"},
        "pg_ctl start");
    running_ = true;
}

void PostgresServer::stop()
{
    if (running_) {
        run({std::string(GENU_POSTGRES_BIN_DIR) + "/pg_ctl", "-D", dataDir_, "-w", "-m",
                "immediate", "stop"},
            "pg_ctl stop");
        running_ = false;
    }
}

PostgresServer::~PostgresServer()
{
    try {
        stop();
    } catch (const std::exception&) {
        // The process is exiting; the directory is removed below either way.
    }
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
}

database::ConnectionSettings PostgresServer::createDatabase()
{
    database::ConnectionSettings admin;
    admin.driver = database::Driver::Postgresql;
    admin.host = dir_;
    admin.user = "genu";
    admin.database = "postgres";
    const std::string name =
        "genu_test_" + std::to_string(::getpid()) + "_" + std::to_string(++databases_);
    {
        database::Connection c(admin, database::OpenMode::Existing);
        c.execute(QString::fromStdString("CREATE DATABASE " + name), "creating a test database");
    }
    database::ConnectionSettings s = admin;
    s.database = name;
    return s;
}

} // namespace genu::test
