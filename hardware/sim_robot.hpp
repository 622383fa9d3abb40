#pragma once

// The digital twin (the `sim` backend, the default robot everywhere): a RobotIo whose plant is the
// core's forward dynamics (M q_ddot + C q_dot + G + F_f = tau + tau_ext, DynamicModel) integrated
// with RK4 at a physics rate of its own (>= 1 kHz, independent of the control period), with its
// own "true" RobotDescription, so that the controller's model mismatch is real and configurable.
// Around the plant, what robot-model.md ("Transmission, drives, sensing") says sits between the
// software and the mechanics:
//   - drives: volts = tau / forcePerVolt, saturated to +/- saturationVolts, quantized by the DAC
//     (dacBits over the bipolar range, 0 V exact), then a first-order current loop (time constant
//     currentLoopTimeConstant) from the commanded to the applied force;
//   - encoders: counters of metresPerCount (floor, as a counter truncates);
//   - brakes: applied while inactive or faulted (the platform does not move);
//   - friction: the description's, smooth (Fc tanh(q_dot / v_eps) + Fv q_dot);
//   - the patient: a leg as a rigid body on the platform, passive, or active with a scripted
//     voluntary wrench; payloads placed and removed at scripted times;
//   - mechanical end stops at the strokes (the description's limits): a stiff, damped spring that
//     only pushes, so that a knock or a fall cannot take an actuator out of its stroke;
//   - injected faults: encoder freeze or jump, drive fault, command timeout, sudden external force.
// The plant advances one control period at each read() after the first (the command written in
// the previous tick acts over the period, zero-order held as a DAC holds it), so that a run is
// deterministic whatever the clock. Given a clock (SimRobotSettings::clock, the real one in a live
// session), it instead integrates, in whole physics steps, up to the clock's time of each read:
// a late tick finds the platform where a real one would be after the stall. Either way each
// reading is stamped with the twin time its encoders were sampled at (RobotReading::sampleTime).

#include "core/model/dynamic_model.hpp"
#include "core/model/robot_description.hpp"
#include "hardware/clock.hpp"
#include "hardware/paced_patient.hpp"
#include "hardware/robot_io.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace genu::hardware {

// A rigid body fixed to the platform from `time` on (twin time, s); mass 0 removes it.
struct ScheduledPayload {
    double time = 0.0;
    model::InertialBody body; // COM and inertia in M
};

// A scripted wrench on the platform: raised-cosine ramps of rampSeconds at both ends, so that a
// voluntary effort starts and ends smoothly.
struct ScriptedWrench {
    double start = 0.0;    // s, twin time
    double duration = 0.0; // s
    double rampSeconds = 0.0;
    model::PlatformWrench wrench; // at full strength
    // N, besides the wrench: a force at the wrench's point along the direction the platform's
    // centre moves in the x-z plane (> 0 helps the motion, < 0 resists it). As a patient does, it
    // follows the stroke, not each instant: the direction is that of the velocity low-passed over
    // kMotionFilterSeconds, held while that is slower than kMotionSpeedMin, and the force fades
    // out (kMotionFadeSeconds) around a reversal and back in after it. A force in proportion to
    // the speed would be a negative damper the position control cannot hold.
    double alongMotion = 0.0;
};
inline constexpr double kMotionFilterSeconds = 0.2;
inline constexpr double kMotionSpeedMin = 0.005; // m/s
inline constexpr double kMotionFadeSeconds = 0.2;

enum class SimFaultKind : std::uint8_t {
    EncoderFreeze,  // the actuator's counter stops changing
    EncoderJump,    // the actuator's counter jumps by `counts`
    DriveFault,     // the actuator's drive loses its enable: no force from it
    CommandTimeout, // writes stop reaching the drives (a lost link); the timeout then trips
    ExternalForce,  // a sudden wrench on the platform for `duration` (a knock, a hand)
};

struct SimFault {
    SimFaultKind kind = SimFaultKind::EncoderFreeze;
    double time = 0.0;            // s, twin time it starts
    int actuator = 0;             // 0..3 (encoder and drive faults)
    std::int64_t counts = 0;      // EncoderJump
    double duration = 0.0;        // ExternalForce (s)
    model::PlatformWrench wrench; // ExternalForce
    // Whether the backend itself notices and latches RobotFault (a drive's fault output, a
    // counter's error flag). An unreported encoder fault only shows in the readings: the supervisor
    // must find it.
    bool reported = true;
};

