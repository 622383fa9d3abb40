#pragma once

#include "app/cli/arguments.hpp"
#include "app/cli/cli_error.hpp"
#include "database/clinic_database.hpp"

#include <functional>
#include <memory>
#include <string>

namespace genu::cli {

// The options every clinic-data command takes (cli.md "clinic data").
std::vector<OptionSpec> clinicOptions(std::vector<OptionSpec> more);

// --db URL as connection settings (exit 2 naming --db when malformed).
database::ConnectionSettings databaseOption(const Arguments& args);

// A password: from the environment variable ENV, else from a prompt on the terminal (echo off;
// CONFIRM asks twice), else exit 2 saying how to give one.
std::string readPassword(const char* env, const std::string& prompt, bool confirm);

// The database opened and the --user logged in (password from GENU_PASSWORD or the terminal).
struct ClinicLogin {
    std::unique_ptr<database::ClinicDatabase> db;
    database::Actor actor;
};
ClinicLogin openClinic(const Arguments& args);

// Runs BODY, turning a DatabaseError into a CliError: refused input, unknown records, missing or
// damaged files, login and permission refusals exit 2; an unreachable, locked or unwritable
// database exits 3. Validation errors name the option when there is one.
int withClinicErrors(const std::function<int()>& body);

} // namespace genu::cli
