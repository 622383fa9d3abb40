#pragma once

// A clinic for the session tests: a real SQLite file in a temporary directory, its administrator, a
// therapist, and patients made on demand by body mass (the leg model makes their expected leg).

#include "app/session/session_preparation.hpp"
#include "core/clinical/leg_mass_model.hpp"
#include "core/json/json_value.hpp"
#include "database/clinic_database.hpp"
#include "tests/support/temporary_directory.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace genu::test {

// A session summary's member; throws naming it when it is missing (the test fails saying which).
inline const json::Value& member(const json::Value& object, const std::string& key)
{
    const json::Value* v = object.find(key);
    if (v == nullptr) {
        throw std::runtime_error("the summary has no '" + key + "'");
    }
    return *v;
}

class TestClinic {
public:
    // busyTimeoutMs: how long a write waits for another writer's lock (0: the driver's default).
    explicit TestClinic(int busyTimeoutMs = 0)
    {
        settings_ = database::ConnectionSettings::fromUrl(dir_.file("clinic.sqlite"));
        if (busyTimeoutMs > 0) {
            settings_.busyTimeoutMs = busyTimeoutMs;
        }
        database::DatabaseOptions options;
        options.passwordCost = database::PasswordCost::Minimum;
        db_ = database::ClinicDatabase::initialise(settings_, "admin", kPassword, options);
        const database::Actor admin = db_->users().authenticate("admin", kPassword);
        db_->users().createUser(admin, "therapist", clinical::Role::Therapist, kPassword);
        therapist_ = db_->users().authenticate("therapist", kPassword);
    }

    // A rehearsal on the twin's fast clock of this protocol for a patient of bodyMassKg, stopped
    // after durationS.
    session::SessionRequest rehearsal(
        const std::string& protocol, double durationS, double bodyMassKg = 70.0)
    {
        session::SessionRequest r;
        r.patientMrn = patient(bodyMassKg);
        r.protocolName = protocol;
        r.clock = session::ClockMode::Fast;
        r.rehearsal = true;
        r.durationS = durationS;
        return r;
    }

    // The record number of a patient of this body mass (kg, rounded), added on first use.
    std::string patient(double bodyMassKg)
    {
        const double mass = std::round(bodyMassKg);
        const std::string mrn = "TEST-" + std::to_string(static_cast<long>(mass));
        try {
            db_->patients().get(therapist_, mrn);
        } catch (const database::DatabaseError&) {
            clinical::PatientRecord p;
            p.mrn = mrn;
            p.givenName = "Test";
            p.familyName = "Patient";
            p.birthDate = "1970-01-01";
            p.sex = "x";
            p.affectedSide = "right";
            p.bodyMassKg = mass;
            db_->patients().add(therapist_, p);
        }
        return mrn;
    }

    // A patient whose expected leg (the estimate's prior) is legKg / priorRatio.
    std::string patientForLeg(double legKg, double priorRatio = 1.0)
    {
        return patient(legKg / priorRatio / clinical::LegModel{}.bodyMassFraction);
    }

    database::ClinicDatabase& db() { return *db_; }
    const database::Actor& therapist() const { return therapist_; }
    const database::ConnectionSettings& settings() const { return settings_; }
    std::string file(const std::string& name) const { return dir_.file(name); }

private:
    static constexpr const char* kPassword = "session-test-password-1";
    TemporaryDirectory dir_{"genu-session-test-"};
    database::ConnectionSettings settings_;
    std::unique_ptr<database::ClinicDatabase> db_;
    database::Actor therapist_;
};

} // namespace genu::test
