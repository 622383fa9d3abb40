#include "core/safety/safety_supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace genu::safety {

namespace {

SafetyFault fromHardware(HardwareFault fault) noexcept
{
    switch (fault) {
    case HardwareFault::Encoder:
        return SafetyFault::EncoderFault;
    case HardwareFault::Drive:
        return SafetyFault::DriveFault;
    case HardwareFault::CommandTimeout:
        return SafetyFault::CommandTimeout;
    case HardwareFault::Device:
        return SafetyFault::DeviceError;
    case HardwareFault::None:
        break;
    }
    return SafetyFault::None;
}

bool positiveFinite(double v) { return v > 0.0 && std::isfinite(v); }
bool nonNegativeFinite(double v) { return v >= 0.0 && std::isfinite(v); }

// States in which the path or a stop ramp moves the reference: an interruption leaves the leg
// unguided.
bool moving(SafetyState s) noexcept
{
    return s == SafetyState::Transferring || s == SafetyState::Running ||
        s == SafetyState::Pausing || s == SafetyState::Stopping ||
        s == SafetyState::EmergencyStopping;
}

LimitMonitorSettings limitSettings(const SupervisorSettings& s) noexcept
{
    LimitMonitorSettings l;
    l.trackingErrorMax = s.trackingErrorMax;
    l.strokeWarningMargin = s.strokeWarningMargin;
    l.singularityWarningFactor = s.singularityWarningFactor;
    return l;
}

EncoderPlausibilitySettings encoderSettings(const SupervisorSettings& s) noexcept
{
    EncoderPlausibilitySettings e;
    e.frozenSeconds = s.encoderFrozenSeconds;
    e.suspectShare = s.encoderSuspectShare;
    e.suspectStillSeconds = s.encoderSuspectStillSeconds;
    e.suspectMotion = s.encoderSuspectMotion;
    return e;
}

// Within +/- Fc a drive may change its push without moving anything.
ActuatorVector frozenForceLimit(
    const model::RobotDescription& description, const SupervisorSettings& s) noexcept
{
    ActuatorVector limit;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        limit(i) = s.encoderFrozenForce +
            2.0 * std::abs(description.friction[static_cast<std::size_t>(i)].coulomb);
    }
    return limit;
}

// Raised cosine from 1 to 0 over T.
double fade(double t, double T) noexcept
{
    if (!(T > 0.0) || t >= T) {
        return 0.0;
    }
    return 0.5 + 0.5 * std::cos(3.14159265358979323846 * t / T);
}

} // namespace

bool isHardwareFault(SafetyFault fault) noexcept
{
    return fault == SafetyFault::EncoderFault || fault == SafetyFault::DriveFault ||
        fault == SafetyFault::CommandTimeout || fault == SafetyFault::DeviceError;
}

SupervisorSettings defaultSupervisorSettings(const model::RobotDescription& description)
{
    SupervisorSettings settings;
    settings.holdGains = description.paperGains;
    settings.watchdogSeconds = description.watchdogTimeoutSeconds;
    return settings;
}

