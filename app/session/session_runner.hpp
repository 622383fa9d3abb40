#pragma once

// One therapy session, the same for `genu-cli session run` and the GUI's live view (clinical.md
// "Running a session", "Everything recorded"; architecture.md "Threads and the path of one
// sample"):
//   prepare(): the patient and the protocol version from the clinic database, the plan
//     (core/trajectory/protocol_plan.hpp), the whole-path validation with the patient's expected
//     leg on the platform (the reason when it is rejected), the estimator (chosen or auto);
//   start(): the robot backend (the digital twin: the leg of the patient's mass on the platform,
//     passive, or with a scripted voluntary effort for an active protocol; or the real robot
//     through its DAQ card, which prepare() has already opened and checked), the estimators, the
//     ControlLoop inside a SessionTickHandler, the Worker on a RealClock in its real-time thread or
//     on a VirtualClock (fast: ticked by run() in the caller's thread, or by a thread of the
//     runner), the session row with everything recorded, and the SessionRecorder draining the
//     recording ring;
//   pause/resume/stop/emergencyStop go through the worker's command ring; annotations and
//     acknowledgements to the session's events; the worker's events are logged as they arrive;
//   finish(): the worker and the recorder stopped, the status (completed, stopped, aborted) and the
//     summary JSON (metrics as in `experiment`, and the range of motion and, for a Lachman test,
//     the anterior displacement that the patient history plots: core/clinical/motion_metrics.hpp).
// A recorder alarm (database unwritable) brings the exercise to a controlled hold.
//
// Threads: every member function is for one controlling thread (the GUI's, or the CLI's main
// thread), except progress(), which any thread may call.

#include "app/session/logged_event.hpp"
#include "app/session/session_preparation.hpp"
#include "app/session/session_tick_handler.hpp"
#include "core/clinical/session_record.hpp"
#include "core/control/estimator.hpp"
#include "core/control/reduced_model.hpp"
#include "database/connection_settings.hpp"
#include "hardware/worker.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace genu::database {
class ClinicDatabase;
class SessionRecorder;
class WriteLock;
} // namespace genu::database

namespace genu::hardware {
class Clock;
class ControlLoop;
class RingSampleSource;
class DaqRig;
class RobotIo;
class SimRobot;
class Worker;
} // namespace genu::hardware

namespace genu::session {

struct SessionOutcome {
    std::optional<std::int64_t> sessionId; // none for a rehearsal
    clinical::SessionStatus status = clinical::SessionStatus::Completed;
    std::string summary; // JSON object
};

class SessionRunner {
public:
    // db and actor outlive the runner; settings open the recorder's own connection.
    SessionRunner(
        database::ClinicDatabase& db, database::Actor actor, database::ConnectionSettings settings);
    ~SessionRunner();
    SessionRunner(const SessionRunner&) = delete;
    SessionRunner& operator=(const SessionRunner&) = delete;

    // Loads and plans; throws SessionError (bad request, rejected path) or DatabaseError.
    const SessionPreparation& prepare(const SessionRequest& request);
    const SessionPreparation& preparation() const;
    bool prepared() const noexcept { return preparation_ != nullptr; }

    // Who ticks a fast session: the caller, through run() or advance() (the CLI, the campaign), or
    // a thread of the runner (the GUI). A real-time session always has the worker's own thread.
    enum class FastTicking { ByCaller, OnOwnThread };
    // Starts what prepare() planned.
    void start(FastTicking ticking = FastTicking::ByCaller);
    bool started() const noexcept { return worker_ != nullptr; }
    std::optional<std::int64_t> sessionId() const noexcept { return sessionId_; }

    // Commands through the worker's command ring; each returns the worker tick at which it was
    // queued (the command acts at that tick or the next).
    // A guided exercise's guidance (0..100 %), reached without a bump; throws std::logic_error
    // when the exercise is not guided, std::invalid_argument outside 0..100.
    std::uint64_t setGuidance(double percent);
    std::uint64_t pause();
    std::uint64_t resume();
    std::uint64_t stop();
    std::uint64_t emergencyStop();
    // The therapist's reset of the leg estimate to its prior; the worker refuses it unless holding.
    std::uint64_t resetEstimate();
    void annotate(const std::string& text);
    // Logs the alarm's acknowledgement and acknowledges it to the worker: a fault whose cause has
    // gone, or an emergency stop, becomes a hold (never a motion; resume() moves again).
    void acknowledge(std::uint32_t sequence);

