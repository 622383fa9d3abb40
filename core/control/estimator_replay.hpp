#pragma once

// Offline replay of an online estimator (WLS, Algorithm 1, or RLS, Algorithm 2) over recorded control
// ticks: the same step() sequence the controller makes, with dt from consecutive tick times
// (design/cli.md "estimator-replay"; clinical.md "Re-analysis"). One loop serves both the CLI's
// tick files and a recorded session's samples.

#include "core/control/estimator.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/reduced_model.hpp"
#include "core/control/window_least_squares.hpp"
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
void replayEstimator(Estimator& estimator, std::size_t ticks, const ReplayReader& read, const ReplayVisitor& visit);

// Which estimator a replay runs, and with what (algorithms.md defaults).
struct ReplayEstimatorSettings {
    EstimatorKind kind = EstimatorKind::RecursiveLeastSquares; // WindowLeastSquares or RecursiveLeastSquares
    WindowLeastSquaresOptions windowLeastSquares;
    RecursiveLeastSquaresOptions recursiveLeastSquares;
};

// The configured estimator, started from THETA0 (which replaces the options' theta0; RLS's empty
// initial covariance becomes 1e-5 I_EP). Throws std::invalid_argument on invalid options or
// another kind.
std::unique_ptr<Estimator> makeReplayEstimator(const ReplayEstimatorSettings& settings, const Eigen::VectorXd& theta0);

// What the controller handed its estimator on a recorded tick, rebuilt from the Sample: K_G at the
// recorded pose split into K_E and G_NE by the reduced model, and eq. 27
//   tau_E = tau - G_NE  (- F_f(q_dot), sign law, with the friction feed-forward).
// The recorded tau is the force after saturation: on ticks flagged kFlagSaturated tau_E is the
// clamped one, not the controller's (the worker's estimator saw the unclamped force).
class SampleEstimatorInput {
public:
    // Throws std::invalid_argument on a bad EP (as ReducedModel).
    SampleEstimatorInput(const model::RobotDescription& robot, int estimatedCount, bool frictionFeedForward);

    int estimatedCount() const noexcept { return model_.estimatedCount(); }
    const ReducedModel& model() const noexcept { return model_; }
    // Fills INPUT (K_E resized to 4 x EP) except dt.
    void fill(const telemetry::Sample& sample, EstimatorInput& input) const noexcept;

private:
    model::RobotDescription robot_;
    ReducedModel model_;
    bool frictionFeedForward_;
};

// An estimate over time: one entry per replayed tick.
struct EstimateSeries {
    int parameterCount = 0;                                         // EP
    std::vector<double> t;                                          // s
    std::vector<std::array<double, telemetry::kMaxEstimated>> theta; // theta_hat_{k+1} (first EP entries)
    std::vector<std::array<double, telemetry::kMaxEstimated>> sigma; // its standard deviation, 0 where none
    EstimatorCounters counters;
};

// Replays a recorded session's SAMPLES through the estimator of SETTINGS. EP is the session's
// (the samples' estimatedCount; 1 when it recorded none), and the replay starts from the estimate
// the session started with (the first sample's thetaHat), so that the two are compared from the
// same point. Throws std::invalid_argument when there are no samples or the settings are invalid.
EstimateSeries replaySession(const model::RobotDescription& robot, std::span<const telemetry::Sample> samples,
                             const ReplayEstimatorSettings& settings, bool frictionFeedForward = false);

} // namespace genu::control