SafetySupervisor::SafetySupervisor(
    const model::RobotDescription& description, const SupervisorSettings& settings)
    : geometry_(description.geometry), settings_(settings), player_(description.geometry),
      guidance_(settings.guidance),
      limitMonitor_(description.geometry, description.limits, limitSettings(settings)),
      encoders_(encoderSettings(settings), frozenForceLimit(description, settings)),
      brake_(settings.brakes)
{
    guidance_.setStiffness(settings.holdGains.kp);
    const SupervisorSettings& s = settings;
    if (!positiveFinite(s.trackingErrorMax) || !nonNegativeFinite(s.strokeWarningMargin) ||
        !(s.singularityWarningFactor >= 1.0) || s.saturationTripTicks < 1 ||
        !positiveFinite(s.unguidedDriftMax) || !positiveFinite(s.minimumTolerableInterruption) ||
        !positiveFinite(s.watchdogSeconds) ||
        !(2.0 * s.minimumTolerableInterruption <= s.watchdogSeconds) ||
        !nonNegativeFinite(s.holdBlendSeconds) || !nonNegativeFinite(s.holdSlewRate) ||
        !nonNegativeFinite(s.stopDuration) || !nonNegativeFinite(s.pauseDuration) ||
        !nonNegativeFinite(s.emergencyStopDuration) || !nonNegativeFinite(s.resumeDuration) ||
        !positiveFinite(s.transferSpeed.linear) || !positiveFinite(s.transferSpeed.angular) ||
        !nonNegativeFinite(s.transferMinimumDuration) ||
        !nonNegativeFinite(s.resumeTransferThreshold) || !positiveFinite(s.encoderFrozenSeconds) ||
        !positiveFinite(s.encoderFrozenForce) ||
        !(s.encoderSuspectShare > 0.0 && s.encoderSuspectShare <= 1.0) ||
        !positiveFinite(s.encoderSuspectStillSeconds) ||
        !(s.encoderSuspectMotion > 0.0 && s.encoderSuspectMotion < 1.0) ||
        !positiveFinite(s.brakes.plannedSeconds) || !positiveFinite(s.brakes.stillSeconds) ||
        !positiveFinite(s.brakes.stillBand) || !s.holdGains.kp.allFinite() ||
        !s.holdGains.kd.allFinite() || (s.holdGains.kp.array() < 0.0).any() ||
        (s.holdGains.kd.array() < 0.0).any()) {
        throw std::invalid_argument("safety supervisor: settings out of range");
    }
    if (s.guidance.enabled && !trajectory::validGuidanceSettings(s.guidance)) {
        throw std::invalid_argument("safety supervisor: guidance settings out of range");
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& drive = description.drives[static_cast<std::size_t>(i)];
        forceMax_(i) = drive.saturationForce();
    }
}

void SafetySupervisor::load(const trajectory::Trajectory& trajectory) noexcept
{
    trajectory_ = &trajectory;
    player_.load(trajectory);
    brake_ = StandstillBrake(settings_.brakes);
    state_ = SafetyState::Idle;
    fault_ = SafetyFault::None;
    idleHoldSet_ = false;
    lastStage_ = -1;
    // The fastest any actuator moves on the path (sampled every 20 ms) or in a re-planned transfer.
    double pathPeak = 0.0;
    for (double t = 0.0; t <= trajectory.duration(); t += 0.02) {
        const trajectory::TrajectorySample s = trajectory.sample(t);
        const trajectory::ActuatorReference r =
            trajectory::actuatorReference(geometry_, s.pose, s.poseRate);
        if (r.qDot.allFinite()) {
            pathPeak = std::max(pathPeak, r.qDot.cwiseAbs().maxCoeff());
        }
    }
    double peak = std::max(settings_.transferSpeed.linear, pathPeak);
    guidance_.restart();
    guidance_.setPathPeakSpeed(pathPeak);
    if (settings_.guidance.enabled) {
        // A patient who leads may take the path faster than planned, up to the speed limit.
        peak = std::max(peak, guidance_.speedLimit());
    }
    tolerableInterruption_ = std::clamp(settings_.unguidedDriftMax / peak,
        settings_.minimumTolerableInterruption, 0.5 * settings_.watchdogSeconds);
}

bool SafetySupervisor::holding(SafetyState s) noexcept
{
    return s == SafetyState::Idle || s == SafetyState::Paused || s == SafetyState::Stopped ||
        s == SafetyState::EmergencyStopped || s == SafetyState::Completed || s == SafetyState::Held;
}

void SafetySupervisor::raise(const SafetyEvent& event) noexcept
{
    if (output_.eventCount < kMaxSafetyEvents) {
        output_.events[static_cast<std::size_t>(output_.eventCount++)] = event;
    }
}

void SafetySupervisor::enter(SafetyState state) noexcept
{
    if (state == state_) {
        return;
    }
    state_ = state;
    SafetyEvent e;
    e.code = SafetyEventCode::StateChanged;
    e.state = state;
    e.fault = fault_;
    raise(e);
}

void SafetySupervisor::reject(SafetyCommand command) noexcept
{
    SafetyEvent e;
    e.code = SafetyEventCode::CommandRejected;
    e.state = state_;
    e.fault = fault_;
    e.command = command;
    raise(e);
}

bool SafetySupervisor::active() const noexcept
{
    return state_ == SafetyState::Transferring || state_ == SafetyState::Running ||
        state_ == SafetyState::Pausing || state_ == SafetyState::Paused ||
        state_ == SafetyState::Stopping;
}

