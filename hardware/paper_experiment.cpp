#include "hardware/paper_experiment.hpp"

#include "core/control/adaptive_estimator.hpp"
#include "core/control/controller.hpp"
#include "core/control/fixed_estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/reduced_model.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/metrics/tracking_metrics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "hardware/clock.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/sim_robot.hpp"
#include "hardware/thread_name.hpp"
#include "hardware/worker.hpp"

#include <chrono>
#include <memory>
#include <random>
#include <limits>
#include <stdexcept>

namespace genu::hardware {

namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr double kPayloadCubeSide = 0.1; // m: the payloads are treated as compact blocks
constexpr double kMaxPayloadKg = 50.0;   // what the adaptive law's mass may add to the robot's

model::InertialBody payloadBody(const trajectory::PayloadChange& change)
{
    model::InertialBody b;
    b.mass = change.mass;
    b.centreOfMass = change.centreOfMass;
    b.inertia =
        Eigen::Matrix3d::Identity() * (change.mass * kPayloadCubeSide * kPayloadCubeSide / 6.0);
    return b;
}

std::unique_ptr<control::Estimator> makeEstimator(
    const ExperimentOptions& o, const control::ReducedModel& model)
{
    const control::ParameterVector initial = model.initialEstimate();
    const Eigen::VectorXd theta0 = initial;
    switch (o.controller) {
    case ExperimentController::PdG: {
        auto e = std::make_unique<control::FixedEstimator>();
        e->configure({theta0});
        return e;
    }
    case ExperimentController::Adaptive: {
        auto e = std::make_unique<control::AdaptiveEstimator>();
        control::AdaptiveEstimatorOptions a;
        a.theta0 = theta0;
        a.gamma0 = o.adaptiveGain * Eigen::MatrixXd::Identity(theta0.size(), theta0.size());
        a.lambda1 = o.adaptiveLambda;
        // Projection: the moving mass sum never below zero nor beyond what the platform can carry
        // on top of the robot; the other parameters are first moments of either sign.
        a.bounds.lower =
            Eigen::VectorXd::Constant(theta0.size(), -std::numeric_limits<double>::infinity());
        a.bounds.upper =
            Eigen::VectorXd::Constant(theta0.size(), std::numeric_limits<double>::infinity());
        a.bounds.lower[0] = 0.0;
        a.bounds.upper[0] = theta0[0] + kMaxPayloadKg;
        e->configure(a);
        return e;
    }
    case ExperimentController::WindowLeastSquares: {
        auto e = std::make_unique<control::WindowLeastSquares>();
        control::WindowLeastSquaresOptions w;
        w.theta0 = theta0;
        e->configure(w);
        return e;
    }
    case ExperimentController::RecursiveLeastSquares: {
        auto e = std::make_unique<control::RecursiveLeastSquares>();
        control::RecursiveLeastSquaresOptions r;
        r.theta0 = theta0;
        e->configure(r);
        return e;
    }
    }
    throw std::invalid_argument("experiment: unknown controller");
}

// Per-stage accumulators.
struct StageAccumulator {
    int index = 0;
    double tStart = 0.0, tEnd = 0.0;
    double payload = 0.0;
    double phi1True = 0.0;
    std::array<metrics::SignalStatistics, 4> error;
    metrics::SignalStatistics phi1Error;
};

} // namespace

const char* experimentControllerName(ExperimentController c) noexcept
{
    switch (c) {
    case ExperimentController::PdG:
        return "pdg";
    case ExperimentController::Adaptive:
        return "adaptive";
    case ExperimentController::WindowLeastSquares:
        return "wls";
    case ExperimentController::RecursiveLeastSquares:
        return "rls";
    }
    return "pdg";
}

model::RobotDescription calibratedTwin(const model::RobotDescription& description)
{
    model::RobotDescription twin = description;
    for (std::size_t i = 0; i < 3; ++i) {
        twin.friction[i].coulomb = kCalibratedExternalCoulomb;
    }
    twin.friction[3].coulomb = kCalibratedCentralCoulomb;
    // What the calibration vouches for: the external Coulomb to the 0.5 N that separated the fits
    // to the paper's PD+G column, the rest (not calibrated) to a tenth of its value.
    for (std::size_t i = 0; i < twin.friction.size(); ++i) {
        model::Friction& f = twin.friction[i];
        f.coulombUncertainty =
            i < 3 ? kCalibratedExternalCoulombUncertainty : kCalibrationShare * f.coulomb;
        f.viscousUncertainty = kCalibrationShare * f.viscous;
    }
    return twin;
}

