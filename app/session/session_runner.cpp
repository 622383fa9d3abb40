#include "app/session/session_runner.hpp"

#include "app/session/event_text.hpp"

#include "core/control/recursive_least_squares.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/clinical/leg_mass_measurement.hpp"
#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/leg_weighing.hpp"
#include "database/clinic_database.hpp"
#include "database/database_error.hpp"
#include "database/session_recorder.hpp"
#include "database/write_lock.hpp"
#include "hardware/clock.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/daq/daq_rig.hpp"
#include "hardware/paper_experiment.hpp"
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

// A record the request names but the database does not have is the request's fault (the field
// it came from); any other database failure stays what it is.
template <typename Lookup> auto namingMissing(const char* field, Lookup lookup)
{
    try {
        return lookup();
    } catch (const database::DatabaseError& e) {
        if (e.kind() == database::ErrorKind::NotFound) {
            throw SessionError(field, e.what());
        }
        throw;
    }
}

using clinical::SessionStatus;
using safety::SafetyState;

constexpr double kMinimumRateHz = 100.0;
constexpr double kMaximumRateHz = 1000.0;
// Without a recorded body mass the leg is that of a 70 kg adult (the validation needs a load).
constexpr double kReferenceBodyMassKg = 70.0;
// An active patient's scripted effort on the twin: a push along the tibia every period.
constexpr double kEffortPeriodS = 12.0;
constexpr double kEffortDurationS = 4.0;
constexpr double kEffortRampS = 1.0;
constexpr double kEffortForceN = 15.0;
// Twin time before the path starts: the transfer from where the twin rests to the path's start.
constexpr double kTransferAllowanceS = 2.0;
constexpr std::uint64_t kFastTicksPerPoll = 50;
// run(), with nobody at the controls: how long a hold for an unwritable database may last (s).
constexpr double kHeadlessRecordingHoldS = 10.0;
// A centre of mass of the leg further than this from the platform centre is not a leg on the boot.
constexpr double kLegReachM = 0.3;
// The heaviest leg the estimators believe for a patient, in expected legs (body mass x the leg's
// share): individuals differ from the share by a quarter or so, a boot, a cast or an oedema add to
// it; twice is beyond all of them, and a solution beyond it is a window that saw too little.
constexpr double kPlausibleLegFactor = 2.0;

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

clinical::AlarmPriority alarmPriority(hardware::EventPriority priority)
{
    switch (priority) {
    case hardware::EventPriority::Low:
        return clinical::AlarmPriority::Low;
    case hardware::EventPriority::Medium:
        return clinical::AlarmPriority::Medium;
    case hardware::EventPriority::High:
        return clinical::AlarmPriority::High;
    }
    return clinical::AlarmPriority::High;
}

