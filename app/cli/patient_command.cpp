// genu-cli patient add | patient list (cli.md "clinic data").
#include "app/cli/clinic_access.hpp"
#include "app/cli/command.hpp"

#include "core/json/json_writer.hpp"

#include <cstdio>
#include <iostream>

namespace genu::cli {

namespace {

int runAdd(const Arguments& args)
{
    return withClinicErrors([&] {
        database::PatientRecord p;
        p.mrn = args.required("mrn");
        p.givenName = args.required("given");
        p.familyName = args.required("family");
        p.birthDate = args.required("birth");
        p.sex = args.choice("sex", {"f", "m", "x"}, "");
        if (p.sex.empty()) {
            throw badInput("missing option --sex (f, m or x)");
        }
        p.affectedSide = args.choice("side", {"left", "right"}, "");
        if (p.affectedSide.empty()) {
            throw badInput("missing option --side (left or right)");
        }
        p.diagnosis = args.valueOr("diagnosis", "");
        p.diagnosisCategory =
            args.choice("category", {"acl-deficient", "post-reconstruction", "other"}, "other");
        p.bodyMassKg = args.number("mass");
        p.heightM = args.number("height");
        p.tibiaLengthM = args.number("tibia");
        p.footLengthM = args.number("foot");
        p.notes = args.valueOr("notes", "");
        p.consent = args.flag("consent");
        ClinicLogin login = openClinic(args);
        const std::int64_t id = login.db->patients().add(login.actor, p);
        json::JsonWriter w;
        w.beginObject()
            .key("id")
            .value(static_cast<long long>(id))
            .key("mrn")
            .value(p.mrn)
            .endObject();
        std::cout << w.str() << "\n";
        return 0;
    });
}

void optional(json::JsonWriter& w, const char* key, const std::optional<double>& v)
{
    w.key(key);
    if (v) {
        w.value(*v);
    } else {
        w.null();
    }
}

int runList(const Arguments& args)
{
    return withClinicErrors([&] {
        ClinicLogin login = openClinic(args);
        const auto patients = login.db->patients().search(
            login.actor, {args.valueOr("search", ""), args.flag("archived")});
        if (args.flag("json")) {
            json::JsonWriter w;
            w.beginArray();
            for (const database::PatientRecord& p : patients) {
                w.beginObject();
                w.key("mrn").value(p.mrn);
                w.key("given").value(p.givenName);
                w.key("family").value(p.familyName);
                w.key("birth").value(p.birthDate);
                w.key("sex").value(p.sex);
                w.key("side").value(p.affectedSide);
                w.key("diagnosis").value(p.diagnosis);
                w.key("diagnosis_category").value(p.diagnosisCategory);
                optional(w, "mass_kg", p.bodyMassKg);
                optional(w, "height_m", p.heightM);
                optional(w, "tibia_length_m", p.tibiaLengthM);
                optional(w, "foot_length_m", p.footLengthM);
                w.key("consent").value(p.consent);
                w.key("archived").value(p.archived);
                w.endObject();
            }
            w.endArray();
            std::cout << w.str() << "\n";
            return 0;
        }
        std::printf("%-16s %-20s %-20s %-10s %-3s %-5s %s\n", "mrn", "family", "given", "birth",
            "sex", "side", "mass_kg");
        for (const database::PatientRecord& p : patients) {
            std::printf("%-16s %-20s %-20s %-10s %-3s %-5s %s%s\n", p.mrn.c_str(),
                p.familyName.c_str(), p.givenName.c_str(), p.birthDate.c_str(), p.sex.c_str(),
                p.affectedSide.c_str(), p.bodyMassKg ? std::to_string(*p.bodyMassKg).c_str() : "-",
                p.archived ? "  (archived)" : "");
        }
        return 0;
    });
}

} // namespace

Command patientAddCommand()
{
    return {
        {"patient add", "add a patient (therapist)",
            clinicOptions({{"mrn", "MRN", "medical record number (unique)"},
                {"given", "NAME", "given name"}, {"family", "NAME", "family name"},
                {"birth", "YYYY-MM-DD", "birth date"}, {"sex", "f|m|x", "sex"},
                {"side", "left|right", "affected side"}, {"mass", "KG", "body mass, 20-250 kg"},
                {"height", "M", "height (m)"}, {"tibia", "M", "tibia length (m)"},
                {"foot", "M", "foot length (m)"}, {"diagnosis", "TEXT", "diagnosis (free text)"},
                {"category", "CATEGORY", "acl-deficient, post-reconstruction or other (default)"},
                {"notes", "TEXT", "notes"}, {"consent", "", "the patient consented to data use"}})},
        runAdd};
}

Command patientListCommand()
{
    return {{"patient list", "list patients (researchers see pseudonyms)",
                clinicOptions(
                    {{"search", "TEXT", "only patients whose record number or names contain TEXT"},
                        {"archived", "", "include archived patients"},
                        {"json", "", "JSON: [{mrn, given, family, birth, side, ...}]"}})},
        runList};
}

} // namespace genu::cli
