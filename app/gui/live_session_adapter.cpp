#include "app/gui/live_session_adapter.hpp"

#include "app/gui/live_event_text.hpp"
#include "app/gui/service_call.hpp"
#include "core/clinical/leg_mass_measurement.hpp"
#include "core/clinical/recorded_leg_mass.hpp"
#include "core/clinical/recorded_tracking.hpp"
#include "database/session_recorder.hpp"

#include <QCoreApplication>

#include <algorithm>

namespace genu::gui {

namespace {

using safety::SafetyState;

// The pre-flight table is read in the clinic's language (the context lupdate files it under).
std::string translated(const char* text)
{
    return QCoreApplication::translate("genu::gui::WorkerLiveSession", text).toStdString();
}

std::string translated(const char* text, const std::string& argument)
{
    return QCoreApplication::translate("genu::gui::WorkerLiveSession", text)
        .arg(QString::fromStdString(argument))
        .toStdString();
}

ui::LiveState liveState(SafetyState s)
{
    switch (s) {
    case SafetyState::Idle:
        return ui::LiveState::Idle;
    case SafetyState::Transferring:
    case SafetyState::Running:
        return ui::LiveState::Running;
    case SafetyState::Pausing:
    case SafetyState::Paused:
        return ui::LiveState::Paused;
    case SafetyState::Stopping:
    case SafetyState::EmergencyStopping:
        return ui::LiveState::Stopping;
    case SafetyState::EmergencyStopped:
        return ui::LiveState::Holding;
    case SafetyState::Fault:
        return ui::LiveState::Faulted;
    case SafetyState::Held:
        return ui::LiveState::Held;
    // A stop finishes the session (LiveSession::stop); so does the protocol's end.
    case SafetyState::Stopped:
    case SafetyState::Completed:
        return ui::LiveState::Finished;
    }
    return ui::LiveState::Idle;
}

} // namespace

WorkerLiveSession::WorkerLiveSession(database::ClinicDatabase& db, const SignedInActor& actor)
    : db_(db), actor_(actor)
{
}

WorkerLiveSession::~WorkerLiveSession() = default;

session::SessionRequest WorkerLiveSession::request(const ui::LiveSetup& setup) const
{
    session::SessionRequest r;
    r.patientId = setup.patientId;
    r.protocolVersionId = setup.protocolVersionId;
    r.side = setup.side;
    r.estimator = setup.estimator;
    r.rateHz = setup.rateHz;
    r.clock = setup.clock == ui::ClockMode::Fast ? session::ClockMode::Fast
                                                 : session::ClockMode::RealTime;
    r.rehearsal = setup.rehearsal;
    if (setup.rehearsal) {
        r.legMassKg = setup.rehearsalLegMassKg;
    }
    r.daqConfiguration = daqConfiguration_ ? daqConfiguration_() : std::string();
    return r;
}

session::SessionRunner& WorkerLiveSession::active(const char* doing)
{
    if (!runner_ || !runner_->started() || finished_) {
        throw ui::ServiceError(std::string(doing) + ": no session is running");
    }
    return *runner_;
}

std::vector<ui::PreflightCheck> WorkerLiveSession::preflight(const ui::LiveSetup& setup)
{
    std::vector<ui::PreflightCheck> checks;
    const session::SessionRequest wanted = request(setup);
    const std::string robot =
        translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "robot connected"));
    const bool real = !wanted.daqConfiguration.empty() && !setup.rehearsal;
    const std::string patientAndProtocol =
        translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "patient and protocol"));
    const std::string limits =
        translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "limits"));
    session::SessionRunner probe(db_, actor_.actor(), db_.connection().settings());
    try {
        const session::SessionPreparation& p = probe.prepare(wanted);
        checks.push_back({robot, true,
            real ? translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession",
                                  "the robot's DAQ card answers on every channel (%1)"),
                       wanted.daqConfiguration)
                 : translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession",
                       "the digital twin (sim backend), at rest at the protocol's start"))});
        const QString chosen =
            QCoreApplication::translate("genu::gui::WorkerLiveSession", "%1, %2 v%3, %4 side")
                .arg(QString::fromStdString(p.patient.mrn), QString::fromStdString(p.protocol.name))
                .arg(p.protocol.version)
                .arg(QString::fromStdString(p.side));
        checks.push_back({patientAndProtocol, true, chosen.toStdString()});
        const QString validated = QCoreApplication::translate("genu::gui::WorkerLiveSession",
            "the whole path validates on the robot with a %1 kg leg (%2 s)")
                                      .arg(p.legMassKg, 0, 'f', 1)
                                      .arg(static_cast<int>(p.plan.trajectory.duration()));
        checks.push_back({limits, true, validated.toStdString()});
        checks.push_back(
            {translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "estimator ready")), true,
                p.plan.estimator.reason});
    } catch (const session::SessionError& e) {
        checks.push_back({e.field() == "validation" ? limits
                : e.field() == "robot"              ? robot
                                                    : patientAndProtocol,
            false, e.what()});
        return checks;
    } catch (const database::DatabaseError& e) {
        checks.push_back({patientAndProtocol, false, e.what()});
        return checks;
    }
    const std::string recording =
        translated(QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "recording ready"));
    if (setup.rehearsal) {
        checks.push_back({recording, true,
            translated(QT_TRANSLATE_NOOP(
                "genu::gui::WorkerLiveSession", "rehearsal: nothing is recorded"))});
    } else {
        const database::ConnectionSettings& s = db_.connection().settings();
        checks.push_back({recording, true,
            s.driver == database::Driver::Sqlite
                ? translated(
                      QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "the clinic database %1"),
                      s.path)
                : translated(
                      QT_TRANSLATE_NOOP("genu::gui::WorkerLiveSession", "the clinic server %1"),
                      s.host + "/" + s.database)});
    }
    return checks;
}

