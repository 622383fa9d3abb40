#pragma once

// The safety supervisor of architecture.md ("Safety semantics"): it owns the reference the
// controller tracks (through a TrajectoryPlayer) and checks every tick what the controller
// commands and what the robot does.
//   - Stop (therapist): decelerate along the path to rest, then hold (the controller's gravity
//     compensation holds the leg). Pause: the same, and resume ramps the path back up.
//   - Emergency stop: acts on the tick it arrives, decelerates along the path within
//     emergencyStopDuration and holds. A hardware fault disables the drives (zero force, and an
//     event saying so, so that the record shows the leg was left on the brakes).
//   - Limits every tick: strokes, actuator speeds, the commanded force against the drive saturation
//     (clamped; saturated for saturationTripTicks in a row is a fault), the tracking error, the
//     Type II singularity indices (|det J|, OTS angle), the spherical-joint cones and the central U
//     joint; an encoder whose reading stands still while its drive's push beyond gravity keeps
//     changing (a counter frozen without the backend noticing) is a fault.
//   - The stall policy (docs/safety.md): an interruption of the loop (the time between two ticks
//     beyond one period) is measured by its length. While the path moves, the leg moves unguided
//     for that long at up to the path's peak actuator speed; an interruption shorter than
//     tolerableInterruption() (unguidedDriftMax at that speed, and at most half the drives'
//     watchdog) is an event and the exercise goes on, a longer one (or several in a row that add up
//     to it) is a controlled hold; the drives' watchdog acts only beyond that.
//   - The brakes hold a standstill: once a hold with the drives on has stood still for a moment
//     the brakes go on (the drives keep the hold's force under them) until the robot leaves the
//     hold, so that what the counters cannot see (one frozen unnoticed, a patient pushing harder
//     than the drives) does not move the held leg.
//   - A fault latches: the drives go off (brakes on) for a hardware fault and for a frozen counter
//     (a blind actuator cannot be held by position); otherwise the reference is replaced by a hold
//     at the MEASURED pose and the supervisor commands its own hold, tau = G + Kp (q_hold - q) - Kd
//     q_dot (saturated), with G the gravity compensation of the estimate the controller trusted
//     before the fault. The PD push of the last tick before the trip is blended out over
//     holdBlendSeconds, and over that time the hold's force changes at most holdSlewRate, so the
//     applied force does not step when the hold takes over.
//   - Acknowledge never moves the robot: a fault whose cause has gone (or an emergency stop)
//   becomes
//     Held, the robot held where it is by the controller. Resume from Held re-plans from the
//     measured pose, after checking that the pose is still within its limits and the drives
//     healthy: a minimum-jerk transfer back to the path's pose at the time the fault stopped it,
//     then the path ramps up from rest. Nothing here resets the estimate: that is the therapist's
//     own command.
//
// One tick of the worker: reference(command, measured, dt) before the control law (the reference to
// track), tick(input) after it (the possibly replaced reference and tau, the flags, the events).

#include "core/model/coordinates.hpp"
#include "core/safety/encoder_plausibility.hpp"
#include "core/safety/limit_monitor.hpp"
#include "core/safety/measured_state.hpp"
#include "core/safety/safety_text.hpp"
#include "core/safety/safety_types.hpp"
#include "core/safety/standstill_brake.hpp"
#include "core/model/robot_description.hpp"
#include "core/telemetry/sample.hpp"
#include "core/trajectory/motion_profile.hpp"
#include "core/trajectory/path_guidance.hpp"
#include "core/trajectory/trajectory_player.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace genu::safety {

using model::ActuatorVector;
using model::Pose;
using trajectory::Reference;