std::string format(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

// What the session says of the leg's mass (docs/leg-mass.md): the estimate at the end of the
// weighing phase (stage 0, the patient relaxed), when it was measured there; never a number that
// only the prior or an estimator that never solved gave.
struct LegMassReport {
    std::optional<double> massKg;
    std::optional<double> sigmaKg;
    std::array<std::optional<double>, 3> centreOfMass{}; // m, where the moments were estimated
    std::string source;
    std::string reason; // why not measured
};

LegMassReport legMassReport(const SessionPreparation& p, const SessionMetrics& m)
{
    LegMassReport r;
    r.source = p.weighingPhaseAdded ? "weighing phase before the protocol"
                                    : "stage 0 (" +
            std::string(p.plan.type == trajectory::ProtocolType::Lachman ||
                        p.plan.type == trajectory::ProtocolType::PivotShift
                    ? "set-up"
                    : "warm-up") +
            ")";
    const bool wls = p.plan.estimator.kind == trajectory::PlannedEstimator::WindowLeastSquares;
    if (!p.leg.massIdentified) {
        r.reason = "the weighing phase cannot weigh the leg: " + p.leg.reason;
    } else if (!m.weighingStarted) {
        r.reason = "the session ended before the leg was weighed";
    } else if (wls && m.weighingSolves == 0) {
        r.reason =
            "window least squares found no full, well-conditioned window of motion while weighing";
    } else if (m.weighingLearningTicks < kWeighingWarmUpTicks) {
        r.reason = "too little motion out of the friction zone while weighing (" +
            std::to_string(m.weighingLearningTicks) + " ticks)";
    } else if (!m.haveWeighed) {
        r.reason = "the estimator gave no band while weighing";
    } else {
        const double mass = p.legMassScale.kilograms(m.weighed.thetaHat[0]);
        const double sigma = p.legMassScale.kilogramsSigma(m.weighed.sigma[0]);
        const clinical::LegMassMeasurementRule rule;
        if (!rule.measured(mass, sigma)) {
            r.reason = "the 95 % band of +-" + format(rule.band(sigma), 2) +
                " kg is wider than the " + format(rule.bandLimit(mass), 2) +
                " kg a measurement may have";
        } else {
            r.massKg = mass;
            r.sigmaKg = sigma;
        }
    }
    if (r.massKg && p.leg.massIdentified) {
        const control::LegParameterSet set = p.leg.parameters;
        int index = 1;
        for (int axis = 0; axis < 3; ++axis) {
            if (set.contains(static_cast<control::LegParameter>(axis + 1))) {
                r.centreOfMass[static_cast<std::size_t>(axis)] =
                    m.weighed.thetaHat[static_cast<std::size_t>(index)] / *r.massKg;
                ++index;
            }
        }
    }
    return r;
}

control::FrictionUncertainty frictionUncertainty(const model::RobotDescription& robot)
{
    control::FrictionUncertainty u;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        u.coulomb[i] = robot.friction[static_cast<std::size_t>(i)].coulombUncertainty;
        u.viscous[i] = robot.friction[static_cast<std::size_t>(i)].viscousUncertainty;
    }
    return u;
}

