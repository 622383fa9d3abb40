#pragma once

// The online estimators of the gravitational term of the paper (section 3): one interface for the
// PD+G baseline, the adaptive law (eq. 22-24), WLS (Algorithm 1) and RLS (Algorithm 2), with the
// rules of design/algorithms.md where the paper's pseudocode is ambiguous.

#include <Eigen/Core>

#include <cstdint>

namespace genu::control {

// At most 8 relevant parameters (the paper's Table 4), hence at most 8 estimated ones (EP).
inline constexpr int kMaxRelevantParameters = 8;
inline constexpr int kMaxEstimatedParameters = 8;

// K_E: the regressor columns of the estimated parameters, 4 x EP (force per parameter unit).
using EstimatedRegressor = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxEstimatedParameters>;
// theta: estimated parameters (kg, kg m), EP x 1; also used for the 8 relevant values Phi_rel.
using ParameterVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxEstimatedParameters, 1>;
// EP x EP matrices: covariances, gains, Gram matrices.
using ParameterMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
    kMaxEstimatedParameters, kMaxEstimatedParameters>;

enum class EstimatorKind {
    Fixed,
    Adaptive,
    WindowLeastSquares,
    WindowLeastSquaresDirect,
    RecursiveLeastSquares
};

const char* estimatorKindName(EstimatorKind kind) noexcept;

// The plausible values of what is estimated (EP each; both empty: unbounded): a mass never
// negative nor beyond what the platform carries, a leg's first moments within its reach. The
// adaptive law projects onto the box; WLS refuses a solution outside it, or one whose band spans
// more than a quarter of it (the window saw too little to pin it down).
struct ParameterBounds {
    Eigen::VectorXd lower;
    Eigen::VectorXd upper;

    bool empty() const noexcept { return lower.size() == 0 && upper.size() == 0; }
};

// What one control tick hands the estimator (algorithms.md, "Control law" and "WLS").
struct EstimatorInput {
    EstimatedRegressor K_E; // 4 x EP regressor at the measured q
    Eigen::Vector4d tau_E =
        Eigen::Vector4d::Zero();                 // eq. 27: force left for the estimated part (N)
    Eigen::Vector4d e = Eigen::Vector4d::Zero(); // q - q_ref (m)
    Eigen::Vector4d e_dot =
        Eigen::Vector4d::Zero(); // q_dot - q_ref_dot (m/s), for the adaptive law
    Eigen::Vector4d q_dot = Eigen::Vector4d::Zero(); // measured actuator velocities (m/s)
    double dt = 0.0;                                 // measured period of this tick (s)
    // The tick belongs to the session's weighing phase (docs/leg-mass.md): WLS identifies whatever
    // the tracking error, so that a leg the prior already compensates well is still measured.
    bool weighing = false;
};

// Running counts since configure() or the last reset().
struct EstimatorCounters {
    std::uint64_t steps = 0;
    std::uint64_t solves = 0; // WLS: least-squares solutions computed (window full and accepted)
    std::uint64_t accepted =
        0; // WLS: samples taken into the window; RLS: ticks that applied lambda_f
    std::uint64_t rejected = 0; // WLS: candidates refused by the condition or velocity gate; RLS:
                                // ticks held at lambda_f = 1
    std::uint64_t dropped = 0;  // WLS: oldest samples discarded while idle
    std::uint64_t refused = 0;  // WLS: solutions refused by the bounds (ParameterBounds)
};

class Estimator {
public:
    virtual ~Estimator() = default;

    virtual EstimatorKind kind() const noexcept = 0;
    // EP, fixed by configure().
    virtual int parameterCount() const noexcept = 0;
    // Restarts from theta0 (size EP) with the state of a fresh configure(): empty window, initial
    // covariance, zero counters. A controller switching estimators uses it so that the new one
    // starts from the current estimate. Thread: real-time (no alloc, no lock, no throw).
    virtual void reset(const ParameterVector& theta0) noexcept = 0;
    // Learning continues from theta (size EP), as from an estimate this estimator made: what it
    // learned since is forgotten (WLS: the window), what it knows of its own accuracy is kept (WLS:
    // the last solution's standard errors; RLS: Sigma and its noise variance), and so are the
    // counters. After a fault the controller restarts from the estimate it trusts. Thread:
    // real-time (no alloc, no lock, no throw).
    virtual void restart(const ParameterVector& theta) noexcept = 0;
    // One tick: takes this tick's sample, leaves theta_hat_{k+1} in estimate().
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void step(const EstimatorInput& input) noexcept = 0;
    virtual const ParameterVector& estimate() const noexcept = 0;
    // One standard deviation per estimate; empty when the method has none.
    virtual ParameterVector uncertainty() const noexcept { return ParameterVector(); }
    virtual EstimatorCounters counters() const noexcept = 0;
};

// Validation shared by the configure() of every estimator; throws std::invalid_argument naming
// `what`.
namespace detail {
int validatedParameterCount(const Eigen::VectorXd& theta0, const char* what);
void requireNonNegative(double value, const char* what);
void requirePositiveDefinite(const Eigen::MatrixXd& m, Eigen::Index size, const char* what);
// The box of `bounds` (infinite where empty) with theta0 inside; throws std::invalid_argument.
void resolveBounds(const ParameterBounds& bounds, const Eigen::VectorXd& theta0, const char* what,
    ParameterVector& lower, ParameterVector& upper);
} // namespace detail

} // namespace genu::control