void WorkerLiveSession::start(const ui::LiveSetup& setup)
{
    if (runner_ && runner_->started() && !finished_) {
        throw ui::ServiceError("a session is already running");
    }
    serviceCall("starting the session", [&] {
        auto runner = std::make_unique<session::SessionRunner>(
            db_, actor_.actor(), db_.connection().settings());
        try {
            runner->prepare(request(setup));
        } catch (const session::SessionError& e) {
            throw ui::ServiceError(e.field(), e.what());
        }
        runner->start(session::SessionRunner::FastTicking::OnOwnThread);
        runner_ = std::move(runner);
    });
    finished_ = false;
    rehearsal_ = setup.rehearsal;
    guidancePercent_.reset();
    finishedId_.reset();
    tracking_.reset();
}

void WorkerLiveSession::pause()
{
    serviceCall("pausing", [&] { active("pausing").pause(); });
}

void WorkerLiveSession::resume()
{
    serviceCall("resuming", [&] { active("resuming").resume(); });
}

void WorkerLiveSession::stop()
{
    serviceCall("stopping", [&] { active("stopping").stop(); });
}

void WorkerLiveSession::emergencyStop()
{
    // Always accepted while a worker runs: no exception may keep it from the worker.
    if (runner_ && runner_->started() && !finished_) {
        runner_->emergencyStop();
    }
}

void WorkerLiveSession::acknowledge(std::uint32_t sequence)
{
    serviceCall("acknowledging the alarm", [&] { active("acknowledging").acknowledge(sequence); });
}

void WorkerLiveSession::resetEstimate()
{
    serviceCall("resetting the leg estimate",
        [&] { active("resetting the leg estimate").resetEstimate(); });
}

void WorkerLiveSession::setGuidance(double percent)
{
    serviceCall(
        "setting the guidance", [&] { active("setting the guidance").setGuidance(percent); });
    guidancePercent_ = percent;
}

void WorkerLiveSession::annotate(const std::string& text)
{
    serviceCall("adding the annotation", [&] { active("annotating").annotate(text); });
}