struct SupervisorSettings {
    double trackingErrorMax = 0.010;    // m: |q - q_ref| beyond this on any actuator trips
    double strokeWarningMargin = 0.005; // m: closer than this to a stroke end warns
    double singularityWarningFactor =
        1.5;                      // warn below this times Limits::determinantMin / otsAngleMin
    int saturationTripTicks = 50; // ticks in a row with a clamped command (0.5 s at 100 Hz)
    // The stall policy: how far the leg may move unguided while the loop does not run (m), and the
    // shortest tolerable interruption whatever the path's speed (s).
    double unguidedDriftMax = 0.002;
    double minimumTolerableInterruption = 0.02;
    // The drives' watchdog (s, RobotDescription::watchdogTimeoutSeconds): the tolerable
    // interruption stays below half of it, so that the software holds long before the drives cut
    // out.
    double watchdogSeconds = 0.25;
    // s: the last PD push fades out of the fault hold over this time (raised cosine).
    double holdBlendSeconds = 0.2;
    // N/s: over the take-over (holdBlendSeconds) the fault hold's force changes at most this fast
    // on any actuator (10 N a tick at 100 Hz); after it the hold is a plain PD. Both count the
    // loop's periods, not the time between ticks: a stall's catch-up tick is one tick of them.
    double holdSlewRate = 1000.0;
    double stopDuration = 1.0;             // s, deceleration along the path of a stop
    double pauseDuration = 1.0;            // s, of a pause
    double emergencyStopDuration = 0.2;    // s, of an emergency stop
    double resumeDuration = 1.0;           // s, the path's ramp back to its planned speed
    trajectory::SpeedLimits transferSpeed; // of the re-planned move from the measured pose
    double transferMinimumDuration = 0.5;  // s
    double resumeTransferThreshold =
        0.0005;             // m: resuming further than this from the reference transfers first
    model::Gains holdGains; // PD of the supervisor's own hold after a fault
    // Encoder plausibility: a reading unchanged for encoderFrozenSeconds while the commanded force
    // beyond gravity (tau - G) changed by more than encoderFrozenForce + 2 Fc since it last changed
    // (Fc the description's Coulomb friction: within +/- Fc the drive may change its push without
    // moving anything) means a frozen counter. Holds keep a steady push, so they never trip it; a
    // payload put on at rest moves the platform by many counts.
    double encoderFrozenSeconds = 0.05; // s
    double encoderFrozenForce = 2.0;    // N
    // When another limit trips, a counter still for encoderFrozenSeconds under a push change of
    // this share of its limit is taken as the cause: a frozen counter drives its actuator unseen
    // until the motion trips a limit elsewhere, often before the push has grown to the full limit.
    double encoderSuspectShare = 0.5;
    // Held still, a frozen counter changes no push at all (the PD sees no error) while its actuator
    // drifts unseen and the others follow: when another limit trips, a counter still for
    // encoderSuspectStillSeconds while another actuator moved more than encoderSuspectMotion off
    // its reference is taken as the cause too, and while the robot holds still on purpose (a
    // pause, a stop, a held alarm) that alone is a frozen counter.
    double encoderSuspectStillSeconds = 0.2; // s
    double encoderSuspectMotion = 0.001;     // m
    // A guided exercise (path_guidance.hpp): the patient leads along the path at the guidance set,
    // and the corridor's half-width takes the tracking-error limit's place across the path.
    trajectory::GuidanceSettings guidance;
    // The brakes of a standstill in a hold (standstill_brake.hpp).
    StandstillBrakeSettings brakes;
};

// The defaults above with the description's paper gains for the hold and its watchdog.
SupervisorSettings defaultSupervisorSettings(const model::RobotDescription& description);

// The robot as measured this tick.

struct SupervisorInput {
    MeasuredState measured;
    ActuatorVector tau = ActuatorVector::Zero(); // the controller's command (N)
    ActuatorVector gravity =
        ActuatorVector::Zero(); // the gravity compensation the controller believes at q (N)
    HardwareFault hardwareFault = HardwareFault::None;
    // How long the loop was interrupted before this tick (s): the time since the previous tick
    // beyond one period, 0 for a tick on time.
    double interruptionSeconds = 0.0;
};

struct SupervisorOutput {
    Reference reference; // what was tracked (replaced by the hold on a fault)
    ActuatorVector tau = ActuatorVector::Zero(); // what to write to the drives (N)
    SafetyState state = SafetyState::Idle;
    SafetyFault fault = SafetyFault::None; // latched, None when none
    std::uint32_t flags = 0;               // telemetry::SampleFlag bits
    bool drivesEnabled = true;
    bool latched = false; // a fault latched this tick
    // How long before this tick the latched fault's cause began, when known (s): 0 for a fault the
    // backend reported in this tick's reading, the watchdog's time for a lost command link, how
    // long the counter stood still for a frozen one; -1 when unknown (a limit that a knock, a drift
    // or a model error may have been building up to).
    double causeAgeSeconds = -1.0;
    // The brakes hold the platform: a standstill in a hold with the drives on
    // (standstill_brake.hpp), or the drives off.
    bool brakesApplied = false;
    std::array<SafetyEvent, kMaxSafetyEvents> events{};
    int eventCount = 0;
};

class SafetySupervisor {
public:
    // Copies what it needs from the description. Throws std::invalid_argument on bad settings.
    SafetySupervisor(
        const model::RobotDescription& description, const SupervisorSettings& settings);

    // The exercise to run on Start; it outlives the supervisor. State Idle.
    void load(const trajectory::Trajectory& trajectory) noexcept;

