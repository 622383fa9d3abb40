#include "app/cli/clinic_access.hpp"

#include "app/common/clinic_settings.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <termios.h>
#include <unistd.h>

namespace genu::cli {

std::vector<OptionSpec> clinicOptions(std::vector<OptionSpec> more)
{
    std::vector<OptionSpec> options{
        {"db", "URL",
            "the clinic database: a SQLite file, or "
            "postgresql://[user[:password]@]host[:port]/database[?sslmode=...] "
            "(default: database/url of Genu's settings, else $XDG_DATA_HOME/genu/genu.sqlite)"},
        {"user", "NAME", "your account (password from GENU_PASSWORD or a prompt)"},
    };
    options.insert(options.end(), more.begin(), more.end());
    return options;
}

database::ConnectionSettings databaseOption(const Arguments& args)
{
    const std::optional<std::string> given = args.value("db");
    database::ConnectionSettings settings;
    try {
        // Without --db, the database the GUI opens: the clinic's configured server or the user's
        // file.
        settings =
            database::ConnectionSettings::fromUrl(given ? *given : app::defaultDatabaseUrl());
    } catch (const database::DatabaseError& e) {
        throw badInput(std::string("--db: ") + e.what());
    } catch (const std::runtime_error& e) {
        throw badInput(std::string("no --db and no default database: ") + e.what());
    }
    if (!given && settings.driver == database::Driver::Sqlite) {
        try {
            app::createPrivateDirectory(std::filesystem::path(settings.path).parent_path());
        } catch (const std::runtime_error& e) {
            throw CliError(ExitCode::ComputationFailed, e.what());
        }
    }
    return settings;
}

std::string readPassword(const char* env, const std::string& prompt, bool confirm)
{
    if (const char* value = std::getenv(env); value != nullptr) {
        return value;
    }
    if (::isatty(STDIN_FILENO) == 0) {
        throw badInput(std::string("no password: set ") + env + " or run genu-cli on a terminal");
    }
    const auto ask = [](const std::string& text) {
        std::cerr << text << std::flush;
        termios saved{};
        const bool tty = ::tcgetattr(STDIN_FILENO, &saved) == 0;
        if (tty) {
            termios quiet = saved;
            quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
            ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet);
        }
        std::string line;
        std::getline(std::cin, line);
        if (tty) {
            ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved);
        }
        std::cerr << "\n";
        return line;
    };
    const std::string password = ask(prompt);
    if (confirm && ask("Repeat the password: ") != password) {
        throw badInput("the two passwords differ");
    }
    return password;
}

ClinicLogin openClinic(const Arguments& args)
{
    const database::ConnectionSettings settings = databaseOption(args);
    const std::string user = args.required("user");
    const std::string password =
        readPassword("GENU_PASSWORD", "Password for " + user + ": ", false);
    ClinicLogin login;
    login.db = std::make_unique<database::ClinicDatabase>(settings);
    login.actor = login.db->users().authenticate(user, password);
    return login;
}

int withClinicErrors(const std::function<int()>& body)
{
    try {
        return body();
    } catch (const database::DatabaseError& e) {
        using database::ErrorKind;
        static const std::map<std::string, std::string> kOptions{
            {"mrn", "--mrn"},
            {"given", "--given"},
            {"family", "--family"},
            {"birth", "--birth"},
            {"sex", "--sex"},
            {"side", "--side"},
            {"body_mass_kg", "--mass"},
            {"diagnosis", "--diagnosis"},
            {"diagnosis_category", "--category"},
            {"height_m", "--height"},
            {"user", "--user"},
            {"password", "password (GENU_PASSWORD)"},
            {"search", "--search"},
            {"name", "--name"},
        };
        std::string message = e.what();
        if (e.kind() == ErrorKind::Validation) {
            if (const auto it = kOptions.find(e.field()); it != kOptions.end()) {
                message = it->second + message.substr(e.field().size());
            }
        }
        switch (e.kind()) {
        case ErrorKind::Connection:
        case ErrorKind::Locked:
        case ErrorKind::ReadOnly:
        case ErrorKind::Query:
            throw CliError(ExitCode::ComputationFailed, message);
        default:
            throw badInput(message);
        }
    }
}

} // namespace genu::cli