std::size_t WorkerLiveSession::takeSamples(std::span<telemetry::Sample> out)
{
    return runner_ && !finished_ ? runner_->takeSamples(out) : 0;
}

std::vector<ui::LiveEvent> WorkerLiveSession::takeEvents()
{
    std::vector<ui::LiveEvent> out;
    if (!runner_ || !runner_->started() || finished_) {
        return out;
    }
    for (const session::LoggedEvent& e :
        serviceCall("reading the session's events", [&] { return runner_->pollEvents(); })) {
        ui::LiveEvent live;
        live.t = e.t;
        live.priority =
            e.kind == clinical::EventKind::Alarm ? e.priority : clinical::AlarmPriority::None;
        live.code = e.code;
        live.text = liveEventText(e);
        live.needsAcknowledgement =
            live.priority == ui::AlarmPriority::High || live.priority == ui::AlarmPriority::Medium;
        live.sequence = e.sequence;
        out.push_back(std::move(live));
    }
    return out;
}

ui::LiveStatus WorkerLiveSession::status() const
{
    ui::LiveStatus s;
    if (!runner_ || !runner_->prepared()) {
        return s;
    }
    const session::SessionPreparation& p = runner_->preparation();
    const session::SessionProgress progress = runner_->progress();
    s.state = finished_ ? ui::LiveState::Finished
                        : (runner_->started() ? liveState(progress.state) : ui::LiveState::Idle);
    s.sessionId = finished_ ? finishedId_ : runner_->sessionId();
    s.estimator = trajectory::plannedEstimatorName(p.plan.estimator.kind);
    s.estimatorReason = p.plan.estimator.reason;
    s.stage = progress.stage;
    s.stageCount = runner_->stageCount();
    s.repetitions = runner_->plannedRepetitions();
    s.repetition = std::min(progress.completedRepetitions + 1, std::max(s.repetitions, 1));
    s.elapsedS = progress.t;
    s.remainingS = std::max(0.0, p.plan.trajectory.duration() - progress.pathTime);
    for (std::size_t i = 0; i < 4; ++i) {
        s.forceLimitN[i] = p.control.forceLimit[static_cast<Eigen::Index>(i)];
    }
    s.legMass = p.legMassScale;
    s.activeExercise = p.plan.mode == trajectory::ExerciseMode::Active;
    if (p.plan.guidance) {
        s.guidancePercent = guidancePercent_.value_or(p.plan.guidance->guidance * 100.0);
    }
    s.loop.periodMs = runner_->periodSeconds() * 1e3;
    // The largest deviation of the last second: an upper bound of its 99th percentile.
    s.loop.jitterP99Ms = progress.jitterMaxMs;
    s.loop.missedDeadlines = progress.missedDeadlines;
    s.loop.displayDropped = runner_->displayDropped();
    s.recording = !rehearsal_ && runner_->sessionId().has_value() && !finished_;
    s.recorderAlarm = runner_->recorderAlarm();
    s.weighing = progress.weighing && !finished_;
    s.brakes = progress.brakes && !finished_;
    if (progress.legWeighed) {
        s.legMassKg = progress.legMassKg;
        s.legMassBandKg = clinical::LegMassMeasurementRule{}.band(progress.legMassSigmaKg);
    }
    if (finished_) {
        s.legMassNote = legMassNote_;
        s.tracking = tracking_;
    }
    return s;
}

std::optional<std::int64_t> WorkerLiveSession::finish()
{
    if (!runner_ || !runner_->started()) {
        throw ui::ServiceError("finishing: no session was started");
    }
    if (finished_) {
        return finishedId_;
    }
    const session::SessionOutcome outcome =
        serviceCall("finishing the session", [&] { return runner_->finish(); });
    finished_ = true;
    legMassNote_ = clinical::recordedLegMass(outcome.summary).reason;
    tracking_ = clinical::recordedTracking(outcome.summary);
    finishedId_ = outcome.sessionId;
    return finishedId_;
}

} // namespace genu::gui