void writeGains(json::JsonWriter& w, const control::ControlSettings& c)
{
    w.beginObject();
    w.key("kp_n_per_m").vector(c.kp);
    w.key("kd_n_s_per_m").vector(c.kd);
    w.key("force_limit_n").vector(c.forceLimit);
    w.key("gain_transition_s").value(c.gainTransitionSeconds);
    w.endObject();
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
    auto p = std::make_unique<SessionPreparation>();
    if (!(request.rateHz >= kMinimumRateHz && request.rateHz <= kMaximumRateHz)) {
        throw SessionError("rate",
            "the control rate must lie in [100, 1000] Hz, not " + format(request.rateHz, 1));
    }
    if (request.durationS && !(*request.durationS > 0.0 && std::isfinite(*request.durationS))) {
        throw SessionError("duration", "the duration must be a positive number of seconds");
    }
    p->patient = namingMissing("patient", [&] {
        return request.patientId > 0 ? db_.patients().getById(actor_, request.patientId)
                                     : db_.patients().get(actor_, request.patientMrn);
    });
    p->protocol = namingMissing("protocol", [&] {
        return request.protocolVersionId > 0
            ? db_.protocols().byId(actor_, request.protocolVersionId)
            : db_.protocols().latest(actor_, request.protocolName);
    });
    p->side = request.side.empty() ? p->patient.affectedSide : request.side;
    if (p->side != "left" && p->side != "right") {
        throw SessionError("side", "the side must be left or right, not '" + p->side + "'");
    }
    try {
        p->plan = trajectory::planProtocol(p->protocol, request.estimator);
    } catch (const trajectory::ProtocolPlanError& e) {
        throw SessionError(e.path() == "estimator" ? "estimator" : e.path(),
            "protocol '" + p->protocol.name + "' version " + std::to_string(p->protocol.version) +
                ": " + e.what());
    }
    p->robot = request.believedRobot ? *request.believedRobot
                                     : hardware::calibratedTwin(model::defaultRobotDescription());
    p->truth = request.twinRobot ? *request.twinRobot : p->robot;
    if (!request.faults.empty() &&
        (request.clock != ClockMode::Fast || !request.daqConfiguration.empty())) {
        throw SessionError(
            "fault", "faults are injected on the digital twin and the virtual clock only");
    }
    if (request.legMassKg) {
        if (!(*request.legMassKg >= 0.0 && *request.legMassKg < 50.0)) {
            throw SessionError("leg_mass", "the leg mass must lie in [0, 50) kg");
        }
        p->legMassKg = *request.legMassKg;
    }
    p->expectedLegMassKg = clinical::expectedLegMass(
        p->legModel, p->patient.bodyMassKg.value_or(kReferenceBodyMassKg));
    if (!request.legMassKg) {
        p->legMassKg = p->expectedLegMassKg;
    }
    p->legCentreOfMass = p->legModel.centreOfMass;
    if (request.legCentreOfMass) {
        if (!request.legCentreOfMass->allFinite() || request.legCentreOfMass->norm() > kLegReachM) {
            throw SessionError(
                "leg_com", "the leg's centre of mass must lie within 0.3 m of the platform centre");
        }
        p->legCentreOfMass = *request.legCentreOfMass;
    }
    // The leg is weighed in stage 0 (the warm-up, or a test's set-up); a path whose stage 0 cannot
    // weigh it gets a short weighing phase of its own first (core/trajectory/leg_weighing.hpp).
    control::LegIdentifiabilityOptions weighing;
    weighing.until = trajectory::firstStageEnd(p->plan.trajectory);
    p->leg = control::legIdentifiability(p->robot, p->plan.trajectory, weighing);
    if (!p->leg.massIdentified) {
        const double protocolDuration = p->plan.trajectory.duration();
        p->plan.trajectory = trajectory::withLegWeighing(p->plan.trajectory);
        p->weighingPhaseAdded = true;
        weighing.until = p->plan.trajectory.duration() - protocolDuration;
        p->leg = control::legIdentifiability(p->robot, p->plan.trajectory, weighing);
    }
    p->weighingEnd = weighing.until;
    trajectory::ValidationOptions validation;
    validation.legMass = p->legMassKg;
    validation.legCentreOfMass = p->legCentreOfMass;
    p->validation = trajectory::validatePath(p->robot, p->plan.trajectory, validation);
    if (!p->validation.ok) {
        throw SessionError("validation",
            "protocol '" + p->protocol.name + "' is rejected for this patient (leg " +
                format(p->legMassKg, 1) + " kg): " + p->validation.reason);
    }
    // The estimate is the leg itself (ReducedModel::forLeg): theta[0] is its mass in kg.
    p->legMassScale = clinical::LegMassScale{0.0, 1.0};
    p->control = control::controlSettingsFromDescription(p->robot, p->robot.paperGains);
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

std::string SessionRunner::startRecord() const
{
    const SessionPreparation& p = *preparation_;
    const trajectory::EstimatorPlan& e = p.plan.estimator;
    json::JsonWriter w;
    w.beginObject();
    w.key("estimator").value(trajectory::plannedEstimatorName(e.kind));
    w.key("requested").value(e.requested);
    w.key("reason").value(e.reason);
    w.key("estimated_parameters").value(model_->estimatedCount());
    w.key("parameter_names").beginArray();
    for (const std::string& name : model_->names()) {
        w.value(name);
    }
    w.endArray();
    w.key("theta0").vector(Eigen::VectorXd(model_->initialEstimate()));
    w.key("wls").beginObject();
    w.key("S").value(e.wls.windowSize);
    w.key("et").value(e.wls.errorThreshold);
    w.key("ct").value(e.wls.convergenceThreshold);
    w.key("nt").value(e.wls.conditionThreshold);
    w.key("qpt").value(e.wls.velocityThreshold);
    w.endObject();
    w.key("rls").beginObject();
    w.key("lambda").value(e.rls.forgettingFactor);
    w.key("vt").value(e.rls.varianceThreshold);
    w.key("v").value(e.rls.noiseVariance);
    w.key("sigma0").value(e.rls.initialVariance);
    w.endObject();
    w.key("leg_mass_scale").beginObject();
    w.key("offset").value(p.legMassScale.offset);
    w.key("per_kg").value(p.legMassScale.perKg);
    w.endObject();
    w.key("leg_model").beginObject();
    w.key("centre_of_mass_m").vector(p.legModel.centreOfMass);
    w.key("expected_leg_mass_kg").value(p.expectedLegMassKg);
    w.endObject();
    // What recordedEstimation() rebuilds the session's estimation from (the re-analysis).
    w.key("leg_parameters").beginArray();
    for (int i = 0; i < control::kLegParameterCount; ++i) {
        if (p.leg.parameters.contains(static_cast<control::LegParameter>(i))) {
            w.value(control::legParameterName(static_cast<control::LegParameter>(i)));
        }
    }
    w.endArray();
    w.key("weighing_end_s").value(p.weighingEnd);
    w.key("backend").value(daq_ ? "daq" : "sim");
    w.key("clock").value(request_.clock == ClockMode::Fast ? "fast" : "realtime");
    w.endObject();
    return w.str();
}

void SessionRunner::start(bool ownThread)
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
    const Eigen::VectorXd theta0 = model_->initialEstimate();
    auto wls = std::make_unique<control::WindowLeastSquares>();
    control::WindowLeastSquaresOptions w;
    w.theta0 = theta0;
    w.windowSize = p.plan.estimator.wls.windowSize;
    w.errorThreshold = p.plan.estimator.wls.errorThreshold;
    w.convergenceThreshold = p.plan.estimator.wls.convergenceThreshold;
    w.conditionThreshold = p.plan.estimator.wls.conditionThreshold;
    w.velocityThreshold = p.plan.estimator.wls.velocityThreshold;
    w.friction = frictionUncertainty(p.robot);
    w.bounds = control::legParameterBounds(
        p.leg.parameters, kPlausibleLegFactor * p.expectedLegMassKg, kLegReachM);
    wls->configure(w);
    auto rls = std::make_unique<control::RecursiveLeastSquares>();
    control::RecursiveLeastSquaresOptions r;
    r.theta0 = theta0;
    r.forgettingFactor = p.plan.estimator.rls.forgettingFactor;
    r.varianceThreshold = p.plan.estimator.rls.varianceThreshold;
    r.noiseCovariance = p.plan.estimator.rls.noiseVariance * Eigen::Matrix4d::Identity();
    r.initialCovariance = p.plan.estimator.rls.initialVariance *
        Eigen::MatrixXd::Identity(theta0.size(), theta0.size());
    r.friction = w.friction;
    rls->configure(r);
    // The chosen one first (in control); the other stays configured for a bumpless switch.
    if (p.plan.estimator.kind == trajectory::PlannedEstimator::WindowLeastSquares) {
        estimators_.push_back(std::move(wls));
        estimators_.push_back(std::move(rls));
    } else {
        estimators_.push_back(std::move(rls));
        estimators_.push_back(std::move(wls));
    }

    hardware::SimRobotSettings twin;
    twin.truth = p.truth;
    twin.physicsRateHz = std::max(1000.0, request_.rateHz);
    twin.integrator = hardware::SimIntegrator::Heun;
    twin.initialPose = p.plan.trajectory.startPose();
    twin.legPresent = p.legMassKg > 0.0;
    clinical::LegModel twinLeg = p.legModel;
    twinLeg.centreOfMass = p.legCentreOfMass;
    twin.leg = clinical::legBody(twinLeg, p.legMassKg);
    if (p.plan.mode == trajectory::ExerciseMode::Active) {
        // The patient relaxes while the leg is weighed (stage 0) and works in the exercise.
        const double horizon = p.plan.trajectory.duration() + 60.0;
        const double relaxed = p.weighingEnd + kTransferAllowanceS;
        for (double t = relaxed + kEffortPeriodS; t < horizon; t += kEffortPeriodS) {
            hardware::ScriptedWrench effort;
            effort.start = t;
            effort.duration = kEffortDurationS;
            effort.rampSeconds = kEffortRampS;
            effort.wrench.force = Eigen::Vector3d(kEffortForceN, 0.0, 0.0);
            effort.wrench.point = p.legModel.centreOfMass;
            twin.voluntary.push_back(effort);
        }
    }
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
    loop_ = std::make_unique<hardware::ControlLoop>(p.robot, *model_, p.control, estimators,
        safety::defaultSupervisorSettings(p.robot), p.plan.trajectory, period_);
    loop_->weighLegUntil(p.weighingEnd);
    loop_->carryLeg(clinical::legBody(p.legModel, p.expectedLegMassKg));
    handler_ =
        std::make_unique<SessionTickHandler>(*loop_, p.plan.trajectory, period_, p.legMassScale);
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
        start.estimatorParameters = startRecord();
        json::JsonWriter gains;
        writeGains(gains, p.control);
        start.gains = gains.str();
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
            p.plan.estimator.reason + ", leg " + format(p.legMassKg, 1) + " kg on the " +
            "digital twin, " + format(request_.rateHz, 0) + " Hz";
        logEvent(started, actor_.name);
    }

    send(hardware::CommandType::Start);
    if (realtime_) {
        worker_->start(hardware::RealtimeOptions{});
    } else {
        worker_->begin();
        if (ownThread) {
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
                    checkDuration();
                }
            });
        }
    }
}