// How the twin integrates the plant between physics steps. forwardDynamics is the cost: RK4 takes
// four evaluations per step, Heun (explicit trapezoid, second order) two, semi-implicit Euler one.
// At 1 kHz the plant's fastest pole (the smoothed friction's slope over the moving inertia, a few
// hundred 1/s on CF1) stays well inside all three stability regions.
enum class SimIntegrator : std::uint8_t { RungeKutta4, Heun, SemiImplicitEuler };

struct SimRobotSettings {
    model::RobotDescription truth; // the plant's parameters (may differ from the controller's)
    double physicsRateHz =
        1000.0; // physics steps per second; rounded to whole steps per control period
    SimIntegrator integrator = SimIntegrator::RungeKutta4;
    model::Pose initialPose = model::Pose::Zero(); // where the platform rests at configure()
    // The drives' watchdog: no write for longer latches CommandTimeout (drives off, brakes on);
    // 0 takes the truth's RobotDescription::watchdogTimeoutSeconds.
    double commandTimeoutSeconds = 0.0;
    bool legPresent = false;
    model::InertialBody leg; // the patient's leg (with the boot) as one rigid body in M
    std::vector<ScriptedWrench> voluntary;  // an active patient's effort (empty: passive)
    PacedPatientSettings paced;             // a patient who leads along the path (path: none)
    std::vector<ScheduledPayload> payloads; // by time
    std::vector<SimFault> faults;           // by time
    // Null: one control period per read. Otherwise the physics follows this clock (from the first
    // read on), at most kMaxCatchUpSeconds per read; it outlives the twin.
    Clock* clock = nullptr;
    // The brakes the supervisor applies in a hold's standstill (RobotIo::setBrakes) take this long
    // to hold after they are applied and to let go after they are released (s; spring-applied
    // holding brakes of this size: tens of milliseconds, proposed). The brakes of the safe state
    // (inactive, faulted) hold at once.
    double brakeEngageSeconds = 0.03;
    double brakeReleaseSeconds = 0.03;
};

// A body combining two rigidly joined bodies of the same frame (COM and inertia about the combined
// COM).
model::InertialBody combinedBody(
    const model::InertialBody& a, const model::InertialBody& b) noexcept;

class SimRobot final : public RobotIo {
public:
    // The most physics one read() integrates when following a clock (s): a stall beyond it (a
    // debugger) leaves the twin behind the clock rather than stall the tick; the command timeout
    // has stopped the drives long before.
    static constexpr double kMaxCatchUpSeconds = 1.0;
    // The end stops: k (N/m) and c (N s/m) per metre and metre per second beyond a stroke end. With
    // the external limbs' 8 kg of reflected inertia sqrt(k / m) h = 0.5 and c h / m = 0.6 at 1 kHz,
    // inside the integrators' stability; 142 N of drive force sink 0.07 mm into a stop.
    static constexpr double kEndStopStiffness = 2e6;
    static constexpr double kEndStopDamping = 5e3;

    // Throws RobotIoError on invalid settings (description, rate, an actuator index).
    explicit SimRobot(SimRobotSettings settings);

    // Substeps = round(controlPeriod * physicsRateHz), at least 1. Resets the plant to the initial
    // pose at rest, time 0, the schedules to their start, no fault. Throws RobotIoError.
    void configure(double controlPeriodSeconds) override;
    void activate() override;
    void deactivate() noexcept override;

    // Thread: real-time (no alloc, no lock, no throw).
    RobotReading read() noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void write(const model::ActuatorVector& tau) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void setHeartbeat(bool high) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void setBrakes(bool applied) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void onError() noexcept override;
    RobotFault fault() const noexcept override { return fault_; }

    // Places a payload now (mass 0 removes it), besides the schedule: an experiment driven by path
    // time. Thread: real-time (no alloc, no lock, no throw).
    void setPayload(const model::InertialBody& payload) noexcept;

