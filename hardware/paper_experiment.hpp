#pragma once

// The paper's payload experiment (section 4.1; algorithms.md, "The paper's payload experiment") run
// headless on the digital twin: the worker on a virtual clock with a ControlLoop (the same code as
// in real time), the scenario's payloads placed on the twin when the supervisor's path reaches
// their times, and the metrics of algorithms.md per stage and overall.

#include "core/model/robot_description.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/sim_robot.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace genu::hardware {

enum class ExperimentController : std::uint8_t { PdG, Adaptive, WindowLeastSquares, RecursiveLeastSquares };

// "pdg", "adaptive", "wls", "rls".
const char* experimentControllerName(ExperimentController c) noexcept;

struct ExperimentOptions {
    ExperimentController controller = ExperimentController::PdG;
    int estimatedCount = 1;      // EP
    std::uint64_t seed = 1;      // places the twin's start within one encoder count (quantization phase)
    trajectory::PaperExperimentParameters scenario;
    model::RobotDescription believed; // the controller's description
    model::RobotDescription truth;    // the twin's
    double controlPeriodSeconds = 0.01;
    double physicsRateHz = 1000.0;
    // Heun halves RK4's cost; on the payload scenario the two agree to a few micrometres of MAE.
    SimIntegrator integrator = SimIntegrator::Heun;
    // The adaptive law (eq. 23-24): Gamma0 = adaptiveGain I, lambda1. The paper gives no values
    // ("trial and error"); the defaults give a mass-estimate time constant of about 2 s on CF1
    // (Gamma0 lambda1 sum_i Y_i^2 / Kp_i ~ 0.5 /s at the centre pose).
    double adaptiveGain = 10.0;
    double adaptiveLambda = 10.0;
    // The supervisor's tracking-error trip (m): the paper's PD+G run carries an uncompensated 25 kg,
    // which on the twin costs more than the clinical default of 10 mm on q23.
    double trackingErrorMax = 0.03;

    bool keepTrace = false;
};

// The external limbs' Coulomb friction of the twin calibrated so that PD+G reproduces the paper's
// PDG stage 1, 3 and 5 MAE on q23 (0.85 mm; docs/experiment.md). The description's proposed 25 N
// alone costs 25 N / Kp = 4.3 mm of tracking error, five times what the real robot shows.
inline constexpr double kCalibratedExternalCoulomb = 4.5; // N

// The twin of genu-cli experiment: the description with its external limbs' Coulomb friction at
// kCalibratedExternalCoulomb (the only calibrated value).
model::RobotDescription calibratedTwin(const model::RobotDescription& description);

// The built-in CF1 description for the controller, its calibrated twin for the plant, the paper's
// gains: the defaults of genu-cli experiment.
ExperimentOptions defaultExperimentOptions();

struct TraceRow {
    double t = 0.0;
    int stage = 0;
    std::array<double, 4> qRef{}, q{}, e{}, tau{};
    double theta1 = 0.0;
    double phi1True = 0.0;
};

struct StageResult {
    int index = 0;
    double tStart = 0.0, tEnd = 0.0; // s, first and last tick of the stage
    double payloadKg = 0.0;          // on the platform during the stage's exercise
    std::array<double, 4> maeMm{};
    double phi1True = 0.0;           // kg, during the stage's exercise
    double phi1Mae = 0.0;            // kg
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
    bool completed = false;          // the supervisor reached the end of the path without a fault
    std::string fault;               // the supervisor's fault when not completed
    std::vector<TraceRow> trace;     // keepTrace only
};

// Throws std::invalid_argument on invalid options (EP, descriptions, controller settings).
ExperimentResult runPaperExperiment(const ExperimentOptions& options);

} // namespace genu::hardware
