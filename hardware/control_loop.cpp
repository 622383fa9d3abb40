#include "hardware/control_loop.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_regressor.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace genu::hardware {

namespace {

safety::HardwareFault hardwareFault(RobotFault fault) noexcept
{
    switch (fault) {
    case RobotFault::None:
        return safety::HardwareFault::None;
    case RobotFault::EncoderFault:
        return safety::HardwareFault::Encoder;
    case RobotFault::DriveFault:
        return safety::HardwareFault::Drive;
    case RobotFault::CommandTimeout:
        return safety::HardwareFault::CommandTimeout;
    case RobotFault::DeviceError:
        return safety::HardwareFault::Device;
    }
    return safety::HardwareFault::Device;
}

CommandType commandTypeOf(safety::SafetyCommand c) noexcept
{
    switch (c) {
    case safety::SafetyCommand::Start:
        return CommandType::Start;
    case safety::SafetyCommand::Pause:
        return CommandType::Pause;
    case safety::SafetyCommand::Resume:
        return CommandType::Resume;
    case safety::SafetyCommand::Stop:
        return CommandType::Stop;
    case safety::SafetyCommand::EmergencyStop:
        return CommandType::EmergencyStop;
    case safety::SafetyCommand::Acknowledge:
    case safety::SafetyCommand::None:
        break;
    }
    return CommandType::Acknowledge;
}

control::Estimator& firstEstimator(const std::vector<control::Estimator*>& estimators)
{
    if (estimators.empty() || estimators.front() == nullptr) {
        throw std::invalid_argument("control loop: at least one estimator is needed");
    }
    return *estimators.front();
}

} // namespace

ControlLoop::ControlLoop(const model::RobotDescription& believed,
    const control::ReducedModel& model, const control::ControlSettings& control,
    std::vector<control::Estimator*> estimators, const safety::SupervisorSettings& supervisor,
    const trajectory::Trajectory& trajectory, double periodSeconds)
    : geometry_(believed.geometry), dynamics_(believed), model_(model),
      estimators_(std::move(estimators)), controller_(model_, control, firstEstimator(estimators_)),
      supervisor_(believed, supervisor), period_(periodSeconds), pose_(believed.homePose)
{
    if (!(periodSeconds > 0.0)) {
        throw std::invalid_argument("control loop: the period must be > 0 s");
    }
    for (const control::Estimator* e : estimators_) {
        if (e == nullptr) {
            throw std::invalid_argument("control loop: null estimator");
        }
    }
    supervisor_.load(trajectory);
    idleSupervision_.state = supervisor_.state();
    lastSupervision_ = &idleSupervision_;
}

void ControlLoop::velocity(const RobotReading& reading, double dt) noexcept
{
    tickTime_ += dt;
    const double time = reading.sampleTime >= 0.0 ? reading.sampleTime : tickTime_;
    if (first_) {
        first_ = false;
        qDot_.setZero();
    } else {
        const double interval = time - timePrevious_;
        if (interval >= kMinimumVelocityInterval * period_) {
            qDot_ = (reading.q - qPrevious_) / interval;
        } else if (interval >= 0.0) {
            return;
        }
        // A stamp that went backwards (the backend was configured again) starts a new time base.
    }
    qPrevious_ = reading.q;
    timePrevious_ = time;
}