    // The truth, for tests and metrics.
    double time() const noexcept { return time_; }
    const model::DynamicState& state() const noexcept { return state_; }
    model::ActuatorVector trueQ() const noexcept;
    const model::ActuatorVector& appliedForce() const noexcept
    {
        return applied_;
    } // after the current loop (N)
    const model::ActuatorVector& commandedVolts() const noexcept
    {
        return volts_;
    } // after saturation and DAC (V)
    double payloadMass() const noexcept { return payload_.mass; }
    // The scripted patient's effort now, as forces at the actuators (N): what an effort estimate
    // is checked against. Thread: real-time (no alloc, no lock, no throw).
    model::ActuatorVector patientForces() const noexcept
    {
        return model_.externalForces(state_.pose, scriptedWrench()) + paced_.force();
    }
    const PacedPatient& pacedPatient() const noexcept { return paced_; }
    // What the patient is told (paced_patient.hpp): whether the exercise runs. Thread: the one
    // that steps the twin.
    void setExerciseRuns(bool runs) noexcept { paced_.setExerciseRuns(runs); }
    // Moving mass m12 + m22 + m32 + m42 + m_m of the truth (kg), without payload or leg.
    double movingMass() const noexcept { return movingMass_; }
    bool brakesApplied() const noexcept
    {
        return !active_ || fault_ != RobotFault::None || brakesHolding_;
    }
    bool heartbeat() const noexcept { return heartbeat_; }
    int substeps() const noexcept { return substeps_; }
    const model::DynamicModel& model() const noexcept { return model_; }
    const SimRobotSettings& settings() const noexcept { return settings_; }

private:
    void advance(int steps) noexcept;
    int stepsToTake() noexcept;
    void integrate(const model::ActuatorVector& tau, const model::PlatformWrench& wrench) noexcept;
    void applySchedules() noexcept;
    // The end stops' forces at the current state; q is q_ind there (m).
    model::ActuatorVector endStopForces(const model::ActuatorVector& q) noexcept;
    void applyBodies() noexcept;
    void latch(RobotFault fault) noexcept;
    model::PlatformWrench scriptedWrench() const noexcept;
    void followMotion() noexcept; // the scripted patient's sense of the stroke, one physics step

    SimRobotSettings settings_;
    model::DynamicModel model_;
    double movingMass_ = 0.0;

    double period_ = 0.0;
    int substeps_ = 1;
    double step_ = 0.0;
    double lagFactor_[model::kActuatorCount] = {1.0, 1.0, 1.0, 1.0}; // 1 - exp(-h / T) per actuator

    model::DynamicState state_;
    model::ActuatorVector volts_ = model::ActuatorVector::Zero(); // held DAC output (V)
    model::ActuatorVector applied_ =
        model::ActuatorVector::Zero(); // force after the current loop (N)
    model::InertialBody payload_;
    double time_ = 0.0;
    double lastWrite_ = 0.0;
    std::size_t nextPayload_ = 0;
    std::size_t nextFault_ = 0;
    std::int64_t frozenCounts_[model::kActuatorCount] = {0, 0, 0, 0};
    std::int64_t countOffset_[model::kActuatorCount] = {0, 0, 0, 0};
    bool frozen_[model::kActuatorCount] = {false, false, false, false};
    bool driveFailed_[model::kActuatorCount] = {false, false, false, false};
    bool linkLost_ = false;
    double externalUntil_ = -1.0;
    Eigen::Vector2d motionFiltered_ = Eigen::Vector2d::Zero();  // (x_dot, z_dot) low-passed
    Eigen::Vector2d motionDirection_ = Eigen::Vector2d::Zero(); // unit, the stroke's
    double motionEnvelope_ = 0.0;                               // 0..1
    model::PlatformWrench external_;
    PacedPatient paced_;
    RobotFault fault_ = RobotFault::None;
    bool configured_ = false;
    bool active_ = false;
    bool heartbeat_ = false;
    bool brakesCommanded_ = false; // setBrakes(); activate() releases them
    bool brakesHolding_ = false;   // the commanded brakes hold (after their engage time)
    double brakesChanged_ = 0.0;   // twin time of the last change of brakesCommanded_ (s)
    std::uint64_t reads_ = 0;
    std::int64_t clockOriginNs_ = 0; // the clock's time at the first read (twin time 0)
    std::int64_t stepsTaken_ = 0;    // physics steps since configure()
    model::ActuatorVector endStopDepth_ =
        model::ActuatorVector::Zero(); // m beyond a stroke end, last step
};

} // namespace genu::hardware
