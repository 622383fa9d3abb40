#pragma once

// The live therapy session as the GUI sees it (clinical.md "Running a session"): the app implements
// it over the session runner (worker thread, robot backend, recorder); the GUI starts, pauses,
// stops and annotates, and once per frame takes the samples and events that arrived. Nothing here
// blocks the worker: samples come from the worker's GUI ring, and a slow GUI loses display samples
// (counted), never recorded ones.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/recorded_tracking.hpp"
#include "core/clinical/session_event.hpp"
#include "core/telemetry/sample.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace genu::ui {

// Holding: after an emergency stop; Faulted: after a fault, the supervisor holds; Held: either one
// acknowledged, the robot held where it stopped until a resume (re-planned from there) or the end.
enum class LiveState { Idle, Running, Paused, Stopping, Holding, Faulted, Held, Finished };
using clinical::AlarmPriority; // IEC 60601-1-8 colours in the view

enum class ClockMode {
    RealTime, // the worker paced by the clock (clinical use, rehearsal)
    Fast,     // the virtual clock as fast as the machine allows (tests, demonstrations)
};

struct LiveSetup {
    std::int64_t patientId = 0;
    std::int64_t protocolVersionId = 0;
    std::string side;               // left or right
    std::string estimator = "auto"; // auto, wls or rls
    bool rehearsal = false;         // on the digital twin with the patient's last leg-mass estimate
    std::optional<double> rehearsalLegMassKg;
    double rateHz = 100.0;
    ClockMode clock = ClockMode::RealTime;
};

struct PreflightCheck {
    std::string name; // "robot connected", "limits", "estimator ready", "recording ready", ...
    bool passed = false;
    std::string detail; // why it failed, or what was checked
};

struct LiveEvent {
    double t = 0.0; // session time (s)
    AlarmPriority priority = AlarmPriority::None;
    clinical::SessionEventCode code = clinical::SessionEventCode::Unspecified;
    std::string text; // for the clinician
    bool needsAcknowledgement = false;
    std::uint32_t sequence = 0; // what acknowledge() takes
};

struct LoopHealth {
    double periodMs = 0.0; // nominal
    double jitterP99Ms = 0.0;
    std::uint64_t missedDeadlines = 0;
    std::uint64_t displayDropped =
        0; // samples the GUI did not take in time (the record is complete)
};

struct LiveStatus {
    LiveState state = LiveState::Idle;
    std::optional<std::int64_t> sessionId;
    std::string estimator;       // wls or rls
    std::string estimatorReason; // e.g. "passive exercise: window least squares"
    int stage = 0;
    int stageCount = 0;
    int repetition = 0;
    int repetitions = 0;
    double elapsedS = 0.0;
    double remainingS = 0.0;
    std::array<double, 4> forceLimitN{}; // drive saturation per actuator
    clinical::LegMassScale legMass;      // thetaHat[0] -> kg for the plotted samples
    bool activeExercise = false;         // the patient works: the live view plots the effort
    // A guided active exercise: the guidance the therapist set (0..100 %), changed with
    // setGuidance; empty when the path is tracked in position.
    std::optional<double> guidancePercent;
    LoopHealth loop;
    bool recording = false;
    std::string recorderAlarm; // empty while recording is healthy
    // The leg's mass as the session weighs it (docs/leg-mass.md): weighing while the weighing phase
    // runs, then the measurement and its 95 % band, or nothing when it was not measured.
    bool weighing = false;
    bool brakes = false; // the brakes hold the platform: the hold stands still on them
    std::optional<double> legMassKg;
    std::optional<double> legMassBandKg;
    std::string legMassNote; // after the session: why the leg was not measured
    // After the session: its tracking figures over every tick, the same the review shows.
    std::optional<clinical::RecordedTracking> tracking;
};

class LiveSession {
public:
    virtual ~LiveSession() = default;

    // Checks without starting: robot connected and homed, protocol within limits for this patient,
    // estimator ready, recording ready.
    virtual std::vector<PreflightCheck> preflight(const LiveSetup& setup) = 0;
    // Starts the worker and the recorder; throws ServiceError when preflight fails or the session
    // cannot be created.
    virtual void start(const LiveSetup& setup) = 0;
    virtual void pause() = 0; // controlled hold
    virtual void resume() = 0;
    virtual void stop() = 0;          // decelerate along the path, hold, finish
    virtual void emergencyStop() = 0; // reaches the worker within one tick
    // Acknowledges the alarm; a fault whose cause has gone, or an emergency stop, becomes Held.
    // Never moves the robot.
    virtual void acknowledge(std::uint32_t sequence) = 0;
    // The leg-mass estimate back to its prior (while paused or held only; the worker refuses it
    // otherwise and says so in the events).
    virtual void resetEstimate() = 0;
    // A guided exercise's guidance, 0 (the patient leads alone) .. 100 % (the path's timing),
    // reached over about a second without a bump; ServiceError when the exercise is not guided.
    virtual void setGuidance(double percent) = 0;
    virtual void annotate(const std::string& text) = 0; // an event marker at the current time

    // GUI thread, once per frame: the samples that arrived since the last call, oldest first, at
    // most out.size() (older ones beyond that are dropped and counted in LoopHealth).
    virtual std::size_t takeSamples(std::span<telemetry::Sample> out) = 0;
    virtual std::vector<LiveEvent> takeEvents() = 0;
    virtual LiveStatus status() const = 0;

    // After the worker has come to rest (stopped, completed or faulted): joins the threads, writes
    // the summary and status; returns the recorded session's id (none for a rehearsal).
    virtual std::optional<std::int64_t> finish() = 0;
};

} // namespace genu::ui