void SafetySupervisor::apply(SafetyCommand command, const MeasuredState& measured) noexcept
{
    const auto& s = settings_;
    switch (command) {
    case SafetyCommand::None:
        return;
    case SafetyCommand::Start:
        if ((state_ != SafetyState::Idle && state_ != SafetyState::Stopped &&
                state_ != SafetyState::Completed) ||
            trajectory_ == nullptr || trajectory_->empty() || !measured.poseValid) {
            reject(command);
            return;
        }
        player_.restart();
        guidance_.restart();
        transferFrom(measured);
        idleHoldSet_ = false;
        lastStage_ = -1;
        saturatedTicks_ = 0;
        unguided_ = 0.0;
        enter(SafetyState::Transferring);
        return;
    case SafetyCommand::Pause:
        if (state_ != SafetyState::Running) {
            reject(command);
            return;
        }
        player_.rampRate(0.0, s.pauseDuration);
        enter(SafetyState::Pausing);
        return;
    case SafetyCommand::Resume: {
        if (state_ == SafetyState::Held) {
            // Moving again after a fault or an emergency stop: only from a pose still within its
            // limits, with healthy drives, and always re-planned from where the robot is.
            if (hardwareFaultActive_ || !measured.poseValid || trajectory_ == nullptr ||
                !limitMonitor_.poseWithinLimits(measured)) {
                reject(command);
                return;
            }
            saturatedTicks_ = 0;
            unguided_ = 0.0;
            transferFrom(measured);
            enter(SafetyState::Transferring);
            return;
        }
        if (state_ != SafetyState::Paused && state_ != SafetyState::Pausing) {
            reject(command);
            return;
        }
        const double offset = (measured.q - player_.reference().q).cwiseAbs().maxCoeff();
        if (measured.poseValid && offset > s.resumeTransferThreshold) {
            transferFrom(measured);
            enter(SafetyState::Transferring);
        } else {
            player_.rampRate(1.0, s.resumeDuration);
            enter(SafetyState::Running);
        }
        return;
    }
    case SafetyCommand::Stop:
        if (state_ == SafetyState::Held) {
            enter(SafetyState::Stopped);
            return;
        }
        if (!active()) {
            reject(command);
            return;
        }
        player_.rampRate(0.0, s.stopDuration);
        enter(SafetyState::Stopping);
        return;
    case SafetyCommand::EmergencyStop:
        // Never refused: from motion it decelerates at once; at rest it latches the stopped state.
        if (active()) {
            player_.rampRate(0.0, s.emergencyStopDuration);
            enter(SafetyState::EmergencyStopping);
        } else if (state_ == SafetyState::Idle || state_ == SafetyState::Stopped ||
            state_ == SafetyState::Completed || state_ == SafetyState::Held) {
            enter(SafetyState::EmergencyStopped);
        }
        return;
    case SafetyCommand::Acknowledge: {
        // Acknowledging an alarm that is not a fault or an emergency stop changes nothing here.
        if (state_ != SafetyState::Fault && state_ != SafetyState::EmergencyStopped) {
            return;
        }
        if (state_ == SafetyState::Fault &&
            (hardwareFaultActive_ || fault_ == SafetyFault::EncoderFrozen)) {
            reject(command); // the cause is still there (a blind counter stays blind): the drives
                             // stay off
            return;
        }
        SafetyEvent e;
        e.code = SafetyEventCode::Acknowledged;
        e.fault = fault_;
        e.state = SafetyState::Held;
        if (state_ == SafetyState::Fault) {
            // The controller takes over the hold where the supervisor's holds: at the measured
            // pose.
            player_.hold(measured.poseValid ? measured.pose : player_.reference().pose, measured.q);
        }
        fault_ = SafetyFault::None;
        drivesEnabled_ = true;
        saturatedTicks_ = 0;
        encoders_.restart();
        raise(e);
        enter(SafetyState::Held);
        return;
    }
    }
}

