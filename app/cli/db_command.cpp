// genu-cli db init | db check | db migrate, and user add (cli.md "clinic data").
#include "app/cli/clinic_access.hpp"
#include "app/cli/command.hpp"

#include "core/json/json_writer.hpp"
#include "database/migrations.hpp"

#include <iostream>

namespace genu::cli {

namespace {

int runInit(const Arguments& args)
{
    return withClinicErrors([&] {
        const database::ConnectionSettings settings = databaseOption(args);
        const std::string admin = args.required("admin");
        database::checkUserName(admin);
        const std::string password =
            readPassword("GENU_PASSWORD", "New password for " + admin + ": ", true);
        auto db = database::ClinicDatabase::initialise(settings, admin, password);
        database::Query count(db->connection(), QStringLiteral("SELECT count(*) FROM protocols"));
        count.exec("counting protocol templates");
        count.next();
        json::JsonWriter w;
        w.beginObject();
        w.key("database").value(settings.describe());
        w.key("schema_version").value(database::schemaVersion(db->connection()));
        w.key("administrator").value(admin);
        w.key("protocol_templates").value(static_cast<long long>(count.integer(0)));
        w.endObject();
        std::cout << w.str() << "\n";
        return 0;
    });
}

int runCheck(const Arguments& args)
{
    return withClinicErrors([&] {
        ClinicLogin login = openClinic(args);
        const database::CheckReport r = login.db->check(login.actor);
        json::JsonWriter w;
        w.beginObject();
        w.key("database").value(login.db->connection().settings().describe());
        w.key("integrity").value(r.integrity);
        w.key("schema_version").value(r.schemaVersion);
        w.key("latest_schema_version").value(r.latestSchemaVersion);
        w.key("audit").beginObject();
        w.key("intact").value(r.audit.intact);
        w.key("entries").value(static_cast<long long>(r.audit.entries));
        w.key("first_bad_entry");
        if (r.audit.firstBadSeq) {
            w.value(static_cast<long long>(*r.audit.firstBadSeq));
        } else {
            w.null();
        }
        w.key("problem").value(r.audit.problem);
        w.endObject();
        w.key("interrupted_now").beginArray();
        for (const std::int64_t id : r.interruptedNow) {
            w.value(static_cast<long long>(id));
        }
        w.endArray();
        w.key("interrupted_sessions").value(static_cast<long long>(r.interruptedSessions));
        w.key("running_sessions").value(static_cast<long long>(r.runningSessions));
        w.key("users").value(static_cast<long long>(r.users));
        w.key("patients").value(static_cast<long long>(r.patients));
        w.key("sessions").value(static_cast<long long>(r.sessions));
        w.endObject();
        std::cout << w.str() << "\n";
        if (r.integrity != "ok" || !r.audit.intact) {
            std::cerr << "genu-cli db check: "
                      << (r.integrity != "ok" ? "integrity: " + r.integrity
                                              : "audit trail: " + r.audit.problem)
                      << "\n";
            return static_cast<int>(ExitCode::ComputationFailed);
        }
        return 0;
    });
}

int runMigrate(const Arguments& args)
{
    return withClinicErrors([&] {
        const database::ConnectionSettings settings = databaseOption(args);
        const std::string user = args.required("user");
        const std::string password =
            readPassword("GENU_PASSWORD", "Password for " + user + ": ", false);
        const database::MigrationReport r =
            database::ClinicDatabase::migrate(settings, user, password);
        json::JsonWriter w;
        w.beginObject();
        w.key("database").value(settings.describe());
        w.key("from").value(r.from);
        w.key("to").value(r.to);
        w.key("applied").beginArray();
        for (const int v : r.applied) {
            w.value(v);
        }
        w.endArray();
        w.key("template_versions_added").value(r.templateVersionsAdded);
        w.key("backup");
        if (r.backup.empty()) {
            w.null();
        } else {
            w.value(r.backup);
        }
        w.endObject();
        std::cout << w.str() << "\n";
        return 0;
    });
}

int runUserAdd(const Arguments& args)
{
    return withClinicErrors([&] {
        const std::string role =
            args.choice("role", {"administrator", "therapist", "researcher"}, "");
        if (role.empty()) {
            throw badInput("--role is required (administrator, therapist or researcher)");
        }
        const std::string name = args.required("name");
        ClinicLogin login = openClinic(args);
        const std::string password =
            readPassword("GENU_NEW_PASSWORD", "New password for " + name + ": ", true);
        const std::int64_t id = login.db->users().createUser(
            login.actor, name, *database::roleFromName(role), password);
        json::JsonWriter w;
        w.beginObject()
            .key("id")
            .value(static_cast<long long>(id))
            .key("name")
            .value(name)
            .key("role")
            .value(role)
            .endObject();
        std::cout << w.str() << "\n";
        return 0;
    });
}

} // namespace

Command dbInitCommand()
{
    return {{"db init",
                "create the clinic database schema and its administrator (password: GENU_PASSWORD "
                "or a prompt)",
                {{"db", "URL",
                     "the clinic database: a SQLite file (created owner-only), or postgresql://... "
                     "(default: database/url of Genu's settings, else "
                     "$XDG_DATA_HOME/genu/genu.sqlite)"},
                    {"admin", "NAME", "the administrator's account name"}}},
        runInit};
}

Command dbCheckCommand()
{
    return {
        {"db check",
            "integrity, schema version, audit-trail chain and interrupted sessions (administrator)",
            clinicOptions({})},
        runCheck};
}

Command dbMigrateCommand()
{
    return {{"db migrate", "upgrade the schema to this Genu's version (administrator)",
                clinicOptions({})},
        runMigrate};
}

Command userAddCommand()
{
    return {{"user add",
                "create an account (administrator; its password: GENU_NEW_PASSWORD or a prompt)",
                clinicOptions({{"name", "NAME", "the new account"},
                    {"role", "ROLE", "administrator, therapist or researcher"}})},
        runUserAdd};
}

} // namespace genu::cli