std::uint64_t SessionRunner::send(hardware::CommandType type)
{
    if (!worker_) {
        throw std::logic_error("session runner: not started");
    }
    std::lock_guard<std::mutex> lock(commandMutex_);
    hardware::Command c;
    c.type = type;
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
    hardware::SpscRing<telemetry::Sample>& recorded = worker_->recordedSamples();
    if (recorder_) {
        // The recorder drains on its own period (into memory while the database refuses writes):
        // wait for it rather than outrun it, which would fill the ring and lose samples that real
        // time would never produce that fast.
        while (recorded.freeSlots() < recorded.capacity() / 2 &&
            !fastStop_.load(std::memory_order_acquire)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    } else {
        telemetry::Sample discarded;
        while (recorded.pop(discarded)) { }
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

void SessionRunner::checkDuration()
{
    if (!request_.durationS || durationStopSent_ || !handler_) {
        return;
    }
    if (handler_->progress().t >= *request_.durationS) {
        durationStopSent_ = true;
        send(hardware::CommandType::Stop);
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
        checkDuration();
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
        telemetry::Sample discarded;
        while (worker_->recordedSamples().pop(discarded)) { }
    }
    hardware::Event event;
    while (worker_->events().pop(event)) {
        LoggedEvent e;
        e.t = event.t;
        e.tick = event.tick;
        e.value = event.value;
        // A worker event is an alarm of its priority unless it says what happened and no more.
        e.kind = clinical::EventKind::Alarm;
        e.priority = alarmPriority(event.priority);
        const auto notice = [&e](clinical::SessionEventCode code) {
            e.kind = clinical::EventKind::Event;
            e.priority = clinical::AlarmPriority::None;
            e.code = code;
        };
        switch (event.code) {
        case hardware::EventCode::StageChanged:
            notice(clinical::SessionEventCode::Stage);
            e.kind = clinical::EventKind::Stage;
            e.stageName = stageName(p.plan.type, static_cast<int>(event.value));
            e.text = "stage " + std::to_string(event.value) + ": " + e.stageName;
            break;
        case hardware::EventCode::CommandReceived:
            notice(clinical::SessionEventCode::Command);
            e.text = std::string("the worker received ") +
                hardware::commandTypeName(static_cast<hardware::CommandType>(event.value)) + " (#" +
                std::to_string(event.sequence) + ")";
            break;
        case hardware::EventCode::RecordingBacklog:
            e.code = clinical::SessionEventCode::RecordingBacklog;
            e.text = "recording backlog: the exercise holds until the recorder catches up";
            break;
        case hardware::EventCode::RecordingRecovered:
            notice(clinical::SessionEventCode::RecordingRecovered);
            e.text = "the recorder caught up";
            break;
        case hardware::EventCode::RecordingLost:
            e.code = clinical::SessionEventCode::RecordingLost;
            e.text = "samples could not be recorded (" + std::to_string(event.value) + " so far)";
            break;
        case hardware::EventCode::LoopStall:
            e.code = clinical::SessionEventCode::LoopStall;
            e.text = "the control loop did not run for " +
                format(static_cast<double>(event.value) * 1e-3, 0) + " ms" +
                (event.priority == hardware::EventPriority::High
                        ? "; the supervisor holds the robot"
                        : "; the exercise goes on");
            break;
        case hardware::EventCode::Acknowledged:
            notice(clinical::SessionEventCode::Held);
            e.text = "acknowledged: holding where the robot stopped; resume re-plans from here, or "
                     "end the session";
            break;
        case hardware::EventCode::CommandRefused: {
            notice(clinical::SessionEventCode::CommandRefused);
            const auto refused = static_cast<hardware::CommandType>(event.value & 0xff);
            const auto state = static_cast<SafetyState>((event.value >> 8) & 0xff);
            e.text = std::string(hardware::commandTypeName(refused)) + " refused while " +
                stateText(state) +
                (state == SafetyState::Fault || state == SafetyState::EmergencyStopped
                        ? ": acknowledge the alarm first"
                        : "");
            break;
        }
        case hardware::EventCode::EstimateReset:
            notice(clinical::SessionEventCode::EstimateReset);
            e.text = "the leg-mass estimate was reset to its prior by the therapist";
            break;
        case hardware::EventCode::RobotFault:
            e.code = clinical::SessionEventCode::RobotFault;
            e.text = "the robot backend reported a fault (" + std::to_string(event.value) + ")";
            break;
        case hardware::EventCode::DrivesDisabled:
            e.code = clinical::SessionEventCode::DrivesDisabled;
            e.text = std::string("drives off, brakes on after ") +
                safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value)) +
                ": the leg rests on the brakes; end the session";
            break;
        case hardware::EventCode::SafetyLimit:
            faultsSeen_.push_back(
                {event.t, safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value))});
            e.code = clinical::SessionEventCode::SafetyLimit;
            e.text = std::string("safety limit: ") +
                safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value)) +
                (static_cast<safety::SafetyFault>(event.value) == safety::SafetyFault::EncoderFrozen
                        ? "; the drives go off"
                        : "; the supervisor holds the robot");
            break;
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
    hardware::SpscRing<telemetry::Sample>& ring = worker_->guiSamples();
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
    outcome.summary = summaryJson(status);
    if (sessionId_) {
        db_.sessions().finish(actor_, *sessionId_, status, outcome.summary);
    }
    outcome_ = outcome;
    return outcome;
}

