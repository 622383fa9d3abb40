#include "app/session/session_runner.hpp"

#include "app/session/estimator_set.hpp"
#include "app/session/event_text.hpp"
#include "app/session/session_record_json.hpp"
#include "app/session/twin_settings.hpp"
#include "core/model/robot_description_loader.hpp"
#include "database/clinic_database.hpp"
#include "database/database_error.hpp"
#include "database/session_recorder.hpp"
#include "database/write_lock.hpp"
#include "hardware/clock.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/daq/daq_rig.hpp"
#include "hardware/ring_sample_source.hpp"
#include "hardware/sim_robot.hpp"
#include "hardware/thread_name.hpp"
#include "hardware/worker.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#ifndef GENU_SESSION_VERSION
#define GENU_SESSION_VERSION "unknown"
#endif

namespace genu::session {

namespace {

using clinical::SessionStatus;
using safety::SafetyState;

// The supervisor's defaults for the believed robot, with the plan's guidance when it is guided.
safety::SupervisorSettings supervisorSettings(const SessionPreparation& p)
{
    safety::SupervisorSettings s = safety::defaultSupervisorSettings(p.robot);
    if (p.plan.guidance) {
        s.guidance.enabled = true;
        s.guidance.guidance = p.plan.guidance->guidance;
        s.guidance.corridorHalfWidth = p.plan.guidance->corridorHalfWidth;
        s.guidance.isokineticSpeed = p.plan.guidance->isokineticSpeed;
        s.guidance.resistanceN = p.plan.guidance->resistanceN;
    }
    return s;
}

constexpr std::uint64_t kFastTicksPerPoll = 50;
// run(), with nobody at the controls: how long a hold for an unwritable database may last (s).
constexpr double kHeadlessRecordingHoldS = 10.0;
// Nothing moves and nothing will until someone acts: a headless run ends here, a session may.
bool restState(SafetyState s) noexcept
{
    return s == SafetyState::Completed || s == SafetyState::Stopped ||
        s == SafetyState::EmergencyStopped || s == SafetyState::Fault || s == SafetyState::Held;
}

// At rest for good: the exercise is over, only a new start would move it.
bool finalState(SafetyState s) noexcept
{
    return s == SafetyState::Completed || s == SafetyState::Stopped;
}

} // namespace

SessionRunner::SessionRunner(
    database::ClinicDatabase& db, database::Actor actor, database::ConnectionSettings settings)
    : db_(db), actor_(std::move(actor)), settings_(std::move(settings))
{
}

SessionRunner::~SessionRunner()
{
    fastStop_.store(true, std::memory_order_release);
    if (fastThread_.joinable()) {
        fastThread_.join();
    }
    stopWorker();
    if (recorder_) {
        recorder_->stop();
    }
}

const SessionPreparation& SessionRunner::preparation() const
{
    if (!preparation_) {
        throw std::logic_error("session runner: prepare() first");
    }
    return *preparation_;
}

const SessionPreparation& SessionRunner::prepare(const SessionRequest& request)
{
    if (worker_) {
        throw std::logic_error("session runner: a session is already running");
    }
    std::unique_ptr<SessionPreparation> p = prepareSession(db_, actor_, request);
    daq_.reset();
    if (!request.daqConfiguration.empty() && !request.rehearsal) {
        daq_ = openRobot(request, p->robot);
    }
    request_ = request;
    period_ = 1.0 / request.rateHz;
    preparation_ = std::move(p);
    return *preparation_;
}

std::unique_ptr<hardware::DaqRig> SessionRunner::openRobot(
    const SessionRequest& request, const model::RobotDescription& robot)
{
    // Before anything is recorded: a card that is missing, busy or wired otherwise than the
    // configuration says stops the session here, with the device, subdevice and channel named.
    if (request.clock != ClockMode::RealTime) {
        throw SessionError("robot", "the real robot runs on the real clock only");
    }
    try {
        auto rig = std::make_unique<hardware::DaqRig>(
            hardware::readDaqConfiguration(request.daqConfiguration), robot.drives);
        rig->robot().configure(1.0 / request.rateHz);
        return rig;
    } catch (const hardware::RobotIoError& e) {
        throw SessionError("robot", std::string("no usable DAQ card: ") + e.what());
    }
}

double SessionRunner::plannedDuration() const { return preparation().plan.trajectory.duration(); }

void SessionRunner::start(FastTicking ticking)
{
    const SessionPreparation& p = preparation();
    if (worker_) {
        throw std::logic_error("session runner: already started");
    }
    // The estimate starts from the leg expected for this patient: the compensation carries it from
    // the first tick (a heavy leg left to the estimator to find would fall on the drives).
    control::LegLoad prior;
    prior.mass = p.expectedLegMassKg;
    prior.centreOfMass = p.legModel.centreOfMass;
    model_ = std::make_unique<control::ReducedModel>(
        control::ReducedModel::forLeg(p.robot, p.leg.parameters, prior));
    estimators_ = makeEstimators(p, model_->initialEstimate());

    hardware::SimRobotSettings twin = twinSettings(p, request_.rateHz);
    workerSettings_ = hardware::WorkerSettings{};
    workerSettings_.periodSeconds = period_;
    workerSettings_.guiRingCapacity = 4096;
    try {
        hardware::applyInjectedFaults(request_.faults, twin, workerSettings_);
    } catch (const std::invalid_argument& e) {
        throw SessionError("fault", e.what());
    }
    realtime_ = request_.clock == ClockMode::RealTime;
    if (realtime_) {
        clock_ = std::make_unique<hardware::RealClock>();
    } else {
        clock_ = std::make_unique<hardware::VirtualClock>();
    }
    // The twin's physics follows the clock, real or virtual: a stalled tick (a real one, or one
    // injected, when the virtual clock jumps) finds it where a robot would be after the stall.
    twin.clock = clock_.get();
    if (daq_) {
        try {
            daq_->robot().activate();
        } catch (const hardware::RobotIoError& e) {
            throw SessionError(
                "robot", std::string("the DAQ card refused the drives: ") + e.what());
        }
        robot_ = &daq_->robot();
    } else {
        twin_ = std::make_unique<hardware::SimRobot>(std::move(twin));
        twin_->configure(period_);
        twin_->activate();
        robot_ = twin_.get();
    }

    std::vector<control::Estimator*> estimators;
    for (const auto& e : estimators_) {
        estimators.push_back(e.get());
    }
    loop_ = std::make_unique<hardware::ControlLoop>(
        p.robot, *model_, p.control, estimators, supervisorSettings(p), p.plan.trajectory, period_);
    loop_->weighLegUntil(p.weighingEnd);
    loop_->learnOnlyWhileWeighing(p.plan.mode == trajectory::ExerciseMode::Active);
    loop_->carryLeg(clinical::legBody(p.legModel, p.expectedLegMassKg));
    handler_ =
        std::make_unique<SessionTickHandler>(*loop_, p.plan.trajectory, period_, p.legMassScale);
    handler_->tellPatientOf(twin_.get());
    if (request_.durationS) {
        handler_->stopAt(*request_.durationS);
    }
    worker_ = std::make_unique<hardware::Worker>(*robot_, *clock_, *handler_, workerSettings_);

    if (!request_.rehearsal) {
        clinical::SessionStart start;
        start.patientId = p.patient.id;
        start.protocolVersionId = p.protocol.id;
        start.side = p.side;
        start.rateHz = request_.rateHz;
        start.robotDescription = model::robotDescriptionToJson(p.robot);
        start.softwareVersion = std::string("genu ") + GENU_SESSION_VERSION;
        start.estimator = trajectory::plannedEstimatorName(p.plan.estimator.kind);
        start.estimatorParameters =
            estimatorParametersJson(p, *model_, daq_ != nullptr, request_.clock);
        start.gains = gainsJson(p.control);
        sessionId_ = db_.sessions().create(actor_, start);
        recordingSource_ = std::make_unique<hardware::RingSampleSource>(worker_->recordedSamples());
        database::RecorderOptions options;
        if (!realtime_) {
            // The virtual clock outruns the wall clock: drain more often so that the ring never
            // nears the hold margin.
            options.period = std::chrono::milliseconds(20);
        }
        recorder_ = std::make_unique<database::SessionRecorder>(
            settings_, *sessionId_, *recordingSource_, options);
        recorder_->setAlarmHandler([this](const std::string& message) {
            handler_->setRecorderAlarm(!message.empty());
            std::lock_guard<std::mutex> lock(alarmMutex_);
            recorderAlarm_ = message;
            pendingRecorderMessages_.push_back(message);
        });
        recorder_->start();
        LoggedEvent started;
        started.code = clinical::SessionEventCode::SessionStarted;
        started.text = "session started: " + p.protocol.name + " v" +
            std::to_string(p.protocol.version) + ", " + p.side + " side, " +
            p.plan.estimator.reason + ", leg " + decimal(p.legMassKg, 1) + " kg, on " +
            (daq_ ? "the robot (DAQ)" : "the digital twin") + ", " + decimal(request_.rateHz, 0) +
            " Hz";
        logEvent(started, actor_.name);
    }

    send(hardware::CommandType::Start);
    if (realtime_) {
        worker_->start(hardware::RealtimeOptions{});
    } else {
        worker_->begin();
        if (ticking == FastTicking::OnOwnThread) {
            fastThread_ = std::thread([this] {
                const hardware::ScopedThreadName name(
                    hardware::kRealtimeThreadName); // it runs the ticks
                while (!fastStop_.load(std::memory_order_acquire)) {
                    const SafetyState state = handler_->progress().state;
                    if (finalState(state)) {
                        std::this_thread::sleep_for(std::chrono::milliseconds(5));
                        continue;
                    }
                    if (restState(state)) {
                        // Holding for the therapist (a fault, an emergency stop, an acknowledged
                        // one): the loop goes on holding the leg at the wall clock's pace.
                        tickFast(1);
                        std::this_thread::sleep_for(
                            std::chrono::microseconds(static_cast<long>(period_ * 1e6)));
                        continue;
                    }
                    tickFast(kFastTicksPerPoll);
                }
            });
        }
    }
}

std::uint64_t SessionRunner::send(hardware::CommandType type, double guidance)
{
    if (!worker_) {
        throw std::logic_error("session runner: not started");
    }
    hardware::Command c;
    c.type = type;
    c.guidance = guidance;
    c.sequence = nextSequence_++;
    const std::uint64_t tick = worker_->ticks();
    if (!worker_->commands().push(c)) {
        throw std::runtime_error("session runner: the worker's command queue is full");
    }
    if (type == hardware::CommandType::Stop || type == hardware::CommandType::EmergencyStop) {
        stopRequested_.store(true, std::memory_order_release);
    }
    return tick;
}

std::uint64_t SessionRunner::setGuidance(double percent)
{
    if (!preparation_ || !preparation_->plan.guidance) {
        throw std::logic_error("session runner: the exercise is not guided");
    }
    if (!(percent >= 0.0 && percent <= 100.0)) {
        throw std::invalid_argument("session runner: the guidance must lie in [0, 100] %");
    }
    return send(hardware::CommandType::SetGuidance, percent / 100.0);
}

std::uint64_t SessionRunner::pause() { return send(hardware::CommandType::Pause); }

std::uint64_t SessionRunner::resume() { return send(hardware::CommandType::Resume); }

std::uint64_t SessionRunner::stop() { return send(hardware::CommandType::Stop); }

std::uint64_t SessionRunner::emergencyStop() { return send(hardware::CommandType::EmergencyStop); }

std::uint64_t SessionRunner::resetEstimate() { return send(hardware::CommandType::ResetEstimate); }

void SessionRunner::annotate(const std::string& text)
{
    LoggedEvent e;
    e.t = handler_ ? handler_->progress().t : 0.0;
    e.tick = handler_ ? handler_->progress().tick : 0;
    e.kind = clinical::EventKind::Annotation;
    e.code = clinical::SessionEventCode::Annotation;
    e.text = text;
    logEvent(e, actor_.name);
}

void SessionRunner::acknowledge(std::uint32_t sequence)
{
    // The worker clears the latches whose cause has gone; a fault or an emergency stop becomes a
    // hold. Nothing moves: moving again is resume().
    send(hardware::CommandType::Acknowledge);
    LoggedEvent e;
    e.t = handler_ ? handler_->progress().t : 0.0;
    e.code = clinical::SessionEventCode::Acknowledged;
    e.value = sequence;
    e.text = "alarm #" + std::to_string(sequence) + " acknowledged by " + actor_.name;
    logEvent(e, actor_.name);
}

void SessionRunner::logEvent(const LoggedEvent& event, const std::string&)
{
    if (!sessionId_) {
        return;
    }
    try {
        clinical::SessionEvent recorded;
        recorded.t = std::max(0.0, event.t);
        recorded.kind = event.kind;
        recorded.priority = event.priority;
        recorded.code = event.code;
        recorded.value = event.value;
        recorded.text = event.text;
        db_.sessions().addEvent(actor_, *sessionId_, recorded);
    } catch (const database::DatabaseError&) {
        // The database is unwritable: the recorder has raised the alarm and the exercise holds;
        // the event stays in the session's summary (alarms) and in the GUI's list.
    }
}

void SessionRunner::tickFast(std::uint64_t ticks)
{
    hardware::RingConsumer<telemetry::Sample> recorded = worker_->recordedSamples();
    if (recorder_) {
        // The recorder drains on its own period (into memory while the database refuses writes):
        // wait for it rather than outrun it, which would fill the ring and lose samples that real
        // time would never produce that fast.
        while (recorded.size() > recorded.capacity() / 2 &&
            !fastStop_.load(std::memory_order_acquire)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    } else {
        recorded.discard();
    }
    worker_->runTicks(ticks);
}

void SessionRunner::injectDatabaseFaults()
{
    for (const hardware::InjectedFault& f : request_.faults) {
        if (f.kind == hardware::InjectedFaultKind::DatabaseUnwritable && !writeLock_ &&
            handler_->progress().t >= f.at) {
            writeLock_ = std::make_unique<database::WriteLock>(settings_);
            writeLock_->acquire();
        }
    }
}

SessionProgress SessionRunner::progress() const noexcept
{
    return handler_ ? handler_->progress() : SessionProgress{};
}

bool SessionRunner::atRest() const noexcept
{
    if (!handler_) {
        return false;
    }
    const SessionProgress p = handler_->progress();
    // A stop that arrived before the exercise began leaves the supervisor idle.
    return restState(p.state) ||
        (p.state == SafetyState::Idle && stopRequested_.load(std::memory_order_acquire) &&
            p.tick > 2);
}

std::string SessionRunner::recorderAlarm() const
{
    std::lock_guard<std::mutex> lock(alarmMutex_);
    return recorderAlarm_;
}

void SessionRunner::advance(std::uint64_t ticks)
{
    if (!worker_ || realtime_ || fastThread_.joinable()) {
        throw std::logic_error(
            "session runner: advance() is for a fast session ticked by its caller");
    }
    const hardware::ScopedThreadName name(hardware::kRealtimeThreadName);
    for (std::uint64_t k = 0; k < ticks; ++k) {
        tickFast(1);
    }
    pollEvents();
    injectDatabaseFaults();
}

void SessionRunner::run(const std::atomic<bool>* interrupt)
{
    if (!worker_) {
        throw std::logic_error("session runner: not started");
    }
    const bool ticking = !realtime_ && !fastThread_.joinable();
    // The caller's thread runs the ticks of a fast session: named as the worker's own would be.
    std::optional<hardware::ScopedThreadName> name;
    if (ticking) {
        name.emplace(hardware::kRealtimeThreadName);
    }
    double recordingHoldSince = std::numeric_limits<double>::quiet_NaN(); // NaN: no recording hold
    while (!atRest()) {
        if (ticking) {
            tickFast(kFastTicksPerPoll);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        pollEvents();
        injectDatabaseFaults();
        const SessionProgress now = handler_->progress();
        if (interrupt != nullptr && interrupt->load(std::memory_order_acquire) &&
            !stopRequested_.load(std::memory_order_acquire)) {
            stop();
        }
        // Headless, nobody can mend the database: a recording hold that lasts ends the session.
        if (now.holdingForRecording && now.state == SafetyState::Paused) {
            if (std::isnan(recordingHoldSince)) {
                recordingHoldSince = now.t;
            }
            if (now.t - recordingHoldSince >= kHeadlessRecordingHoldS &&
                !stopRequested_.load(std::memory_order_acquire)) {
                stop();
            }
        } else {
            recordingHoldSince = std::numeric_limits<double>::quiet_NaN();
        }
    }
    pollEvents();
}

std::vector<LoggedEvent> SessionRunner::pollEvents()
{
    std::vector<LoggedEvent> out;
    if (!worker_) {
        return out;
    }
    const SessionPreparation& p = *preparation_;
    if (realtime_ && !recorder_) {
        worker_->recordedSamples().discard();
    }
    hardware::Event event;
    while (worker_->events().pop(event)) {
        LoggedEvent e = loggedWorkerEvent(event, p.plan.type);
        if (event.code == hardware::EventCode::SafetyLimit) {
            faultsSeen_.push_back(
                {event.t, safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value))});
        }
        e.sequence = e.kind == clinical::EventKind::Alarm ? nextAlarm_++ : event.sequence;
        out.push_back(e);
    }
    std::vector<std::string> recorderMessages;
    {
        std::lock_guard<std::mutex> lock(alarmMutex_);
        recorderMessages.swap(pendingRecorderMessages_);
    }
    const SessionProgress now = handler_->progress();
    for (const std::string& message : recorderMessages) {
        LoggedEvent e;
        e.t = now.t;
        e.tick = now.tick;
        e.kind = message.empty() ? clinical::EventKind::Event : clinical::EventKind::Alarm;
        e.priority =
            message.empty() ? clinical::AlarmPriority::None : clinical::AlarmPriority::High;
        e.code = message.empty() ? clinical::SessionEventCode::RecorderRecovered
                                 : clinical::SessionEventCode::RecorderAlarm;
        e.text = message.empty() ? "the recorder writes again; resume when ready"
                                 : "recording failed: " + message + "; the exercise holds";
        e.sequence = message.empty() ? 0 : nextAlarm_++;
        out.push_back(e);
    }
    if (now.state != loggedState_) {
        loggedState_ = now.state;
        LoggedEvent e;
        e.t = now.t;
        e.tick = now.tick;
        e.code = clinical::SessionEventCode::StateChanged;
        e.value = static_cast<std::int64_t>(now.state);
        e.text = stateText(now.state);
        out.push_back(e);
    }
    if (now.completedRepetitions > loggedRepetitions_) {
        loggedRepetitions_ = now.completedRepetitions;
        LoggedEvent e;
        e.t = now.t;
        e.tick = now.tick;
        e.code = clinical::SessionEventCode::Repetition;
        e.value = now.completedRepetitions;
        e.plannedRepetitions = handler_->exerciseRepetitions();
        e.text = "repetition " + std::to_string(now.completedRepetitions) + " of " +
            std::to_string(handler_->exerciseRepetitions()) + " completed";
        out.push_back(e);
    }
    for (const LoggedEvent& e : out) {
        logEvent(e, {});
    }
    return out;
}

std::size_t SessionRunner::takeSamples(std::span<telemetry::Sample> out)
{
    if (!worker_) {
        return 0;
    }
    hardware::RingConsumer<telemetry::Sample> ring = worker_->guiSamples();
    // Only the newest out.size() are shown: older ones are display losses (the record is whole).
    telemetry::Sample discarded;
    while (ring.size() > out.size()) {
        if (!ring.pop(discarded)) {
            break;
        }
        displayDropped_.fetch_add(1, std::memory_order_relaxed);
    }
    return ring.popInto(out);
}

std::uint64_t SessionRunner::displayDropped() const noexcept
{
    const std::uint64_t ringDropped =
        worker_ ? static_cast<std::uint64_t>(worker_->guiSamples().dropped()) : 0;
    return displayDropped_.load(std::memory_order_relaxed) + ringDropped;
}

void SessionRunner::stopWorker()
{
    if (worker_ && realtime_) {
        worker_->stop();
    }
}

SessionOutcome SessionRunner::finish()
{
    if (outcome_) {
        return *outcome_;
    }
    if (!worker_) {
        throw std::logic_error("session runner: not started");
    }
    if (!atRest()) {
        if (!stopRequested_.load(std::memory_order_acquire)) {
            send(hardware::CommandType::Stop);
        }
        if (fastThread_.joinable() || realtime_) {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
            while (!atRest() && std::chrono::steady_clock::now() < deadline) {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        } else {
            const auto maxTicks = static_cast<std::uint64_t>(60.0 / period_);
            for (std::uint64_t k = 0; k < maxTicks && !atRest(); k += kFastTicksPerPoll) {
                tickFast(kFastTicksPerPoll);
            }
        }
    }
    fastStop_.store(true, std::memory_order_release);
    if (fastThread_.joinable()) {
        fastThread_.join();
    }
    stopWorker();
    pollEvents();
    // An injected unwritable database is writable again for the session's own last rows.
    writeLock_.reset();

    const SafetyState state = handler_->progress().state;
    SessionStatus status = SessionStatus::Stopped;
    if (state == SafetyState::Completed) {
        status = SessionStatus::Completed;
    } else if (state == SafetyState::EmergencyStopped || state == SafetyState::EmergencyStopping ||
        state == SafetyState::Fault || handler_->progress().emergency) {
        status = SessionStatus::Aborted;
    }
    SessionOutcome outcome;
    outcome.status = status;
    outcome.sessionId = sessionId_;
    if (recorder_) {
        recorder_->stop();
    }
    const std::string alarm = recorderAlarm();
    outcome.summary =
        summaryJson({*preparation_, *handler_, *model_, *loop_, *worker_, recorder_.get(),
            sessionId_, status, period_, realtime_, daq_ != nullptr, alarm, faultsSeen_});
    if (sessionId_) {
        db_.sessions().finish(actor_, *sessionId_, status, outcome.summary);
    }
    outcome_ = outcome;
    return outcome;
}

} // namespace genu::session