void ControlLoop::onTick(const TickInput& input, TickOutput& output) noexcept
{
    const double dt = input.dt > 0.0 ? input.dt : period_;
    safety::SafetyCommand command = safety::SafetyCommand::None;
    bool resetEstimate = false;
    for (const Command& c : input.commands) {
        switch (c.type) {
        case CommandType::Start:
            command = safety::SafetyCommand::Start;
            break;
        case CommandType::Pause:
            command = safety::SafetyCommand::Pause;
            break;
        case CommandType::Resume:
            command = safety::SafetyCommand::Resume;
            break;
        case CommandType::Stop:
            command = safety::SafetyCommand::Stop;
            break;
        case CommandType::EmergencyStop:
            command = safety::SafetyCommand::EmergencyStop;
            break;
        case CommandType::Acknowledge:
            command = safety::SafetyCommand::Acknowledge;
            break;
        case CommandType::ResetEstimate:
            resetEstimate = true;
            break;
        case CommandType::SetGains:
            controller_.setGains(Eigen::Vector4d(c.kp.data()), Eigen::Vector4d(c.kd.data()));
            break;
        case CommandType::SetGuidance:
            if (supervisor_.setGuidance(c.guidance)) {
                output.raise(EventCode::GuidanceChanged,
                    static_cast<std::int64_t>(
                        std::llround(supervisor_.guidance().target() * 100.0)));
            } else {
                output.raise(EventCode::CommandRefused,
                    static_cast<std::int64_t>(CommandType::SetGuidance) |
                        (static_cast<std::int64_t>(supervisor_.state()) << 8));
            }
            break;
        case CommandType::SwitchEstimator:
            if (c.estimator >= 0 && static_cast<std::size_t>(c.estimator) < estimators_.size()) {
                controller_.switchEstimator(*estimators_[static_cast<std::size_t>(c.estimator)]);
            }
            break;
        }
        // An emergency stop in the same tick as anything else wins.
        if (c.type == CommandType::EmergencyStop) {
            break;
        }
    }
    if (resetEstimate) {
        // The estimate changes the compensation of a leg that rests on the platform: only while the
        // robot holds still on purpose, and blended, never during motion or a fault.
        if (safety::SafetySupervisor::holding(supervisor_.state())) {
            controller_.resetEstimate();
            output.raise(EventCode::EstimateReset);
        } else {
            output.raise(EventCode::CommandRefused,
                static_cast<std::int64_t>(CommandType::ResetEstimate) |
                    (static_cast<std::int64_t>(supervisor_.state()) << 8));
        }
    }

    const model::ActuatorVector& q = input.reading.q;
    safety::MeasuredState measured;
    measured.q = q;
    velocity(input.reading, dt);
    measured.qDot = qDot_;
    const model::ForwardKinematicsResult fk = model::forwardKinematics(geometry_, q, pose_);
    poseValid_ = fk.converged;
    if (poseValid_) {
        pose_ = fk.pose;
    }
    measured.pose = pose_;
    measured.poseValid = poseValid_;

    const trajectory::Reference& reference = supervisor_.reference(command, measured, dt);

    if (poseValid_) {
        controlInput_.K_G = model::gravityRegressor(geometry_, pose_);
    }
    controlInput_.regressorCurrent = poseValid_;
    // A guided exercise's PD sees g of the error across the path (path_guidance.hpp).
    controlInput_.e = supervisor_.guidance().shaped(q - reference.q);
    controlInput_.e_dot = measured.qDot - reference.qDot;
    controlInput_.q_dot = measured.qDot;
    controlInput_.dt = dt;
    // M(q) q_ref_ddot + C(q, q_dot) q_dot, with the reference's acceleration (a difference of its
    // smooth velocity: the measured one is two differences of quantized positions) and rate.
    const model::ActuatorVector qRefDdot = haveReference_
        ? model::ActuatorVector((reference.qDot - qRefDotPrevious_) / dt)
        : model::ActuatorVector(model::ActuatorVector::Zero());
    qRefDotPrevious_ = reference.qDot;
    haveReference_ = true;
    if (poseValid_) {
        const model::DynamicTerms terms = dynamics_.terms(pose_, reference.poseRate);
        controlInput_.inertialForce = terms.massMatrix * qRefDdot + terms.coriolis;
        jacobian_ = terms.jacobian;
    }
    controlInput_.weighing = supervisor_.player().mode() == trajectory::PlayerMode::Path &&
        supervisor_.player().pathTime() <= weighingEnd_;
    lastControl_ = controller_.command(controlInput_);

    safety::SupervisorInput check;
    check.measured = measured;
    check.tau = lastControl_.tau_c;
    check.gravity = lastControl_.gravity;
    check.hardwareFault = hardwareFault(input.reading.fault);
    check.interruptionSeconds =
        input.tick > 0 && input.dt > 1.5 * period_ ? input.dt - period_ : 0.0;
    const safety::SupervisorOutput& out = supervisor_.tick(check);
    lastSupervision_ = &out;
    if (out.latched) {
        controller_.holdTrustedEstimate(out.causeAgeSeconds,
            out.drivesEnabled ? control::EstimateBlend::Blended : control::EstimateBlend::AtOnce);
    }
    // Only a tick of normal running along the path (not one of its planned holds: algorithms.md),
    // whose command reached the drives unclamped, teaches.
    const bool learn = out.state == safety::SafetyState::Running &&
        (out.flags & telemetry::kFlagSaturated) == 0 && out.drivesEnabled &&
        input.reading.fault == RobotFault::None &&
        (!learnOnlyWhileWeighing_ || controlInput_.weighing);
    controller_.learn(out.tau, learn ? control::Learning::Learn : control::Learning::Freeze);
    lastControl_ = controller_.lastOutput();
    controller_.effortInput(out.tau, effortInput_);
    effortInput_.jacobian = jacobian_;
    effortInput_.poseRate = out.reference.poseRate;
    control::estimatePatientEffort(controller_.settings(), effortInput_, effort_);
    output.tau = out.tau;
    output.disableDrives = !out.drivesEnabled;
    output.disableReason = static_cast<std::int64_t>(out.fault);
    output.brakesApplied = out.brakesApplied;

    telemetry::Sample& s = output.sample;
    const trajectory::Reference& tracked = out.reference;
    error_ = q - tracked.q;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.qRef[k] = tracked.q[i];
        s.qDot[k] = measured.qDot[i];
        s.e[k] = error_[i];
        s.pose[k] = pose_[i];
    }
    const control::ParameterVector& theta = controller_.estimate();
    const control::ParameterVector& sigma = controller_.uncertainty();
    s.estimatedCount = static_cast<std::int32_t>(theta.size());
    for (Eigen::Index i = 0; i < theta.size() && i < telemetry::kMaxEstimated; ++i) {
        s.thetaHat[static_cast<std::size_t>(i)] = theta[i];
        s.sigma[static_cast<std::size_t>(i)] = i < sigma.size() ? sigma[i] : 0.0;
    }
    for (int i = 0; i < model::kActuatorCount; ++i) {
        s.effort[static_cast<std::size_t>(i)] = effort_.platform[i];
    }
    s.effortAlongPath = effort_.alongPathValid ? effort_.alongPath : 0.0;
    s.effortAlongPathSigma = effort_.alongPathValid ? effort_.alongPathSigma : 0.0;
    if (effort_.alongPathValid) {
        s.flags |= telemetry::kFlagEffortAlongPath;
    }
    s.stage = tracked.stage;
    s.flags |= out.flags;
    if (learn) {
        s.flags |= telemetry::kFlagLearning;
    }
    if (controlInput_.weighing) {
        s.flags |= telemetry::kFlagWeighing;
    }
    if (out.brakesApplied) {
        s.flags |= telemetry::kFlagBrakes;
    }
    for (int i = 0; i < out.eventCount; ++i) {
        const safety::SafetyEvent& e = out.events[static_cast<std::size_t>(i)];
        switch (e.code) {
        case safety::SafetyEventCode::StageChanged:
            output.raise(EventCode::StageChanged, e.index);
            break;
        case safety::SafetyEventCode::Fault:
            output.raise(EventCode::SafetyLimit, static_cast<std::int64_t>(e.fault));
            if (e.fault == safety::SafetyFault::Stall) {
                // The stall's length for the record, at the priority of the hold it led to.
                output.raise(
                    EventCode::LoopStall, EventPriority::High, std::llround(e.value * 1e6), 0);
            }
            break;
        case safety::SafetyEventCode::StallTolerated:
            output.raise(
                EventCode::LoopStall, static_cast<std::int64_t>(std::llround(e.value * 1e6)));
            break;
        case safety::SafetyEventCode::Acknowledged:
            output.raise(EventCode::Acknowledged, static_cast<std::int64_t>(e.fault));
            break;
        case safety::SafetyEventCode::CommandRejected:
            output.raise(EventCode::CommandRefused,
                static_cast<std::int64_t>(commandTypeOf(e.command)) |
                    (static_cast<std::int64_t>(e.state) << 8));
            break;
        case safety::SafetyEventCode::Brakes:
            output.raise(EventCode::Brakes, e.value > 0.5 ? 1 : 0);
            break;
        case safety::SafetyEventCode::StateChanged:
        case safety::SafetyEventCode::DrivesDisabled:
        case safety::SafetyEventCode::LimitWarning:
            break;
        }
    }
}

model::Pose ControlLoop::measuredPoseRate() const noexcept
{
    if (!poseValid_) {
        return model::Pose::Zero();
    }
    const model::Pose rate =
        model::actuatorJacobian(geometry_, pose_).partialPivLu().solve(controlInput_.q_dot);
    return rate.allFinite() ? rate : model::Pose(model::Pose::Zero());
}

} // namespace genu::hardware
