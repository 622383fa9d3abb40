#pragma once

// The paper's payload experiment (section 4.1; algorithms.md, "The paper's payload experiment") run
// headless on the digital twin: the worker on a virtual clock with a ControlLoop (the same code as
// in real time), the scenario's payloads placed on the twin when the supervisor's path reaches
// their times, and the metrics of algorithms.md per stage and overall.

#include "core/model/robot_description.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "core/telemetry/sample.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/fault_injection.hpp"
#include "hardware/sim_robot.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace genu::hardware {

enum class ExperimentController : std::uint8_t {
    PdG,
    Adaptive,
    WindowLeastSquares,
    RecursiveLeastSquares
};

// "pdg", "adaptive", "wls", "rls".
const char* experimentControllerName(ExperimentController c) noexcept;

struct ExperimentOptions {
    ExperimentController controller = ExperimentController::PdG;
    int estimatedCount = 1; // EP
    std::uint64_t seed = 1; // places the twin's start within one encoder count (quantization phase)
    trajectory::PaperExperimentParameters scenario;
    model::RobotDescription believed; // the controller's description
    model::RobotDescription truth;    // the twin's
    double controlPeriodSeconds = 0.01;
    double physicsRateHz = 1000.0;
    // Heun halves RK4's cost; on the payload scenario the two agree to a few micrometres of MAE.
    SimIntegrator integrator = SimIntegrator::Heun;
    // The adaptive law (eq. 23-24): Gamma0 = adaptiveGain I, lambda1. The paper gives no values
    // (its constants were tuned by a genetic algorithm); Gamma0 = 100 I is the smallest decade at
    // which the adaptive controller tracks clearly better than PD+G in the payload-free stages, as
    // the paper's does (0.32 against 0.85 mm); at 10 I it tracks like PD+G (docs/experiment.md).
    double adaptiveGain = 100.0;
    double adaptiveLambda = 10.0;
    // The supervisor's tracking-error trip (m): the clinical default.
    double trackingErrorMax = 0.010;
    // Faults injected into the twin or the worker (db-unwritable is not one of this run's). After a
    // fault latches the run goes on holding for holdAfterFaultSeconds, then ends.
    std::vector<InjectedFault> faults;
    double holdAfterFaultSeconds = 2.0;

    bool keepTrace = false;
};

// The calibration of docs/experiment.md, the only one: the Coulomb friction of the limbs, proposed
// values in robot-model.md. External limbs: the best fit of PD+G's q23 MAE in the payload-free
// stages 1, 3, 5 to the paper's (0.85 0.85 0.83 mm; 4.5 N gives 0.84 0.72 0.72, 5.0 N 0.91 0.78
// 0.78); the proposed 25 N alone costs 25 N / Kp = 4.3 mm. Central limb: the proposed 100 N
// costs 100 N / 65000 N/m = 1.5 mm on q42, which keeps WLS's error gate (mean |e| > et = 1 mm) open
// nearly every tick (30,000 solves in 580 s) where the paper's WLS "performs very few estimations".
inline constexpr double kCalibratedExternalCoulomb = 5.0;            // N
inline constexpr double kCalibratedCentralCoulomb = 30.0;            // N
inline constexpr double kCalibratedExternalCoulombUncertainty = 0.5; // N (standard deviation)
inline constexpr double kCalibrationShare =
    0.1; // of the uncalibrated coefficients, as their standard deviation

// The description with the calibrated friction. The controller believes it as well (its friction
// model is the identified one, algorithms.md "Offline identification" step 1); the twin differs
// from the controller's belief only when a separate twin description is given.
model::RobotDescription calibratedTwin(const model::RobotDescription& description);

// The centre of the scenario's motion and its holds, X = (x_m, z_m, theta, psi): not given by the
// paper. A horizontal platform at the stroke-feasible heights of CF1 lies within 1.3 deg (OTS) of
// the Type II singularity margin, and a stale 25 kg estimate when the payload comes off drives it
// into the singularity (docs/experiment.md); here the central limb is near vertical (the payload
// loads the external limbs about as little as the paper's PD+G column implies) and theta = 12 deg
// keeps the margin, as the lab's own identification trajectories at x = 0.1 m do (theta 11-20 deg).
model::Pose paperExperimentCentre();

// The built-in CF1 description with the calibrated friction for the controller and the twin, the
// scenario centred at paperExperimentCentre(), the paper's gains: the defaults of genu-cli
// experiment.
ExperimentOptions defaultExperimentOptions();

struct TraceRow {
    double t = 0.0;
    int stage = 0;
    safety::SafetyState state = safety::SafetyState::Idle;
    std::array<double, 4> qRef{}, q{}, qTrue{}, e{}, tau{}, tauApplied{};
    std::array<double, 4> poseTrue{}; // the twin's X = (x_m, z_m, theta, psi)
    std::array<double, telemetry::kMaxEstimated>
        theta{}; // the estimate the compensation used (first EP)
    int estimatedCount = 0;
    double phi1True = 0.0;
};

struct StageResult {
    int index = 0;
    double tStart = 0.0, tEnd = 0.0; // s, first and last tick of the stage
    double payloadKg = 0.0;          // on the platform during the stage's exercise
    std::array<double, 4> maeMm{};
    double phi1True = 0.0; // kg, during the stage's exercise
    double phi1Mae = 0.0;  // kg
};

struct ExperimentResult {
    std::string controller;
    std::string scenario;
    std::vector<StageResult> stages;
    std::array<double, 4> maeMm{}, stdMm{}, rvControlN{};
    double phi1Mae = 0.0;
    double rvPhi1 = 0.0;
    std::uint64_t estimatorSolves = 0;
    double simulatedSeconds = 0.0;
    double wallSeconds = 0.0;
    std::uint64_t deadlineMisses = 0;
    bool completed = false;      // the supervisor reached the end of the path without a fault
    std::string fault;           // the supervisor's fault when not completed
    std::vector<TraceRow> trace; // keepTrace only
};

// Throws std::invalid_argument on invalid options (EP, descriptions, controller settings).
ExperimentResult runPaperExperiment(const ExperimentOptions& options);

} // namespace genu::hardware
