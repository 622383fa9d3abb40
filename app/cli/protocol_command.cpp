// genu-cli protocol list (cli.md "clinic data"): the shipped templates and the clinic's protocols.
#include "app/cli/clinic_access.hpp"
#include "app/cli/command.hpp"

#include "core/json/json_writer.hpp"
#include "database/json_text.hpp"

#include <cstdio>
#include <iostream>

namespace genu::cli {

namespace {

int runList(const Arguments& args)
{
    return withClinicErrors([&] {
        ClinicLogin login = openClinic(args);
        const auto protocols = login.db->protocols().list(login.actor);
        if (args.flag("json")) {
            json::JsonWriter w;
            w.beginArray();
            for (const database::ProtocolVersion& p : protocols) {
                w.beginObject();
                w.key("name").value(p.name);
                w.key("version").value(p.version);
                w.key("exercise").value(p.exercise);
                w.key("mode").value(p.mode);
                w.key("estimator").value(p.estimator);
                w.key("origin").value(
                    p.origin == database::ProtocolOrigin::Template ? "template" : "clinic");
                w.key("id").value(static_cast<long long>(p.id));
                w.key("parameters");
                database::writeJsonText(w, p.parameters);
                w.endObject();
            }
            w.endArray();
            std::cout << w.str() << "\n";
            return 0;
        }
        std::printf("%-40s %-7s %-28s %-8s %-9s %s\n", "name", "version", "exercise", "mode",
            "estimator", "origin");
        for (const database::ProtocolVersion& p : protocols) {
            std::printf("%-40s %-7d %-28s %-8s %-9s %s\n", p.name.c_str(), p.version,
                p.exercise.c_str(), p.mode.c_str(), p.estimator.c_str(),
                p.origin == database::ProtocolOrigin::Template ? "template" : "clinic");
        }
        return 0;
    });
}

} // namespace

Command protocolListCommand()
{
    return {
        {"protocol list", "list exercise protocols, newest version of each",
            clinicOptions({{"json", "",
                "JSON: [{name, version, exercise, mode, estimator, origin, id, parameters}]"}})},
        runList};
}

} // namespace genu::cli
