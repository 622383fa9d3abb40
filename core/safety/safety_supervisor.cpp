#include "core/safety/safety_supervisor.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/joint_limits.hpp"
#include "core/model/singularity.hpp"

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

// Raised cosine from 1 to 0 over T.
double fade(double t, double T) noexcept
{
    if (!(T > 0.0) || t >= T) {
        return 0.0;
    }
    return 0.5 + 0.5 * std::cos(3.14159265358979323846 * t / T);
}

} // namespace

const char* safetyStateName(SafetyState state) noexcept
{
    switch (state) {
    case SafetyState::Idle:
        return "idle";
    case SafetyState::Transferring:
        return "transferring";
    case SafetyState::Running:
        return "running";
    case SafetyState::Pausing:
        return "pausing";
    case SafetyState::Paused:
        return "paused";
    case SafetyState::Stopping:
        return "stopping";
    case SafetyState::Stopped:
        return "stopped";
    case SafetyState::EmergencyStopping:
        return "emergency-stopping";
    case SafetyState::EmergencyStopped:
        return "emergency-stopped";
    case SafetyState::Fault:
        return "fault";
    case SafetyState::Completed:
        return "completed";
    case SafetyState::Held:
        return "held";
    }
    return "unknown";
}

const char* safetyFaultName(SafetyFault fault) noexcept
{
    switch (fault) {
    case SafetyFault::None:
        return "none";
    case SafetyFault::TrackingError:
        return "tracking-error";
    case SafetyFault::ActuatorSpeed:
        return "actuator-speed";
    case SafetyFault::Stroke:
        return "stroke";
    case SafetyFault::SphericalCone:
        return "spherical-cone";
    case SafetyFault::CentralUJoint:
        return "central-u-joint";
    case SafetyFault::Singularity:
        return "singularity";
    case SafetyFault::ForceSaturation:
        return "force-saturation";
    case SafetyFault::Stall:
        return "stall";
    case SafetyFault::PoseLost:
        return "pose-lost";
    case SafetyFault::EncoderFault:
        return "encoder-fault";
    case SafetyFault::DriveFault:
        return "drive-fault";
    case SafetyFault::CommandTimeout:
        return "command-timeout";
    case SafetyFault::DeviceError:
        return "device-error";
    case SafetyFault::EncoderFrozen:
        return "encoder-frozen";
    }
    return "unknown";
}

const char* safetyCommandName(SafetyCommand command) noexcept
{
    switch (command) {
    case SafetyCommand::None:
        return "none";
    case SafetyCommand::Start:
        return "start";
    case SafetyCommand::Pause:
        return "pause";
    case SafetyCommand::Resume:
        return "resume";
    case SafetyCommand::Stop:
        return "stop";
    case SafetyCommand::EmergencyStop:
        return "emergency-stop";
    case SafetyCommand::Acknowledge:
        return "acknowledge";
    }
    return "unknown";
}

std::string describeSafetyEvent(const SafetyEvent& e)
{
    static constexpr std::array<const char*, model::kActuatorCount> kActuators{
        "q13", "q23", "q33", "q42"};
    auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", v);
        return std::string(text);
    };
    auto actuator = [&](int i) {
        return i >= 0 && i < model::kActuatorCount
            ? std::string(" on ") + kActuators[static_cast<std::size_t>(i)]
            : std::string();
    };
    switch (e.code) {
    case SafetyEventCode::StateChanged:
        return std::string("state ") + safetyStateName(e.state);
    case SafetyEventCode::Fault: {
        std::string text = std::string("fault ") + safetyFaultName(e.fault);
        switch (e.fault) {
        case SafetyFault::TrackingError:
        case SafetyFault::Stroke:
            return text + actuator(e.index) + ": " + number(e.value * 1e3) + " mm, limit " +
                number(e.limit * 1e3) + " mm";
        case SafetyFault::ActuatorSpeed:
            return text + actuator(e.index) + ": " + number(e.value * 1e3) + " mm/s > " +
                number(e.limit * 1e3) + " mm/s";
        case SafetyFault::ForceSaturation:
            return text + actuator(e.index) + ": " + number(e.value) + " N > " + number(e.limit) +
                " N";
        case SafetyFault::EncoderFrozen:
            if (e.limit < 1.0) { // the held-still rule: metres the others moved
                return text + actuator(e.index) +
                    ": the reading stood still while the others moved by " + number(e.value * 1e3) +
                    " mm > " + number(e.limit * 1e3) + " mm";
            }
            return text + actuator(e.index) +
                ": the reading stood still while the drive's push changed by " + number(e.value) +
                " N > " + number(e.limit) + " N";
        case SafetyFault::SphericalCone:
            return text + " of limb " + std::to_string(e.index + 1) + ": " +
                number(e.value / trajectory::kDegree) + " deg > " +
                number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::CentralUJoint:
            return text + ": " + number(e.value / trajectory::kDegree) + " deg, limit " +
                number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::Singularity:
            return e.index < 0 ? text + ": |det J| " + number(e.value) + " < " + number(e.limit)
                               : text + ": OTS angle " + number(e.value / trajectory::kDegree) +
                    " deg < " + number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::Stall:
            return text + ": the loop did not run for " + number(e.value * 1e3) +
                " ms, tolerable " + number(e.limit * 1e3) + " ms";
        default:
            return text;
        }
    }
    case SafetyEventCode::DrivesDisabled:
        return std::string("drives disabled after ") + safetyFaultName(e.fault) +
            ": the leg rests on the brakes";
    case SafetyEventCode::StallTolerated:
        return "the loop did not run for " + number(e.value * 1e3) + " ms (tolerable " +
            number(e.limit * 1e3) + " ms): the exercise goes on";
    case SafetyEventCode::Acknowledged:
        return std::string("acknowledged ") +
            (e.fault == SafetyFault::None ? "emergency stop" : safetyFaultName(e.fault)) +
            ": holding; resume re-plans from here";
    case SafetyEventCode::LimitWarning:
        return "close to a stroke or singularity limit";
    case SafetyEventCode::CommandRejected:
        return std::string("command ") + safetyCommandName(e.command) + " refused in state " +
            safetyStateName(e.state);
    case SafetyEventCode::StageChanged:
        return "stage " + std::to_string(e.index);
    }
    return "unknown event";
}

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
    : geometry_(description.geometry), limits_(description.limits), settings_(settings),
      player_(description.geometry)
{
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
        !s.holdGains.kp.allFinite() || !s.holdGains.kd.allFinite() ||
        (s.holdGains.kp.array() < 0.0).any() || (s.holdGains.kd.array() < 0.0).any()) {
        throw std::invalid_argument("safety supervisor: settings out of range");
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& drive = description.drives[static_cast<std::size_t>(i)];
        forceMax_(i) = drive.forcePerVolt * drive.saturationVolts;
        frozenForceLimit_(i) = s.encoderFrozenForce +
            2.0 * std::abs(description.friction[static_cast<std::size_t>(i)].coulomb);
    }
}

