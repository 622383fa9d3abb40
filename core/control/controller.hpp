#pragma once

// The control law of the paper's eq. 22 with the gravity term split as in section 3
// (design/algorithms.md, "Control law"), in two steps per tick:
//   command():  tau_PD = -Kp e - Kd e_dot
//               tau_c  = tau_PD + K_E theta_hat_k + G_NE   (+ F_f(q_dot) only with the optional
//                        feed-forward), then saturated by the drive limits;
//   learn():    after the safety supervisor, with the force that reached the drives,
//               tau_E = tau_applied - G_NE - F_f(q_dot) - f_inertial   (eq. 27)
//               steps the estimator to theta_hat_{k+1} for the next tick, or not: a tick that
//               saturated, that the supervisor held, or whose regressor is stale teaches nothing.
// Two refinements of eq. 27 keep out of the estimate what its model cannot explain: the force that
// accelerates the robot (f_inertial = M(q) q_ref_ddot + C(q, q_dot) q_dot from the dynamic model,
// the drives' reflected inertia included: known, and not gravity), and the rows of actuators inside
// the friction zone (slower than frictionZoneSpeed, or moving against their reference), where
// Coulomb friction changes sign or sticks and F_f(q_dot) is not the force friction takes: those
// rows of K_E and tau_E are zero.
//
// The estimate in use. Normally the estimator's. On a fault, holdTrustedEstimate() moves the
// compensation back to the estimate of trustHorizonSeconds before (from before the fault's cause:
// a knock or a frozen counter teaches the estimator for some ticks before a limit trips), and
// learning restarts from it when the supervisor runs again. resetEstimate() (a therapist's explicit
// action) returns to the model's initial estimate. Both blend over estimateBlendSeconds, so the
// commanded gravity never steps.

#include "core/control/estimator.hpp"
#include "core/control/reduced_model.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cstdint>

namespace genu::control {

// The paper's law has no friction feed-forward; it is a separate, explicit setting.
enum class FrictionFeedForward { Off, On };

// Whether a tick may teach the estimator (decided by the caller from the supervisor's verdict).
enum class Learning { Learn, Freeze };
// How the compensation reaches a trusted estimate: blended (the drives apply it), or at once (the
// drives are off: no force to step, and nothing should still use what a fault taught).
enum class EstimateBlend { Blended, AtOnce };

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
    // Below this speed (m/s) an actuator's row teaches nothing. Three times the 1 mm/s over which
    // Coulomb friction turns (robot-model.md), and above the 2 mm/s one encoder count per 10 ms
    // reads as.
    double frictionZoneSpeed = 0.003;
    // A fault falls back to the estimate in use this long before (s).
    double trustHorizonSeconds = 0.5;
    // The compensation reaches a trusted or reset estimate over this time (s).
    double estimateBlendSeconds = 0.3;
};

// K_E and tau_E of eq. 27 as learn() hands them to the estimator (the friction zone's rows zeroed),
// and q_dot: the one definition the controller and the offline replay of a recorded session share.
// Thread: real-time (no alloc, no lock, no throw).
void fillEstimatorForce(const ControlSettings& settings, const EstimatedRegressor& K_E,
    const Eigen::Vector4d& G_NE, const Eigen::Vector4d& tauApplied, const Eigen::Vector4d& qDot,
    const Eigen::Vector4d& qRefDot, const Eigen::Vector4d& inertialForce,
    EstimatorInput& out) noexcept;

// Settings from a robot description: the given gains, the drive limits
// (Drive::forcePerVolt * saturationVolts) and the description's friction.
ControlSettings controlSettingsFromDescription(
    const model::RobotDescription& robot, const model::Gains& gains);

// One tick's measurements.
struct ControlInput {
    FullGravityRegressor K_G = FullGravityRegressor::Zero(); // K_G(q) at the measured pose
    // False when this tick's pose could not be computed (forward kinematics failed): K_G is the
    // last good one, fit to hold with and never to learn from.
    bool regressorCurrent = true;
    Eigen::Vector4d e = Eigen::Vector4d::Zero();     // q - q_ref (m)
    Eigen::Vector4d e_dot = Eigen::Vector4d::Zero(); // q_dot - q_ref_dot (m/s)
    Eigen::Vector4d q_dot = Eigen::Vector4d::Zero(); // measured velocity (m/s)
    // The force that accelerates the robot along the reference (N): f_inertial of tau_E.
    Eigen::Vector4d inertialForce = Eigen::Vector4d::Zero();
    double dt = 0.0;       // measured period of this tick (s)
    bool weighing = false; // EstimatorInput::weighing
};

struct ControlOutput {
    Eigen::Vector4d tau_c = Eigen::Vector4d::Zero();   // commanded force after saturation (N)
    Eigen::Vector4d tau_PD = Eigen::Vector4d::Zero();  // PD part (N)
    Eigen::Vector4d gravity = Eigen::Vector4d::Zero(); // K_E theta_hat_k + G_NE (N)
    Eigen::Vector4d tau_E = Eigen::Vector4d::Zero();   // what the estimator was last given (N)
    bool saturated = false;                            // some actuator hit its force limit
};

struct PatientEffortInput; // patient_effort.hpp

class Controller {
public:
    // The estimator is configured by the caller and referenced, not owned; its estimate is where
    // theta_hat starts. Throws std::invalid_argument on invalid settings or an estimator whose EP
    // is not the model's.
    Controller(const ReducedModel& model, const ControlSettings& settings, Estimator& estimator);