model::Pose paperExperimentCentre()
{
    return model::Pose(0.12, 0.72, 12.0 * trajectory::kDegree, 0.0);
}

ExperimentOptions defaultExperimentOptions()
{
    ExperimentOptions o;
    o.believed = calibratedTwin(model::defaultRobotDescription());
    o.truth = o.believed;
    o.scenario.centre = paperExperimentCentre();
    return o;
}

ExperimentResult runPaperExperiment(const ExperimentOptions& options)
{
    const trajectory::Scenario scenario = trajectory::paperExperiment(options.scenario);
    const control::ReducedModel model =
        control::ReducedModel::fromDescription(options.believed, options.estimatedCount);
    std::unique_ptr<control::Estimator> estimator = makeEstimator(options, model);
    const control::ControlSettings control = [&] {
        control::ControlSettings s =
            control::controlSettingsFromDescription(options.believed, options.believed.paperGains);
        // The paper's estimator input (eq. 27) learns from every tick, at rest too.
        s.frictionZoneSpeed = 0.0;
        return s;
    }();

    SimRobotSettings twin;
    twin.truth = options.truth;
    twin.physicsRateHz = options.physicsRateHz;
    twin.integrator = options.integrator;
    twin.initialPose = scenario.trajectory.startPose();
    std::mt19937_64 random(options.seed);
    const double countZ = options.truth.drives[3].metresPerCount;
    twin.initialPose[1] += std::uniform_real_distribution<double>(0.0, countZ)(random);
    WorkerSettings ws;
    ws.periodSeconds = options.controlPeriodSeconds;
    ws.guiRingCapacity = 16;
    for (const InjectedFault& f : options.faults) {
        if (f.kind == InjectedFaultKind::DatabaseUnwritable) {
            throw std::invalid_argument(
                "--fault db-unwritable: only a recorded session (session run) has a database");
        }
    }
    applyInjectedFaults(options.faults, twin, ws);
    // The twin follows the virtual clock, so that an injected stall leaves the leg unguided for
    // its length as a real one would.
    VirtualClock clock;
    twin.clock = &clock;
    SimRobot robot(std::move(twin));
    robot.configure(options.controlPeriodSeconds);
    robot.activate();

    safety::SupervisorSettings supervision = safety::defaultSupervisorSettings(options.believed);
    supervision.trackingErrorMax = options.trackingErrorMax;
    ControlLoop loop(options.believed, model, control, {estimator.get()}, supervision,
        scenario.trajectory, options.controlPeriodSeconds);
    Worker worker(robot, clock, loop, ws);
    Command start;
    start.type = CommandType::Start;
    if (!worker.commands().push(start)) {
        throw std::logic_error("experiment: the worker's command ring refused the start");
    }

    ExperimentResult result;
    result.controller = experimentControllerName(options.controller);
    result.scenario = "paper-payload";
    const double duration = scenario.trajectory.duration();
    if (options.keepTrace) {
        result.trace.reserve(
            static_cast<std::size_t>(duration / options.controlPeriodSeconds) + 1000);
    }
    std::vector<StageAccumulator> stages;
    std::array<metrics::SignalStatistics, 4> error;
    std::array<metrics::VariationStatistics, 4> action;
    metrics::SignalStatistics phi1Error;
    metrics::VariationStatistics phi1Variation;
    std::size_t nextPayload = 0;
    // The transfer to the path's start and the ramp onto it take a few seconds at most.
    const auto maxTicks =
        static_cast<std::uint64_t>((duration + 60.0) / options.controlPeriodSeconds);

    const auto wallStart = std::chrono::steady_clock::now();
    worker.begin();
    telemetry::Sample sample;
    Event event;
    std::uint64_t holdTicksLeft = 0;
    bool faulted = false;
    const ScopedThreadName name(kRealtimeThreadName); // this thread runs the ticks
    for (std::uint64_t k = 0; k < maxTicks; ++k) {
        worker.runTicks(1);
        while (worker.guiSamples().pop(sample)) { }
        while (worker.events().pop(event)) { }
        const safety::SafetyState state = loop.supervisor().state();
        const double phi1True = robot.movingMass() + robot.payloadMass();
        while (worker.recordedSamples().pop(sample)) {
            if (options.keepTrace) {
                TraceRow row;
                row.t = sample.t;
                row.stage = sample.stage;
                row.state = state;
                row.qRef = sample.qRef;
                row.q = sample.q;
                row.e = sample.e;
                row.tau = sample.tau;
                const model::ActuatorVector qTrue = robot.trueQ();
                for (std::size_t j = 0; j < 4; ++j) {
                    row.qTrue[j] = qTrue[static_cast<Eigen::Index>(j)];
                    row.tauApplied[j] = robot.appliedForce()[static_cast<Eigen::Index>(j)];
                }
                for (std::size_t j = 0; j < 4; ++j) {
                    row.poseTrue[j] = robot.state().pose[static_cast<Eigen::Index>(j)];
                }
                row.theta = sample.thetaHat;
                row.estimatedCount = sample.estimatedCount;
                row.phi1True = phi1True;
                result.trace.push_back(row);
            }
            if (state != safety::SafetyState::Running) {
                continue;
            }
            if (stages.empty() || stages.back().index != sample.stage) {
                StageAccumulator s;
                s.index = sample.stage;
                s.tStart = sample.t;
                stages.push_back(s);
            }
            StageAccumulator& s = stages.back();
            s.tEnd = sample.t;
            s.payload = robot.payloadMass();
            s.phi1True = phi1True;
            for (std::size_t j = 0; j < 4; ++j) {
                const double eMm = sample.e[j] * kMillimetresPerMetre;
                s.error[j].add(eMm);
                error[j].add(eMm);
                action[j].add(sample.tau[j]);
            }
            const double dPhi = sample.thetaHat[0] - phi1True;
            s.phi1Error.add(dPhi);
            phi1Error.add(dPhi);
            phi1Variation.add(sample.thetaHat[0]);
        }
        // Payloads go on when the path reaches their time (the path lags the clock by the
        // transfer).
        if (state == safety::SafetyState::Running) {
            const double pathTime = loop.supervisor().player().pathTime();
            while (nextPayload < scenario.payloads.size() &&
                scenario.payloads[nextPayload].time <= pathTime + 1e-9) {
                robot.setPayload(payloadBody(scenario.payloads[nextPayload++]));
            }
        }
        if (state == safety::SafetyState::Completed) {
            break;
        }
        // A fault: the run holds on for a while, so that the trace shows what the hold does, then
        // ends.
        if (state == safety::SafetyState::Fault && !faulted) {
            faulted = true;
            holdTicksLeft = static_cast<std::uint64_t>(
                std::llround(options.holdAfterFaultSeconds / options.controlPeriodSeconds));
        }
        if (faulted && holdTicksLeft-- == 0) {
            break;
        }
    }
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    const safety::SafetyState finalState = loop.supervisor().state();
    result.completed = finalState == safety::SafetyState::Completed && !faulted;
    if (!result.completed) {
        result.fault = safety::safetyFaultName(loop.supervisor().fault());
    }
    for (const StageAccumulator& s : stages) {
        StageResult r;
        r.index = s.index;
        r.tStart = s.tStart;
        r.tEnd = s.tEnd;
        r.payloadKg = s.payload;
        r.phi1True = s.phi1True;
        r.phi1Mae = s.phi1Error.meanAbsolute();
        for (std::size_t j = 0; j < 4; ++j) {
            r.maeMm[j] = s.error[j].meanAbsolute();
        }
        result.stages.push_back(r);
    }
    for (std::size_t j = 0; j < 4; ++j) {
        result.maeMm[j] = error[j].meanAbsolute();
        result.stdMm[j] = error[j].standardDeviation();
        result.rvControlN[j] = action[j].relativeVariation();
    }
    result.phi1Mae = phi1Error.meanAbsolute();
    result.rvPhi1 = phi1Variation.relativeVariation();
    result.estimatorSolves = loop.controller().estimator().counters().solves;
    result.simulatedSeconds = robot.time();
    result.deadlineMisses = worker.statistics().missedDeadlines();
    return result;
}

} // namespace genu::hardware
