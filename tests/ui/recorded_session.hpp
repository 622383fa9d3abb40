#pragma once

// A session recorded the way the session runner records it (repository row, SessionRecorder
// thread, events, finish), with samples whose every value is known (tests/support/recorded_samples:
// the force exactly what the model needs with Phi_1 1.5 kg m above the model's, so that a replayed
// estimator has something to find; the recorded estimate held at the model's value; 1 mm of
// tracking error; stage 0 for the first half and 1 after, at 100 Hz), recorded before the leg was
// weighed (no leg parameters in its estimator parameters).

#include "core/control/reduced_model.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "database/clinic_database.hpp"
#include "database/session_recorder.hpp"
#include "tests/support/recorded_samples.hpp"
#include "tests/support/session_events.hpp"
#include "tests/support/vector_sample_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace genu::test {

inline constexpr double kRecordedRateHz = 100.0;
// Phi_1 of the recorded plant above the model's (kg m).
inline constexpr double kExtraFirstMoment = 1.5;

inline std::vector<telemetry::Sample> recordedSamples(std::size_t count)
{
    const model::RobotDescription robot =
        model::parseRobotDescription(model::builtinRobotDescriptionJson());
    RecordedSamplesOptions o;
    o.extra = kExtraFirstMoment;
    o.count = count;
    o.rateHz = kRecordedRateHz;
    o.trackingErrorM = 0.001;
    o.twoStages = true;
    std::vector<telemetry::Sample> samples =
        test::recordedSamples(robot, control::ReducedModel::fromDescription(robot, 1), o);
    for (telemetry::Sample& s : samples) {
        s.sigma[0] = 0.01;
    }
    return samples;
}

// Records COUNT samples as a finished (completed) session of patient MRN; returns its id.
inline std::int64_t recordSession(database::ClinicDatabase& db, const database::Actor& therapist,
    const std::string& databasePath, const std::string& mrn, std::size_t count)
{
    clinical::PatientRecord p;
    p.mrn = mrn;
    p.givenName = "Ana";
    p.familyName = "Ruiz";
    p.birthDate = "1980-04-12";
    p.sex = "f";
    p.affectedSide = "right";
    p.bodyMassKg = 68.0;
    p.consent = true;
    const std::int64_t patientId = db.patients().add(therapist, p);
    clinical::SessionStart start;
    start.patientId = patientId;
    start.protocolVersionId = db.protocols().latest(therapist, "Tibial rotation").id;
    start.side = "right";
    start.rateHz = kRecordedRateHz;
    start.robotDescription = std::string(model::builtinRobotDescriptionJson());
    start.softwareVersion = "test";
    start.estimator = "wls";
    start.estimatorParameters = R"({"S": 400, "leg_mass_scale": {"offset": 0.5, "per_kg": 0.25}})";
    start.gains = "{}";
    const std::int64_t id = db.sessions().create(therapist, start);
    VectorSampleSource source(recordedSamples(count));
    database::SessionRecorder recorder(
        database::ConnectionSettings::fromUrl(databasePath), id, source);
    recorder.start();
    recorder.stop();
    const double half = static_cast<double>(count / 2) / kRecordedRateHz;
    db.sessions().addEvent(therapist, id,
        test::sessionEvent(half, clinical::EventKind::Stage, clinical::AlarmPriority::None,
            clinical::SessionEventCode::Stage, "stage 1"));
    db.sessions().addEvent(
        therapist, id, test::highAlarm(0.25 * half, "tracking error above 10 mm"));
    db.sessions().finish(therapist, id, clinical::SessionStatus::Completed,
        R"({"repetitions": 3, "leg_mass_kg": 4.1})");
    return id;
}

} // namespace genu::test