    // Until the session is at rest (completed, stopped, emergency-stopped, faulted), logging events
    // and stopping at the requested duration: ticks a fast session in this thread, or waits on a
    // real-time one. When *interrupt turns true (a signal handler's flag) the session stops
    // (controlled).
    void run(const std::atomic<bool>* interrupt = nullptr);
    // Drains the worker's events into the session's events; returns them (oldest first).
    std::vector<LoggedEvent> pollEvents();
    // The GUI ring's samples since the last call (at most out.size()).
    std::size_t takeSamples(std::span<telemetry::Sample> out);
    std::uint64_t displayDropped() const noexcept;

    SessionProgress progress() const noexcept;
    bool atRest() const noexcept;
    // The recorder's alarm text, empty while it writes.
    std::string recorderAlarm() const;
    double periodSeconds() const noexcept { return period_; }
    double plannedDuration() const;
    // The exercise stage's repetitions and the number of stages, once started.
    int plannedRepetitions() const noexcept
    {
        return handler_ ? handler_->exerciseRepetitions() : 0;
    }
    int stageCount() const noexcept { return handler_ ? handler_->stageCount() : 0; }

    // Stops the worker (after a controlled stop when it still moves) and the recorder, writes the
    // status and summary. Idempotent after the first call.
    SessionOutcome finish();

    // A fast session started without a thread of its own, stepped by the caller (the fault
    // campaign): `ticks` ticks, the rings drained as run() drains them, events logged. Then, in the
    // same thread, what the twin and the controller hold (valid between advance() calls only).
    void advance(std::uint64_t ticks);
    const hardware::SimRobot* twin() const noexcept { return twin_.get(); }
    const hardware::ControlLoop* loop() const noexcept { return loop_.get(); }

private:
    std::uint64_t send(hardware::CommandType type, double guidance = 1.0);
    void tickFast(std::uint64_t ticks);
    // --fault db-unwritable: from its time on another connection holds the database's write lock.
    void injectDatabaseFaults();
    void logEvent(const LoggedEvent& event, const std::string& user);
    void stopWorker();

    database::ClinicDatabase& db_;
    database::Actor actor_;
    database::ConnectionSettings settings_;
    SessionRequest request_;
    std::unique_ptr<SessionPreparation> preparation_;
    double period_ = 0.01;

    std::unique_ptr<control::ReducedModel> model_;
    std::vector<std::unique_ptr<control::Estimator>> estimators_;
    static std::unique_ptr<hardware::DaqRig> openRobot(
        const SessionRequest& request, const model::RobotDescription& robot);

    std::unique_ptr<hardware::DaqRig> daq_;    // the real robot, opened and checked by prepare()
    std::unique_ptr<hardware::SimRobot> twin_; // else the digital twin, made by start()
    hardware::RobotIo* robot_ = nullptr;       // whichever of the two the worker drives
    std::unique_ptr<hardware::Clock> clock_;
    std::unique_ptr<hardware::ControlLoop> loop_;
    std::unique_ptr<SessionTickHandler> handler_;
    hardware::WorkerSettings workerSettings_;
    std::unique_ptr<hardware::Worker> worker_;
    std::unique_ptr<hardware::RingSampleSource> recordingSource_;
    std::unique_ptr<database::SessionRecorder> recorder_;
    std::unique_ptr<database::WriteLock> writeLock_; // an injected unwritable database
    std::optional<std::int64_t> sessionId_;

    std::uint32_t nextSequence_ = 1;
    bool realtime_ = false;
    std::thread fastThread_;
    std::atomic<bool> fastStop_{false};
    std::atomic<bool> stopRequested_{false};
    std::uint32_t nextAlarm_ = 1; // the sequence acknowledge() takes
    safety::SafetyState loggedState_ = safety::SafetyState::Idle;
    int loggedRepetitions_ = 0;
    mutable std::mutex alarmMutex_;
    std::string recorderAlarm_;
    std::vector<std::string> pendingRecorderMessages_;
    std::atomic<std::uint64_t> displayDropped_{0};
    std::optional<SessionOutcome> outcome_;
    std::vector<std::pair<double, std::string>>
        faultsSeen_; // (t, fault name) of every latched fault
};

} // namespace genu::session