const Reference& SafetySupervisor::reference(
    SafetyCommand command, const MeasuredState& measured, double dt) noexcept
{
    output_.eventCount = 0;
    latchedThisTick_ = false;
    dt_ = dt;
    if (state_ == SafetyState::Idle && !idleHoldSet_) {
        player_.hold(measured.pose, measured.q);
        idleHoldSet_ = true;
    }
    apply(command, measured);
    const bool guided = guidance_.enabled() && state_ == SafetyState::Running &&
        player_.mode() == trajectory::PlayerMode::Path && player_.pathTime() >= guidedFrom_;
    if (guided && player_.rampDone()) {
        player_.setRate(
            guidance_.rate(player_.reference(), measured.q, measured.qDot, player_.rate(), dt),
            guidance_.speedLimit(), settings_.guidance.accelerationLimit,
            guidance_.isokinetic() ? settings_.guidance.isokineticSpeed : 0.0);
    }
    const Reference& r = player_.step(dt);
    guidance_.advance(r, measured.q, guided, dt);
    switch (state_) {
    case SafetyState::Transferring:
        if (player_.mode() == trajectory::PlayerMode::Path) {
            enter(player_.atRest() ? SafetyState::Stopped : SafetyState::Running);
        }
        break;
    case SafetyState::Running:
        if (player_.finished()) {
            enter(SafetyState::Completed);
        }
        break;
    case SafetyState::Pausing:
        if (player_.atRest()) {
            enter(SafetyState::Paused);
        }
        break;
    case SafetyState::Stopping:
        if (player_.atRest()) {
            enter(SafetyState::Stopped);
        }
        break;
    case SafetyState::EmergencyStopping:
        if (player_.atRest()) {
            enter(SafetyState::EmergencyStopped);
        }
        break;
    default:
        break;
    }
    if (player_.mode() == trajectory::PlayerMode::Path && state_ != SafetyState::Idle &&
        r.stage != lastStage_) {
        lastStage_ = r.stage;
        SafetyEvent e;
        e.code = SafetyEventCode::StageChanged;
        e.state = state_;
        e.index = r.stage;
        raise(e);
    }
    return r;
}

void SafetySupervisor::transferFrom(const MeasuredState& measured) noexcept
{
    const auto& s = settings_;
    player_.transferFrom(
        measured.pose, s.transferSpeed, s.transferMinimumDuration, s.resumeDuration, true);
    // The new reference starts at the measured pose, so the PD push that held the robot off its old
    // reference (against friction and the gravity model's error) vanishes in one tick while nothing
    // moves: a legitimate step, not a frozen counter. The plausibility check starts again from it.
    encoders_.restart();
}

void SafetySupervisor::latch(SafetyFault fault, int index, double value, double limit,
    const MeasuredState& measured) noexcept
{
    fault_ = fault;
    switch (fault) {
    case SafetyFault::EncoderFault:
    case SafetyFault::DriveFault:
    case SafetyFault::DeviceError:
        causeAge_ = 0.0;
        break;
    case SafetyFault::CommandTimeout:
        causeAge_ = settings_.watchdogSeconds;
        break;
    case SafetyFault::EncoderFrozen:
        causeAge_ =
            index >= 0 && index < model::kActuatorCount ? encoders_.stillSeconds(index) : -1.0;
        break;
    default:
        causeAge_ = -1.0;
        break;
    }
    // Hold where the robot IS, never where a stale reference says it should be.
    player_.hold(measured.poseValid ? measured.pose : player_.reference().pose, measured.q);
    holdQ_ = measured.q;
    // The previous tick's push beyond gravity (this tick's measurement may be what tripped).
    holdPush_ = lastTau_ - lastGravity_;
    if (!holdPush_.allFinite()) {
        holdPush_.setZero();
    }
    holdElapsed_ = 0.0;
    latchedThisTick_ = true;
    saturatedTicks_ = 0;
    unguided_ = 0.0;
    encoders_.restart();
    SafetyEvent e;
    e.code = SafetyEventCode::Fault;
    e.fault = fault;
    e.index = index;
    e.value = value;
    e.limit = limit;
    e.state = SafetyState::Fault;
    raise(e);
    enter(SafetyState::Fault);
}

bool SafetySupervisor::applyStallPolicy(const SupervisorInput& input) noexcept
{
    const double interruption = input.interruptionSeconds;
    if (!(interruption > 0.0)) {
        unguided_ = 0.0;
        return false;
    }
    // Consecutive interruptions add up: the leg was unguided through all of them.
    unguided_ += interruption;
    if (state_ != SafetyState::Fault && moving(state_) && unguided_ >= tolerableInterruption_) {
        latch(SafetyFault::Stall, -1, unguided_, tolerableInterruption_, input.measured);
        return true;
    }
    SafetyEvent e;
    e.code = SafetyEventCode::StallTolerated;
    e.state = state_;
    e.value = interruption;
    e.limit = tolerableInterruption_;
    raise(e);
    return false;
}

