#pragma once

// The control law of the paper's eq. 22 with the gravity term split as in section 3
// (design/algorithms.md, "Control law"):
//   tau_PD = -Kp e - Kd e_dot
//   tau_c  = tau_PD + K_E theta_hat_k + G_NE   (+ F_f(q_dot) only with the optional feed-forward),
//            then saturated by the drive limits
//   tau_E  = tau_c - G_NE - F_f(q_dot)  (eq. 27, before saturation; = tau_PD + K_E theta_hat_k - F_f
//            without feed-forward)
// One tick commands with the current estimate theta_hat_k, then steps the estimator with this tick's
// (K_E, tau_E, e, q_dot) to get theta_hat_{k+1} for the next tick.

#include "core/control/estimator.hpp"
#include "core/control/reduced_model.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cstdint>

namespace genu::control {

// The paper's law has no friction feed-forward; it is a separate, explicit setting.
enum class FrictionFeedForward { Off, On };

struct ControlSettings {
    Eigen::Vector4d kp = Eigen::Vector4d::Zero();         // Kp per actuator (N/m), >= 0
    Eigen::Vector4d kd = Eigen::Vector4d::Zero();         // Kd per actuator (N s/m), >= 0
    Eigen::Vector4d forceLimit = Eigen::Vector4d::Zero(); // |tau_c| bound per actuator (N), > 0
    // F_f(q_dot) the controller believes (model::frictionForce): Coulomb + viscous coefficients and
    // the law, sign(q_dot) as identified by default.
    std::array<model::Friction, model::kActuatorCount> friction{};
    model::FrictionLaw frictionLaw = model::FrictionLaw::Sign;
    FrictionFeedForward frictionFeedForward = FrictionFeedForward::Off;
    // Gains changed while running move linearly to the new values over this time (s), so that the
    // commanded force does not jump; 0 switches at once.
    double gainTransitionSeconds = 0.5;
};

// Settings from a robot description: the given gains, the drive limits
// (Drive::forcePerVolt * saturationVolts) and the description's friction.
ControlSettings controlSettingsFromDescription(const model::RobotDescription& robot, const model::Gains& gains);

// One tick's measurements.
struct ControlInput {
    FullGravityRegressor K_G = FullGravityRegressor::Zero(); // K_G(q) at the measured pose
    Eigen::Vector4d e = Eigen::Vector4d::Zero();             // q - q_ref (m)
    Eigen::Vector4d e_dot = Eigen::Vector4d::Zero();         // q_dot - q_ref_dot (m/s)
    Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();         // measured velocity (m/s)
    double dt = 0.0;                                         // measured period of this tick (s)
};

struct ControlOutput {
    Eigen::Vector4d tau_c = Eigen::Vector4d::Zero();       // commanded force after saturation (N)
    Eigen::Vector4d tau_PD = Eigen::Vector4d::Zero();      // PD part (N)
    Eigen::Vector4d gravity = Eigen::Vector4d::Zero();     // K_E theta_hat_k + G_NE (N)
    Eigen::Vector4d tau_E = Eigen::Vector4d::Zero();       // what the estimator was given (N)
    bool saturated = false;                                // some actuator hit its force limit
};

class Controller {
public:
    // The estimator is configured by the caller and referenced, not owned; its current estimate is
    // theta_hat, and theta_NE = Phi_rel(EP+1:NR) of the model. Throws std::invalid_argument on
    // invalid settings or an estimator with more parameters than the model has relevant ones.
    Controller(const ReducedModel& model, const ControlSettings& settings, Estimator& estimator);

    // Thread: real-time (no alloc, no lock, no throw).
    const ControlOutput& tick(const ControlInput& input) noexcept;

    // Hands control to another configured estimator, restarted from the current estimate of the
    // first EP' relevant parameters; the rest is held at its current value. The commanded gravity
    // term is unchanged by the switch. Returns false (and changes nothing) when EP' is not 1..NR.
    // Thread: real-time (no alloc, no lock, no throw).
    bool switchEstimator(Estimator& next) noexcept;
    // New gains, reached over gainTransitionSeconds. Returns false (and changes nothing) for a
    // negative or non-finite gain.
    // Thread: real-time (no alloc, no lock, no throw).
    bool setGains(const Eigen::Vector4d& kp, const Eigen::Vector4d& kd) noexcept;
    // After a fault: the relevant parameters back to Phi_rel, the estimator restarted from them, the
    // gains at their targets.
    // Thread: real-time (no alloc, no lock, no throw).
    void reset() noexcept;

    const Estimator& estimator() const noexcept { return *estimator_; }
    const ReducedModel& model() const noexcept { return model_; }
    // [theta_hat; theta_NE]: the relevant parameters the next tick commands with (NR).
    const ParameterVector& relevantEstimate() const noexcept { return phi_; }
    // Gains in force at the next tick.
    Eigen::Vector4d currentKp() const noexcept;
    Eigen::Vector4d currentKd() const noexcept;
    std::uint64_t saturatedTicks() const noexcept { return saturatedTicks_; }

    // F_f(q_dot) of the settings (N).
    Eigen::Vector4d friction(const Eigen::Vector4d& q_dot) const noexcept;

private:
    double rampFraction() const noexcept;

    ReducedModel model_;
    ControlSettings settings_;
    Estimator* estimator_;
    ParameterVector phi_;
    Eigen::Vector4d kpFrom_, kdFrom_, kpTo_, kdTo_;
    double rampElapsed_ = 0.0;
    RelevantRegressor relevantRegressor_;
    EstimatorInput estimatorInput_;
    ControlOutput output_;
    std::uint64_t saturatedTicks_ = 0;
};

} // namespace genu::control
