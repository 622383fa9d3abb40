#pragma once

// Offline replay of an online estimator (WLS, Algorithm 1, or RLS, Algorithm 2) over recorded
// control ticks: the same step() sequence the controller makes, with dt from consecutive tick times
// (design/cli.md "estimator-replay"; clinical.md "Re-analysis"). One loop serves both the CLI's
// tick files and a recorded session's samples.

#include "core/control/controller.hpp"
#include "core/control/estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/reduced_model.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/robot_description.hpp"
#include "core/telemetry/sample.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace genu::control {

// Fills INPUT with tick K's K_E (already sized 4 x EP), tau_E, e and q_dot; returns its time (s).
using ReplayReader = std::function<double(std::size_t k, EstimatorInput& input)>;
// Sees the estimator after tick K at time T (estimate() is theta_hat_{k+1}).
using ReplayVisitor = std::function<void(std::size_t k, double t, const Estimator& estimator)>;

// Steps ESTIMATOR over TICKS recorded ticks in order. dt of a tick is its time minus the previous
// tick's (0 for the first), as the worker measures it.
void replayEstimator(
    Estimator& estimator, std::size_t ticks, const ReplayReader& read, const ReplayVisitor& visit);

// Which estimator a replay runs, and with what (algorithms.md defaults).
struct ReplayEstimatorSettings {
    EstimatorKind kind =
        EstimatorKind::RecursiveLeastSquares; // WindowLeastSquares or RecursiveLeastSquares
    WindowLeastSquaresOptions windowLeastSquares;
    RecursiveLeastSquaresOptions recursiveLeastSquares;
};

// The configured estimator, started from THETA0 (which replaces the options' theta0; RLS's empty
// initial covariance becomes 1e-5 I_EP). Throws std::invalid_argument on invalid options or
// another kind.
std::unique_ptr<Estimator> makeReplayEstimator(
    const ReplayEstimatorSettings& settings, const Eigen::VectorXd& theta0);

// What the controller handed its estimator on a recorded tick, rebuilt from the samples: K_G at the
// recorded pose split by the session's reduced model, the force that accelerated the robot (the
// dynamic model of the description with the session's prior leg on the platform, along the
// reference, whose velocity and acceleration come from the recorded q_ref by backward differences),
// and Controller's eq. 27 (fillEstimatorForce: the friction zone's rows zeroed). The live loop had
// the reference's exact velocity; the replay's differences lag it by half a tick.
class SampleEstimatorInput {
public:
    SampleEstimatorInput(const model::RobotDescription& robot, const ReducedModel& model,
        const model::InertialBody& leg);

    const ReducedModel& model() const noexcept { return model_; }
    // Fills INPUT (K_E resized to 4 x EP) from sample k, except dt; the earlier samples give the
    // reference's derivatives.
    void fill(std::span<const telemetry::Sample> samples, std::size_t k,
        EstimatorInput& input) const noexcept;

private:
    model::RobotDescription robot_;
    ReducedModel model_;
    model::DynamicModel dynamics_;
    ControlSettings settings_;
};

// An estimate over time: one entry per replayed tick.
struct EstimateSeries {
    int parameterCount = 0; // EP
    std::vector<double> t;  // s
    std::vector<std::array<double, telemetry::kMaxEstimated>>
        theta; // theta_hat_{k+1} (first EP entries)
    std::vector<std::array<double, telemetry::kMaxEstimated>>
        sigma; // its standard deviation, 0 where none
    EstimatorCounters counters;
};

// Replays a recorded session's SAMPLES through the estimator of SETTINGS, on the session's reduced
// model (what it estimated) with its prior leg. The replay starts from the estimate the session
// started with (the first sample's thetaHat), steps only on the ticks the session learned from
// (kFlagLearning; every tick of a session recorded before the flag existed), and weighs where the
// session weighed (kFlagWeighing), so that the two are compared on the same data. Throws
// std::invalid_argument when there are no samples, the settings are invalid, or the samples'
// estimatedCount is not the model's.
EstimateSeries replaySession(const model::RobotDescription& robot, const ReducedModel& model,
    const model::InertialBody& leg, std::span<const telemetry::Sample> samples,
    const ReplayEstimatorSettings& settings);

} // namespace genu::control
