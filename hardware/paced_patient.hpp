#pragma once

// The twin's patient who leads (a guided exercise, core/trajectory/path_guidance.hpp): the leg
// moved along the protocol's path at a pace of its own, as a person does who was shown the
// motion. An intent runs along the path at `speed` of the platform's centre, reached over
// kAccelerationSeconds from rest (in the path's planned holds it rests for the protocol's time, as
// told), and the patient pulls the leg towards
// it with a human's stiffness, damping and persistence (an integral over kIntegralSeconds, so
// that static friction does not stop the leg short), as forces at the actuators (capped at
// forceMax). The intent waits for a leg that lags it by more than kWaitFrom. What
// the intent does past `turnAt` (path time) is the behaviour: go on, stop there, or go back along
// the path. The forces are the truth an effort estimate and the transparency of guidance 0 % are
// measured against.
// The patient leads only while the exercise runs, as a therapist tells a patient to (the alarm
// banner, a pause, a word): told that it does not (setExerciseRuns(false): a pause, a stop, an
// alarm's hold, the re-planned move of a resume), the patient pushes on for kReactionSeconds,
// lets go over kRelaxSeconds, and once told it runs again leads afresh from where the leg is.
// Without it the twin's patient pushed every hold with its persistence's whole 400 N per
// actuator (more than the outer drives' 142 N) and walked a held platform 5-45 mm away.

#include "core/model/robot_description.hpp"
#include "core/trajectory/motion_profile.hpp"

#include <cstdint>

namespace genu::hardware {

enum class PacedIntent : std::uint8_t {
    Leading,   // along the path at the pace, to its end
    Stopping,  // leading, then standing still from turnAt on
    Returning, // leading, then back along the path from turnAt on (pushing backwards)
};

struct PacedPatientSettings {
    const trajectory::Trajectory* path = nullptr; // none: no such patient; outlives the twin
    PacedIntent intent = PacedIntent::Leading;
    double start = 0.0;    // s of twin time the patient starts leading
    double pathTime = 0.0; // s of path time about where the leg is then (the intent starts at the
                           // closest point of the path within kSearchSeconds of it)
    double speed = 0.02;   // m/s of the centre in x-z
    double turnAt = -1.0;  // s of path time where Stopping and Returning begin; < 0: never
    double stiffness = 20000.0; // N/m per actuator
    double damping = 1500.0;    // N s/m per actuator
    double forceMax = 400.0;    // N per actuator (a leg press reaches several times that)
    // N, > 0: the patient presses along the path with this force at the platform's centre (the
    // least actuator forces that make it), ramped in as the intent leaves rest and out as the path
    // slows to a turn, instead of pulling the leg towards its intent: an isokinetic test's
    // patient, whose effort at the set speed is known. The intent then is where the leg is on the
    // path, and tells the direction.
    double pressForce = 0.0;
};

class PacedPatient {
public:
    static constexpr double kSearchSeconds = 1.5;
    // The fastest the intent runs through the path's time where the path barely moves (times its
    // pace).
    static constexpr double kMaximumRate = 5.0;
    // From rest to the pace (s): a person starts a stroke gently.
    static constexpr double kAccelerationSeconds = 0.5;
    static constexpr double kIntegralSeconds = 0.5;
    // The intent slows from kWaitFrom of lag (m, actuator space) and stands at kWaitFull.
    static constexpr double kWaitFrom = 0.002;
    static constexpr double kWaitFull = 0.005;
    // s from being told the exercise does not run to letting go (a person's reaction), and of the
    // letting go.
    static constexpr double kReactionSeconds = 0.4;
    static constexpr double kRelaxSeconds = 0.3;
    // m/s of the centre at the path's pace below which a pressing patient's force fades out (a
    // stroke's end, where the path turns).
    static constexpr double kPressFadeSpeed = 0.005;

    PacedPatient(const model::Geometry& geometry, const PacedPatientSettings& settings) noexcept;

    void restart() noexcept;
    // One physics step of h (s) at twin time t with the leg at q, q_dot: the patient's forces at
    // the actuators (N). Thread: real-time (no alloc, no lock, no throw).
    const model::ActuatorVector& step(double t, double h, const model::ActuatorVector& q,
        const model::ActuatorVector& qDot) noexcept;

    // Whether the exercise runs (true until told otherwise). Thread: real-time.
    void setExerciseRuns(bool runs) noexcept;

    const model::ActuatorVector& force() const noexcept { return force_; }
    bool active() const noexcept { return settings_.path != nullptr && started_; }
    double intentTime() const noexcept { return intent_; } // s of path time

private:
    void findIntent(const model::ActuatorVector& q) noexcept;
    void press(
        const model::ActuatorVector& q, const model::ActuatorVector& qDot, double h) noexcept;

    model::Geometry geometry_;
    PacedPatientSettings settings_;
    bool started_ = false;
    bool turned_ = false; // the intent reached turnAt
    double intent_ = 0.0;
    double pace_ = 0.0; // m/s now, towards settings_.speed
    bool runs_ = true;
    double stoppedFor_ = 0.0; // s since told the exercise does not run
    model::ActuatorVector relaxFrom_ = model::ActuatorVector::Zero(); // N, when letting go
    model::ActuatorVector integral_ = model::ActuatorVector::Zero();  // m s
    model::ActuatorVector force_ = model::ActuatorVector::Zero();
};

} // namespace genu::hardware