std::string SessionRunner::summaryJson(SessionStatus status) const
{
    const SessionPreparation& p = *preparation_;
    const SessionMetrics& m = handler_->metrics();
    const SessionProgress progress = handler_->progress();
    json::JsonWriter w;
    w.beginObject();
    if (sessionId_) {
        w.key("session_id").value(static_cast<long long>(*sessionId_));
    }
    w.key("status").value(clinical::statusName(status));
    w.key("patient").value(p.patient.mrn);
    w.key("protocol").value(p.protocol.name);
    w.key("protocol_version").value(p.protocol.version);
    w.key("exercise").value(p.protocol.exercise);
    w.key("mode").value(p.protocol.mode);
    w.key("side").value(p.side);
    w.key("estimator").value(trajectory::plannedEstimatorName(p.plan.estimator.kind));
    w.key("estimator_reason").value(p.plan.estimator.reason);
    w.key("rate_hz").value(1.0 / period_);
    w.key("clock").value(realtime_ ? "realtime" : "fast");
    w.key("duration_s").value(progress.t);
    w.key("planned_duration_s").value(p.plan.trajectory.duration());
    w.key("path_time_s").value(progress.pathTime);
    w.key("repetitions").value(progress.completedRepetitions);
    w.key("planned_repetitions").value(handler_->exerciseRepetitions());
    w.key("stages").beginArray();
    for (int i = 0; i < kMaxStages; ++i) {
        const StageMetrics& s = m.stages[static_cast<std::size_t>(i)];
        if (!s.seen) {
            continue;
        }
        w.beginObject();
        w.key("index").value(i);
        w.key("name").value(stageName(p.plan.type, i));
        w.key("t_start").value(s.tStart);
        w.key("t_end").value(s.tEnd);
        w.key("mae_mm").beginArray();
        for (const auto& e : s.errorMm) {
            w.value(e.meanAbsolute());
        }
        w.endArray();
        w.endObject();
    }
    w.endArray();
    w.key("overall").beginObject();
    w.key("mae_mm").beginArray();
    for (const auto& e : m.errorMm) {
        w.value(e.meanAbsolute());
    }
    w.endArray();
    w.key("std_mm").beginArray();
    for (const auto& e : m.errorMm) {
        w.value(e.standardDeviation());
    }
    w.endArray();
    w.key("rv_control_n").beginArray();
    for (const auto& c : m.controlN) {
        w.value(c.relativeVariation());
    }
    w.endArray();
    w.key("peak_force_n").beginArray();
    for (const double f : m.peakForceN) {
        w.value(f);
    }
    w.endArray();
    w.endObject();
    // What the patient history plots (clinical.md "Trends"), read back by
    // ui/patients/session_trends.
    if (const std::optional<std::array<double, 4>> range = m.motion.rangeOfMotion()) {
        w.key("range_of_motion").beginObject();
        w.key("x_m").value((*range)[0]);
        w.key("z_m").value((*range)[1]);
        w.key("theta_rad").value((*range)[2]);
        w.key("psi_rad").value((*range)[3]);
        w.endObject();
    }
    const std::optional<double> displacement = m.motion.lachmanDisplacement();
    if (p.plan.type == trajectory::ProtocolType::Lachman && displacement) {
        w.key("lachman").beginObject();
        w.key("displacement_m").value(*displacement);
        w.endObject();
    }
    w.key("leg_mass_expected_kg").value(p.legMassKg);
    w.key("leg_parameters").beginArray();
    for (const std::string& name : model_->estimatedNames()) {
        w.value(name);
    }
    w.endArray();
    w.key("leg_identifiability").beginObject();
    w.key("mass_identified").value(p.leg.massIdentified);
    w.key("condition").value(p.leg.condition);
    w.key("mass_sensitivity_kg_per_n").value(p.leg.massSensitivity);
    w.key("note").value(p.leg.reason);
    w.endObject();
    const LegMassReport leg = legMassReport(p, m);
    if (leg.massKg) {
        w.key("leg_mass_kg").value(*leg.massKg);
        w.key("leg_mass_sigma_kg").value(*leg.sigmaKg);
        w.key("leg_mass_band_kg").value(clinical::LegMassMeasurementRule{}.band(*leg.sigmaKg));
    } else {
        w.key("leg_mass_kg").null();
        w.key("leg_mass_sigma_kg").null();
        w.key("leg_mass_band_kg").null();
        w.key("leg_mass_reason").value(leg.reason);
    }
    w.key("leg_mass_source").value(leg.source);
    w.key("leg_com_m").beginArray();
    for (const std::optional<double>& c : leg.centreOfMass) {
        if (c) {
            w.value(*c);
        } else {
            w.null();
        }
    }
    w.endArray();
    if (m.haveLast && m.last.estimatedCount > 0) {
        w.key("leg_mass_final_estimate_kg").value(m.last.thetaHat[0]);
    }
    if (!daq_) {
        w.key("twin").beginObject();
        w.key("leg_mass_kg").value(p.legMassKg);
        w.key("leg_com_m").vector(p.legCentreOfMass);
        w.endObject();
    }
    w.key("leg_mass_scale").beginObject();
    w.key("offset").value(p.legMassScale.offset);
    w.key("per_kg").value(p.legMassScale.perKg);
    w.endObject();
    const control::EstimatorCounters counters = loop_->controller().estimator().counters();
    w.key("estimator_solves").value(static_cast<long long>(counters.solves));
    w.key("estimator_counters").beginObject();
    w.key("learning_ticks").value(static_cast<long long>(loop_->controller().learningTicks()));
    w.key("accepted").value(static_cast<long long>(counters.accepted));
    w.key("rejected").value(static_cast<long long>(counters.rejected));
    w.key("dropped").value(static_cast<long long>(counters.dropped));
    w.key("refused").value(static_cast<long long>(counters.refused));
    w.endObject();
    w.key("final_state").value(safety::safetyStateName(progress.state));
    if (progress.state == SafetyState::Fault) {
        w.key("fault").value(safety::safetyFaultName(loop_->supervisor().fault()));
    }
    // Every fault the session latched, acknowledged or not.
    w.key("faults").beginArray();
    for (const auto& [t, name] : faultsSeen_) {
        w.beginObject();
        w.key("t").value(t);
        w.key("fault").value(name);
        w.endObject();
    }
    w.endArray();
    w.key("alarms").beginObject();
    w.key("deadline_misses").value(static_cast<long long>(progress.missedDeadlines));
    // The stall policy this session ran under (docs/safety.md): shorter interruptions are events.
    w.key("tolerable_interruption_s").value(loop_->supervisor().tolerableInterruption());
    w.key("worker_faults").value(static_cast<long long>(worker_->faults()));
    w.key("samples_lost").value(static_cast<long long>(worker_->samplesLost()));
    w.key("events_dropped").value(static_cast<long long>(worker_->eventsDropped()));
    w.key("emergency_stop").value(progress.emergency);
    if (recorder_) {
        const database::RecorderStatistics r = recorder_->statistics();
        w.key("recorder_failed_batches").value(static_cast<long long>(r.failedBatches));
        w.key("samples_unwritten").value(static_cast<long long>(r.buffered));
        w.key("recorder_alarm").value(recorderAlarm());
    }
    w.endObject();
    if (recorder_) {
        w.key("samples").value(static_cast<long long>(recorder_->statistics().written));
    }
    w.endObject();
    return w.str();
}

