#pragma once

#include "database/connection.hpp"

#include <string>
#include <vector>

namespace genu::database {

// One numbered schema migration of resources/migrations/ (see its README), with the statements for
// one driver: the common file's, then the driver file's.
struct Migration {
    int version = 0;
    std::string name;
    std::vector<std::string> statements;
};

// Every migration for DRIVER, by version (1, 2, ...). Throws std::logic_error when the compiled-in
// files are malformed (gap in the numbers, a driver file without its common file).
std::vector<Migration> migrationsFor(Driver driver);
int latestSchemaVersion();

// The version recorded in schema_version, 0 for a database without the Genu schema.
int schemaVersion(Connection& connection);

// Applies the migrations after the current version up to TARGET, each in its own transaction that
// also records its version; returns the versions applied. Throws SchemaTooNew when the database is
// newer than this program, and leaves the database at the last migration that succeeded.
std::vector<int> migrate(Connection& connection, int target);

// Splits a migration file into statements (rules in resources/migrations/README.md).
std::vector<std::string> splitStatements(const std::string& text);

} // namespace genu::database