SafetyFault SafetySupervisor::checkLimits(
    const SupervisorInput& input, int& index, double& value, double& limit) noexcept
{
    // Guided, the tracking-error limit holds along the path and the corridor across it.
    const ActuatorVector error = input.measured.q - player_.reference().q;
    const LimitViolation v =
        limitMonitor_.check(input.measured, guidance_.enabled() ? guidance_.along(error) : error);
    warning_ = v.warning;
    index = v.index;
    value = v.value;
    limit = v.limit;
    if (v.fault != SafetyFault::None) {
        return v.fault;
    }
    if (guidance_.enabled()) {
        const double across = guidance_.across(error);
        if (across > settings_.guidance.corridorHalfWidth) {
            index = -1;
            value = across;
            limit = settings_.guidance.corridorHalfWidth;
            return SafetyFault::Corridor;
        }
    }
    // Held still on purpose, nothing but an unseen drift moves the actuators off the hold: there
    // a counter that stands still while another moves is frozen without waiting for another limit
    // to trip (a relaxed leg on a blind actuator drifted 55 mm through a pause on the twin and
    // tripped nothing). From the hold's start: the errors of the motion before it say nothing.
    const bool heldStill = holding(state_) && player_.reference().holding;
    if (heldStill && !heldStill_) {
        encoders_.restart();
    }
    heldStill_ = heldStill;
    index = encoders_.frozen(
        input.measured.q, input.tau - input.gravity, player_.reference().q, dt_, value, limit);
    if (index < 0 && heldStill) {
        index = encoders_.drifted(value, limit);
    }
    if (index >= 0) {
        return SafetyFault::EncoderFrozen;
    }
    value = limit = 0.0;
    return SafetyFault::None;
}

void SafetySupervisor::disableDrives() noexcept
{
    drivesEnabled_ = false;
    SafetyEvent e;
    e.code = SafetyEventCode::DrivesDisabled;
    e.state = state_;
    e.fault = fault_;
    raise(e);
}

ActuatorVector SafetySupervisor::holdForces(const SupervisorInput& input) const noexcept
{
    const MeasuredState& m = input.measured;
    ActuatorVector tau = input.gravity + settings_.holdGains.kp.cwiseProduct(holdQ_ - m.q) -
        settings_.holdGains.kd.cwiseProduct(m.qDot) +
        fade(holdElapsed_, settings_.holdBlendSeconds) * holdPush_;
    if (!tau.allFinite()) {
        // Without finite measurements the only hold left is the gravity compensation itself.
        tau = input.gravity.allFinite() ? input.gravity : ActuatorVector(ActuatorVector::Zero());
    }
    return tau;
}

ActuatorVector SafetySupervisor::slewLimited(const ActuatorVector& tau) const noexcept
{
    // The take-over never steps the force the drives apply: a velocity that read a counter's jump,
    // a stall's catch-up, the gravity of the trusted estimate all reach the drives at holdSlewRate.
    // Only over the take-over: a PD whose force is rate-limited for good lags any motion it has to
    // stop, and on the stiff central actuator (65 kN/m) a knock then grew into an oscillation and a
    // runaway (200 mm on the twin) instead of a hold.
    // Per tick of the loop's own period: a stall's catch-up tick, whose interval is the stall's
    // length, steps no more than any other (a 200 ms stall at 25 kg stepped 69 N).
    const double step = settings_.holdSlewRate * std::max(0.0, period_);
    if (!lastTau_.allFinite() || !(step > 0.0) || holdElapsed_ >= settings_.holdBlendSeconds) {
        return tau;
    }
    return tau.cwiseMax(lastTau_ - ActuatorVector::Constant(step))
        .cwiseMin(lastTau_ + ActuatorVector::Constant(step));
}

bool SafetySupervisor::clamp(ActuatorVector& tau) const noexcept
{
    bool saturated = false;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        if (std::abs(tau(i)) > forceMax_(i)) {
            tau(i) = std::copysign(forceMax_(i), tau(i));
            saturated = true;
        }
    }
    return saturated;
}

