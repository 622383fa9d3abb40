#include "app/gui/demo_clinic.hpp"

#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"

#include <QDir>

#include <optional>
#include <stdexcept>
#include <utility>

namespace genu::gui {

namespace {

database::DatabaseOptions demoOptions()
{
    database::DatabaseOptions options;
    options.passwordCost = database::PasswordCost::Minimum; // a throw-away clinic: fast sign-ins
    return options;
}

clinical::PatientRecord patient(const char* mrn, const char* given, const char* family,
    const char* birth, const char* sex, const char* side, const char* category,
    const char* diagnosis, double massKg, double heightM, double tibiaM, double footM,
    const char* notes)
{
    clinical::PatientRecord p;
    p.mrn = mrn;
    p.givenName = given;
    p.familyName = family;
    p.birthDate = birth;
    p.sex = sex;
    p.affectedSide = side;
    p.diagnosisCategory = category;
    p.diagnosis = diagnosis;
    p.bodyMassKg = massKg;
    p.heightM = heightM;
    p.tibiaLengthM = tibiaM;
    p.footLengthM = footM;
    p.notes = notes;
    p.consent = true;
    return p;
}

} // namespace

DemoClinic::DemoClinic(DemoContent content)
    : directory_(QDir::tempPath() + QStringLiteral("/genu-demo-XXXXXX"))
{
    if (!directory_.isValid()) {
        throw std::runtime_error("cannot create a temporary directory for the demo clinic: " +
            directory_.errorString().toStdString());
    }
    settings_ = std::make_unique<QSettings>(
        directory_.filePath(QStringLiteral("Genu.conf")), QSettings::IniFormat);
    db_ = database::ClinicDatabase::initialise(
        database::ConnectionSettings::fromUrl(
            directory_.filePath(QStringLiteral("demo.sqlite")).toStdString()),
        kAdministratorName, kPassword, demoOptions());
    administrator_ = db_->users().authenticate(kAdministratorName, kPassword);
    addUsers();
    addPatients();
    if (content == DemoContent::WithSessions) {
        addSessions();
    }
}

void DemoClinic::addUsers()
{
    db_->users().createUser(administrator_, kTherapistName, clinical::Role::Therapist, kPassword);
    db_->users().createUser(administrator_, "javier.ruiz", clinical::Role::Therapist, kPassword);
    db_->users().createUser(administrator_, "research.upv", clinical::Role::Researcher, kPassword);
    therapist_ = db_->users().authenticate(kTherapistName, kPassword);
}

void DemoClinic::addPatients()
{
    const clinical::PatientRecord patients[] = {
        patient("HCV-104233", "Lucía", "Fernández Gil", "1994-03-17", "f", "right",
            "post-reconstruction", "ACL reconstruction (hamstring graft), week 6", 61.5, 1.68, 0.39,
            0.24, "Cleared for active flexion-extension."),
        patient("HCV-099871", "Marcos", "Sanchis Roig", "1988-11-02", "m", "left", "acl-deficient",
            "ACL rupture, conservative treatment; laxity follow-up", 82.0, 1.81, 0.44, 0.27, ""),
        patient("HCV-110562", "Elena", "Navarro Puig", "1971-06-25", "f", "left", "other",
            "Total knee arthroplasty, range-of-motion programme", 74.3, 1.62, 0.38, 0.24,
            "Prefers morning sessions."),
        patient("HCV-087410", "Pau", "Ortega Llorens", "2003-01-09", "m", "right",
            "post-reconstruction", "ACL reconstruction (patellar tendon graft), week 12", 70.8,
            1.77, 0.43, 0.26, ""),
        patient("HCV-120045", "Carmen", "Vidal Soler", "1965-09-30", "f", "right", "other",
            "Post-operative stiffness after tibial plateau fracture", 68.0, 1.59, 0.37, 0.23,
            "Hypertension: check before sessions."),
    };
    for (const clinical::PatientRecord& p : patients) {
        db_->patients().add(therapist_, p);
    }
}

} // namespace genu::gui

namespace genu::gui {

void DemoClinic::addSessions()
{
    // A clinic protocol beside the templates, as a clinic makes one: the flexion-extension template
    // over a shorter range for early rehabilitation. (The active exercise is a shipped template.)
    const clinical::ProtocolVersion base =
        db_->protocols().latest(therapist_, "Flexion-extension with hip flexion");
    std::optional<json::Value> stored = json::tryParse(base.parameters);
    json::Value parameters =
        stored && stored->isObject() ? std::move(*stored) : json::Value(json::Value::Object{});
    json::Value* amplitude = parameters.find("amplitude");
    if (amplitude == nullptr || !amplitude->isObject()) {
        amplitude = &parameters.set("amplitude", json::Value(json::Value::Object{}));
    }
    amplitude->set("x_m", json::Value(0.08));
    amplitude->set("z_m", json::Value(0.03));
    parameters.set("repetitions", json::Value(4));
    clinical::ProtocolVersion early = base;
    early.name = "Early flexion-extension";
    early.estimator = "auto";
    early.parameters = json::canonicalText(parameters);
    db_->protocols().save(therapist_, early);

    struct Run {
        const char* mrn;
        const char* protocol;
        const char* note;
    };
    const Run runs[] = {
        {"HCV-104233", "Early flexion-extension", "Relaxed throughout; no pain reported."},
        {"HCV-104233", "Early flexion-extension", ""},
        {"HCV-104233", "Active flexion-extension",
            "First active session: good effort in the last repetitions."},
        {"HCV-099871", "Lachman test", "Compared with the contralateral knee last week."},
        {"HCV-099871", "Early flexion-extension", ""},
        {"HCV-110562", "Early flexion-extension", "Slight discomfort at full flexion."},
        {"HCV-087410", "Active flexion-extension", ""},
    };
    for (const Run& run : runs) {
        session::SessionRunner runner(*db_, therapist_, db_->connection().settings());
        session::SessionRequest request;
        request.patientMrn = run.mrn;
        request.protocolName = run.protocol;
        request.clock = session::ClockMode::Fast;
        runner.prepare(request);
        runner.start();
        if (*run.note != '\0') {
            runner.annotate(run.note);
        }
        runner.run();
        newestSession_ = runner.finish().sessionId;
    }
}

} // namespace genu::gui