RecordedEstimation recordedEstimation(
    const clinical::SessionRecord& session, const model::RobotDescription& robot)
{
    const auto legacy = [&](int ep) {
        return RecordedEstimation{control::ReducedModel::fromDescription(
                                      robot, std::clamp(ep, 1, control::kMaxRelevantParameters)),
            model::InertialBody{}};
    };
    json::Value v;
    try {
        v = json::parse(session.estimatorParameters);
    } catch (const json::ParseError&) {
        return legacy(1);
    }
    const json::Value* count = v.find("estimated_parameters");
    const int ep = count != nullptr && count->isNumber() ? static_cast<int>(count->asNumber()) : 1;
    const json::Value* names = v.find("leg_parameters");
    const json::Value* legModel = v.find("leg_model");
    if (names == nullptr || !names->isArray() || legModel == nullptr) {
        return legacy(ep);
    }
    control::LegParameterSet set;
    for (const json::Value& name : names->asArray()) {
        for (int i = 0; i < control::kLegParameterCount; ++i) {
            const auto p = static_cast<control::LegParameter>(i);
            if (name.isString() && name.asString() == control::legParameterName(p)) {
                set = set.with(p);
            }
        }
    }
    clinical::LegModel leg;
    double expected = 0.0;
    if (const json::Value* c = legModel->find("centre_of_mass_m");
        c != nullptr && c->isArray() && c->asArray().size() == 3) {
        for (Eigen::Index k = 0; k < 3; ++k) {
            const json::Value& x = c->asArray()[static_cast<std::size_t>(k)];
            leg.centreOfMass[k] = x.isNumber() ? x.asNumber() : leg.centreOfMass[k];
        }
    }
    if (const json::Value* m = legModel->find("expected_leg_mass_kg");
        m != nullptr && m->isNumber()) {
        expected = m->asNumber();
    }
    control::LegLoad prior;
    prior.mass = expected;
    prior.centreOfMass = leg.centreOfMass;
    return RecordedEstimation{
        control::ReducedModel::forLeg(robot, set, prior), clinical::legBody(leg, expected)};
}

clinical::LegMassScale recordedLegMassScale(const clinical::SessionRecord& session)
{
    clinical::LegMassScale scale;
    try {
        const json::Value v = json::parse(session.estimatorParameters);
        const json::Value* s = v.find("leg_mass_scale");
        if (s == nullptr) {
            return scale;
        }
        const json::Value* offset = s->find("offset");
        const json::Value* perKg = s->find("per_kg");
        if (offset != nullptr && offset->isNumber() && perKg != nullptr && perKg->isNumber() &&
            perKg->asNumber() != 0.0) {
            scale.offset = offset->asNumber();
            scale.perKg = perKg->asNumber();
        }
    } catch (const json::ParseError&) {
        return scale;
    }
    return scale;
}

} // namespace genu::session