void SafetySupervisor::load(const trajectory::Trajectory& trajectory) noexcept
{
    trajectory_ = &trajectory;
    player_.load(trajectory);
    state_ = SafetyState::Idle;
    fault_ = SafetyFault::None;
    idleHoldSet_ = false;
    lastStage_ = -1;
    // The fastest any actuator moves on the path (sampled every 20 ms) or in a re-planned transfer.
    double peak = settings_.transferSpeed.linear;
    for (double t = 0.0; t <= trajectory.duration(); t += 0.02) {
        const trajectory::TrajectorySample s = trajectory.sample(t);
        const trajectory::ActuatorReference r =
            trajectory::actuatorReference(geometry_, s.pose, s.poseRate);
        if (r.qDot.allFinite()) {
            peak = std::max(peak, r.qDot.cwiseAbs().maxCoeff());
        }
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
                !poseWithinLimits(measured)) {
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
        encoderTracked_ = false;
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
    const Reference& r = player_.step(dt);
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
    encoderTracked_ = false;
}

void SafetySupervisor::latch(SafetyFault fault, int index, double value, double limit,
    const MeasuredState& measured) noexcept
{
    fault_ = fault;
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
    encoderTracked_ = false;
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

bool SafetySupervisor::poseWithinLimits(const MeasuredState& m) const noexcept
{
    if (!m.poseValid || !m.q.allFinite() || !m.pose.allFinite()) {
        return false;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Interval& stroke = limits_.strokes[static_cast<std::size_t>(i)];
        if (m.q(i) < stroke.min || m.q(i) > stroke.max) {
            return false;
        }
    }
    if (model::checkLimits(limits_, model::inverseKinematics(geometry_, m.pose)).violations != 0) {
        return false;
    }
    const model::SingularityIndices singularity =
        model::singularityIndices(geometry_, limits_, m.pose);
    return std::abs(singularity.determinant) >= limits_.determinantMin &&
        singularity.otsAngleSmallest >= limits_.otsAngleMin;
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
    const MeasuredState& m = input.measured;
    warning_ = false;
    index = -1;
    value = limit = 0.0;
    if (!m.poseValid || !m.q.allFinite() || !m.qDot.allFinite() || !m.pose.allFinite()) {
        return SafetyFault::PoseLost;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Interval& stroke = limits_.strokes[static_cast<std::size_t>(i)];
        const double q = m.q(i);
        if (q < stroke.min || q > stroke.max) {
            index = i;
            value = q;
            limit = q < stroke.min ? stroke.min : stroke.max;
            return SafetyFault::Stroke;
        }
        if (q < stroke.min + settings_.strokeWarningMargin ||
            q > stroke.max - settings_.strokeWarningMargin) {
            warning_ = true;
        }
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double speedMax = limits_.speedMax[static_cast<std::size_t>(i)];
        if (std::abs(m.qDot(i)) > speedMax) {
            index = i;
            value = std::abs(m.qDot(i));
            limit = speedMax;
            return SafetyFault::ActuatorSpeed;
        }
    }
    const ActuatorVector error = m.q - player_.reference().q;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        if (std::abs(error(i)) > settings_.trackingErrorMax) {
            index = i;
            value = std::abs(error(i));
            limit = settings_.trackingErrorMax;
            return SafetyFault::TrackingError;
        }
    }
    const model::LimitCheck joints =
        model::checkLimits(limits_, model::inverseKinematics(geometry_, m.pose));
    for (int i = 0; i < 3; ++i) {
        if ((joints.violations & (model::kCone1 << i)) != 0) {
            index = i;
            value = joints.coneAngles[static_cast<std::size_t>(i)];
            limit = limits_.sphericalConeMax;
            return SafetyFault::SphericalCone;
        }
    }
    if ((joints.violations & model::kCentralUJoint) != 0) {
        value = joints.centralUJointAngle;
        limit = limits_.centralUJointMax;
        return SafetyFault::CentralUJoint;
    }
    const model::SingularityIndices singularity =
        model::singularityIndices(geometry_, limits_, m.pose);
    const double determinant = std::abs(singularity.determinant);
    if (!(determinant >= limits_.determinantMin)) {
        value = determinant;
        limit = limits_.determinantMin;
        return SafetyFault::Singularity;
    }
    if (!(singularity.otsAngleSmallest >= limits_.otsAngleMin)) {
        const auto smallest =
            std::min_element(singularity.otsAngles.begin(), singularity.otsAngles.end());
        index = static_cast<int>(smallest - singularity.otsAngles.begin());
        value = singularity.otsAngleSmallest;
        limit = limits_.otsAngleMin;
        return SafetyFault::Singularity;
    }
    const double factor = settings_.singularityWarningFactor;
    if (determinant < factor * limits_.determinantMin ||
        singularity.otsAngleSmallest < factor * limits_.otsAngleMin) {
        warning_ = true;
    }
    index = frozenEncoder(input, value, limit);
    if (index >= 0) {
        return SafetyFault::EncoderFrozen;
    }
    value = limit = 0.0;
    return SafetyFault::None;
}

int SafetySupervisor::frozenEncoder(
    const SupervisorInput& input, double& value, double& limit) noexcept
{
    const ActuatorVector push = input.tau - input.gravity;
    if (!encoderTracked_ || !push.allFinite()) {
        encoderTracked_ = push.allFinite();
        encoderQ_ = input.measured.q;
        encoderPush_ = push;
        encoderStill_.setZero();
        encoderPushChange_.setZero();
        encoderSnapshot_.colwise() = ActuatorVector(input.measured.q - player_.reference().q);
        encoderLastError_ = encoderError_ = input.measured.q - player_.reference().q;
        return -1;
    }
    encoderLastError_ = encoderError_;
    encoderError_ = input.measured.q - player_.reference().q;
    int frozen = -1;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        if (input.measured.q(i) != encoderQ_(i)) {
            encoderQ_(i) = input.measured.q(i);
            encoderPush_(i) = push(i);
            encoderStill_(i) = 0.0;
            encoderPushChange_(i) = 0.0;
            encoderSnapshot_.col(i) = input.measured.q - player_.reference().q;
            continue;
        }
        encoderStill_(i) += dt_;
        // The largest change since the reading last moved: a reference that turns back brings the
        // push back too, and must not hide that the counter never followed it.
        encoderPushChange_(i) =
            std::max(encoderPushChange_(i), std::abs(push(i) - encoderPush_(i)));
        const double change = encoderPushChange_(i);
        if (frozen < 0 && encoderStill_(i) >= settings_.encoderFrozenSeconds &&
            change > frozenForceLimit_(i)) {
            frozen = i;
            value = change;
            limit = frozenForceLimit_(i);
        }
    }
    return frozen;
}