const SupervisorOutput& SafetySupervisor::tick(const SupervisorInput& input) noexcept
{
    const MeasuredState& m = input.measured;
    std::uint32_t flags = 0;

    period_ = dt_ - std::max(0.0, input.interruptionSeconds);
    hardwareFaultActive_ = input.hardwareFault != HardwareFault::None;
    if (hardwareFaultActive_ && !(state_ == SafetyState::Fault && isHardwareFault(fault_))) {
        const SafetyFault fault = fromHardware(input.hardwareFault);
        latch(fault, -1, 0.0, 0.0, m);
        disableDrives();
    }

    if (input.interruptionSeconds > 0.0) {
        flags |= telemetry::kFlagDeadlineMissed;
    }
    applyStallPolicy(input);

    if (state_ != SafetyState::Fault) {
        int index = -1;
        double value = 0.0, limit = 0.0;
        const SafetyFault fault = checkLimits(input, index, value, limit);
        if (fault != SafetyFault::None) {
            // A limit that trips while a counter has been still under a changing push is most
            // likely that counter's doing (the robot moved where it could not see): the fault is
            // the counter's, since a hold on a blind actuator runs away.
            double suspectValue = 0.0, suspectLimit = 0.0;
            const int suspect = fault == SafetyFault::EncoderFrozen
                ? -1
                : encoders_.suspect(suspectValue, suspectLimit);
            latch(fault, index, value, limit, m);
            if (suspect >= 0) {
                latch(SafetyFault::EncoderFrozen, suspect, suspectValue, suspectLimit, m);
            }
        }
        // A counter found frozen leaves its actuator blind: a position hold cannot hold what it
        // cannot see, so the drives go off and the brakes on, as for a reported encoder fault.
        if (fault_ == SafetyFault::EncoderFrozen && drivesEnabled_) {
            disableDrives();
        }
    } else {
        warning_ = false;
    }
    if (warning_) {
        flags |= telemetry::kFlagLimitWarning;
        if (!warned_) {
            SafetyEvent e;
            e.code = SafetyEventCode::LimitWarning;
            e.state = state_;
            raise(e);
        }
    }
    warned_ = warning_;

    ActuatorVector tau = input.tau;
    if (state_ != SafetyState::Fault && !tau.allFinite()) {
        latch(SafetyFault::ForceSaturation, -1, 0.0, 0.0, m);
    }
    if (state_ == SafetyState::Fault) {
        tau = drivesEnabled_ ? slewLimited(holdForces(input))
                             : ActuatorVector(ActuatorVector::Zero());
        holdElapsed_ += period_;
    }
    ActuatorVector commanded = tau;
    const bool saturated = clamp(tau);
    if (saturated) {
        flags |= telemetry::kFlagSaturated;
    }
    if (state_ != SafetyState::Fault) {
        saturatedTicks_ = saturated ? saturatedTicks_ + 1 : 0;
        if (saturatedTicks_ >= settings_.saturationTripTicks) {
            Eigen::Index worst = 0;
            (commanded.cwiseAbs().cwiseQuotient(forceMax_)).maxCoeff(&worst);
            latch(SafetyFault::ForceSaturation, static_cast<int>(worst), std::abs(commanded(worst)),
                forceMax_(worst), m);
            tau = slewLimited(holdForces(input));
            holdElapsed_ += period_;
            clamp(tau);
        }
    }

    // After every command and latch of the tick: a resume releases the brakes in the tick it
    // arrives, before the path moves.
    const bool wasBraked = brake_.applied();
    Standstill standstill = Standstill::None;
    if (drivesEnabled_ && state_ == SafetyState::Fault) {
        standstill = Standstill::Settling;
    } else if (drivesEnabled_ && holding(state_) && player_.reference().holding) {
        standstill = Standstill::Planned;
    }
    if (brake_.update(standstill, m.q, dt_) != wasBraked) {
        SafetyEvent e;
        e.code = SafetyEventCode::Brakes;
        e.state = state_;
        e.fault = fault_;
        e.value = brake_.applied() ? 1.0 : 0.0;
        raise(e);
    }

    SupervisorOutput& out = output_;
    out.reference = player_.reference();
    out.tau = tau;
    out.state = state_;
    out.fault = fault_;
    if (state_ == SafetyState::Fault) {
        flags |= telemetry::kFlagFault;
    }
    if (holding(state_) || state_ == SafetyState::Fault || out.reference.holding) {
        flags |= telemetry::kFlagHold;
    }
    out.flags = flags;
    out.drivesEnabled = drivesEnabled_;
    out.latched = latchedThisTick_;
    out.causeAgeSeconds = causeAge_;
    out.brakesApplied = brake_.applied() || !drivesEnabled_;
    lastTau_ = tau;
    lastGravity_ = input.gravity;
    return out;
}

} // namespace genu::safety