    // Applies the command, advances the reference by dt (s) and returns what the controller tracks.
    // Thread: real-time (no alloc, no lock, no throw).
    const Reference& reference(
        SafetyCommand command, const MeasuredState& measured, double dt) noexcept;

    // Checks the tick and returns the (possibly replaced) reference and tau with flags and events.
    // Thread: real-time (no alloc, no lock, no throw).
    const SupervisorOutput& tick(const SupervisorInput& input) noexcept;

    SafetyState state() const noexcept { return state_; }
    SafetyFault fault() const noexcept { return fault_; }
    // The longest interruption the exercise rides through (s), from the loaded path's peak speed.
    double tolerableInterruption() const noexcept { return tolerableInterruption_; }
    // Whether `state` holds the robot still on purpose (no path motion): commands that change
    // nothing about motion, such as resetting the estimate, are allowed there.
    static bool holding(SafetyState state) noexcept;
    const trajectory::TrajectoryPlayer& player() const noexcept { return player_; }
    const SupervisorSettings& settings() const noexcept { return settings_; }

    // A guided exercise: the therapist's guidance (0..1), reached without a bump; false (nothing
    // changes) when the exercise is not guided or the value is not finite.
    // Thread: real-time (no alloc, no lock, no throw).
    bool setGuidance(double guidance) noexcept { return guidance_.setGuidance(guidance); }
    // The guidance engages from this path time on (after the leg's weighing); 0 by default.
    void guideFrom(double pathTime) noexcept { guidedFrom_ = pathTime; }
    const trajectory::PathGuidance& guidance() const noexcept { return guidance_; }

private:
    void apply(SafetyCommand command, const MeasuredState& measured) noexcept;
    // Re-plans a smooth move from the measured pose to the path (start, resume, recovery).
    void transferFrom(const MeasuredState& measured) noexcept;
    void enter(SafetyState state) noexcept;
    void raise(const SafetyEvent& event) noexcept;
    void reject(SafetyCommand command) noexcept;
    void latch(SafetyFault fault, int index, double value, double limit,
        const MeasuredState& measured) noexcept;
    // The first limit the measured state violates; None when within all. Sets warning_.
    SafetyFault checkLimits(
        const SupervisorInput& input, int& index, double& value, double& limit) noexcept;
    ActuatorVector holdForces(const SupervisorInput& input) const noexcept;
    // The stall policy for this tick's interruption; true when it latched the hold.
    bool applyStallPolicy(const SupervisorInput& input) noexcept;
    bool clamp(ActuatorVector& tau) const noexcept;
    // Drives off, brakes on, for the latched fault_, with its DrivesDisabled event.
    void disableDrives() noexcept;
    ActuatorVector slewLimited(const ActuatorVector& tau) const noexcept;
    bool active() const noexcept;

    model::Geometry geometry_;
    ActuatorVector forceMax_ = ActuatorVector::Zero(); // N, drive saturation
    SupervisorSettings settings_;
    trajectory::TrajectoryPlayer player_;
    const trajectory::Trajectory* trajectory_ = nullptr;
    trajectory::PathGuidance guidance_;
    double guidedFrom_ = 0.0; // s of path time

    SafetyState state_ = SafetyState::Idle;
    SafetyFault fault_ = SafetyFault::None;
    SupervisorOutput output_;
    ActuatorVector holdQ_ = ActuatorVector::Zero();
    bool drivesEnabled_ = true;
    bool hardwareFaultActive_ = false;
    bool latchedThisTick_ = false;
    bool warning_ = false;
    bool warned_ = false;
    bool idleHoldSet_ = false;
    bool heldStill_ = false; // the last limit check found the robot held still on purpose
    int lastStage_ = -1;
    int saturatedTicks_ = 0;
    double dt_ = 0.0;                    // s, this tick's interval (from reference())
    double period_ = 0.0;                // s, the loop's period: dt_ less any interruption
    double tolerableInterruption_ = 0.0; // s
    double unguided_ = 0.0;              // s of interruption in a row, while moving
    // The fault hold's blend: the last tick's PD push, faded out over holdBlendSeconds.
    ActuatorVector holdPush_ = ActuatorVector::Zero();
    double holdElapsed_ = 0.0;
    double causeAge_ = -1.0; // s, of the fault latched last (SupervisorOutput::causeAgeSeconds)
    ActuatorVector lastTau_ = ActuatorVector::Zero();     // what the previous tick wrote (N)
    ActuatorVector lastGravity_ = ActuatorVector::Zero(); // its gravity compensation (N)
    LimitMonitor limitMonitor_;
    EncoderPlausibility encoders_;
    StandstillBrake brake_;
};

} // namespace genu::safety