int SafetySupervisor::suspectEncoder(double& value, double& limit) const noexcept
{
    if (!encoderTracked_) {
        return -1;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double suspicious = settings_.encoderSuspectShare * frozenForceLimit_(i);
        if (encoderStill_(i) >= settings_.encoderFrozenSeconds &&
            encoderPushChange_(i) > suspicious) {
            value = encoderPushChange_(i);
            limit = suspicious;
            return i;
        }
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        // How far the others had moved off their references since this counter last changed, up to
        // the tick before this one (whose reading may be what tripped: a jump is not a drift).
        // Along the path an actuator may stand still while the others follow theirs; held still,
        // nothing but an unseen drift moves them.
        ActuatorVector change = encoderLastError_ - encoderSnapshot_.col(i);
        change(i) = 0.0;
        const double elsewhere = change.cwiseAbs().maxCoeff();
        if (encoderStill_(i) >= settings_.encoderSuspectStillSeconds &&
            elsewhere > settings_.encoderSuspectMotion) {
            value = elsewhere;
            limit = settings_.encoderSuspectMotion;
            return i;
        }
    }
    return -1;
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
    const double step = settings_.holdSlewRate * (dt_ > 0.0 ? dt_ : 0.0);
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
                : suspectEncoder(suspectValue, suspectLimit);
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
        holdElapsed_ += dt_;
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
            holdElapsed_ += dt_;
            clamp(tau);
        }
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
    lastTau_ = tau;
    lastGravity_ = input.gravity;
    return out;
}

} // namespace genu::safety