    // The command of this tick with the estimate in use.
    // Thread: real-time (no alloc, no lock, no throw).
    const ControlOutput& command(const ControlInput& input) noexcept;
    // The estimator update of this tick, after command(): tauApplied is what reached the drives.
    // Never learns from a saturated command or a stale regressor, whatever `learning` says.
    // Thread: real-time (no alloc, no lock, no throw).
    void learn(const Eigen::Vector4d& tauApplied, Learning learning) noexcept;

    // Hands control to another configured estimator with the same EP, restarted from the estimate
    // in use; the commanded gravity term is unchanged. Returns false (and changes nothing)
    // otherwise. Thread: real-time (no alloc, no lock, no throw).
    bool switchEstimator(Estimator& next) noexcept;
    // New gains, reached over gainTransitionSeconds. Returns false (and changes nothing) for a
    // negative or non-finite gain.
    // Thread: real-time (no alloc, no lock, no throw).
    bool setGains(const Eigen::Vector4d& kp, const Eigen::Vector4d& kd) noexcept;
    // A fault whose cause began causeAgeSeconds ago: the newest estimate from before it (the
    // oldest kept when the run, or the history, is younger), with its uncertainty, until learning
    // resumes from it. 0: the estimate in use (nothing was learned from the cause); negative:
    // unknown, trustHorizonSeconds ago.
    // Thread: real-time (no alloc, no lock, no throw).
    void holdTrustedEstimate(
        double causeAgeSeconds = -1.0, EstimateBlend blend = EstimateBlend::Blended) noexcept;
    // The therapist's reset: the model's initial estimate, the estimator restarted from it.
    // Thread: real-time (no alloc, no lock, no throw).
    void resetEstimate() noexcept;

    // What the patient's effort this tick is estimated from (patient_effort.hpp): the regressor
    // split and the measurements of the last command(), the estimate in use, and tauApplied.
    // Thread: real-time (no alloc, no lock, no throw).
    void effortInput(const Eigen::Vector4d& tauApplied, PatientEffortInput& out) const noexcept;

    const ControlSettings& settings() const noexcept { return settings_; }
    const Estimator& estimator() const noexcept { return *estimator_; }
    // The last command(), with the tau_E of the last learn().
    const ControlOutput& lastOutput() const noexcept { return output_; }
    const ReducedModel& model() const noexcept { return model_; }
    // theta_hat in use: what the next tick's compensation uses (EP).
    const ParameterVector& estimate() const noexcept { return theta_; }
    // Its standard deviations (EP, zeros where none is known).
    const ParameterVector& uncertainty() const noexcept { return sigma_; }
    // True between holdTrustedEstimate() and the next learning tick.
    bool holdingTrustedEstimate() const noexcept { return holdingTrusted_; }
    // Gains in force at the next tick.
    Eigen::Vector4d currentKp() const noexcept;
    Eigen::Vector4d currentKd() const noexcept;
    std::uint64_t saturatedTicks() const noexcept { return saturatedTicks_; }
    std::uint64_t learningTicks() const noexcept { return learningTicks_; }

    // F_f(q_dot) of the settings (N).
    Eigen::Vector4d friction(const Eigen::Vector4d& q_dot) const noexcept;

private:
    // A quarter of the horizon apart: 6 s of history at the default 0.5 s, enough for a counter
    // that froze unseen seconds before it was found.
    static constexpr int kTrustSnapshots = 48;
    struct Snapshot {
        double time = 0.0;
        ParameterVector theta;
        ParameterVector sigma;
    };

    double rampFraction() const noexcept;
    void blendTowards(const ParameterVector& target) noexcept;
    void advanceBlend(double dt) noexcept;
    void takeSnapshot(const ParameterVector& theta, const ParameterVector& sigma) noexcept;
    void copyEstimatorEstimate() noexcept;

    ReducedModel model_;
    ControlSettings settings_;
    Estimator* estimator_;
    ParameterVector theta_; // in use
    ParameterVector sigma_;
    ParameterVector blendFrom_;   // where a blend started
    ParameterVector blendTarget_; // where it goes: the trusted or reset estimate
    double blendElapsed_ = 0.0;
    bool blending_ = false;
    bool holdingTrusted_ = false;
    ParameterVector trustedSigma_;
    Eigen::Vector4d kpFrom_, kdFrom_, kpTo_, kdTo_;
    double rampElapsed_ = 0.0;
    double time_ = 0.0; // s, sum of the ticks' periods
    std::array<Snapshot, kTrustSnapshots> snapshots_{};
    int snapshotCount_ = 0;
    int snapshotNext_ = 0;
    double lastSnapshot_ = -1e300;
    // This tick's measurements, kept for learn().
    EstimatedRegressor K_E_;
    Eigen::Vector4d G_NE_ = Eigen::Vector4d::Zero();
    Eigen::Vector4d qDot_ = Eigen::Vector4d::Zero();
    Eigen::Vector4d qRefDot_ = Eigen::Vector4d::Zero();
    Eigen::Vector4d inertialForce_ = Eigen::Vector4d::Zero();
    bool regressorCurrent_ = false;
    bool weighing_ = false;
    double dt_ = 0.0;
    Eigen::Vector4d e_ = Eigen::Vector4d::Zero();
    Eigen::Vector4d eDot_ = Eigen::Vector4d::Zero();
    EstimatorInput estimatorInput_;
    ControlOutput output_;
    std::uint64_t saturatedTicks_ = 0;
    std::uint64_t learningTicks_ = 0;
};

} // namespace genu::control
