#include "hardware/control_loop.hpp"

#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_regressor.hpp"

#include <stdexcept>

namespace genu::hardware {

namespace {

safety::HardwareFault hardwareFault(RobotFault fault) noexcept
{
    switch (fault) {
    case RobotFault::None: return safety::HardwareFault::None;
    case RobotFault::EncoderFault: return safety::HardwareFault::Encoder;
    case RobotFault::DriveFault: return safety::HardwareFault::Drive;
    case RobotFault::CommandTimeout: return safety::HardwareFault::CommandTimeout;
    case RobotFault::DeviceError: return safety::HardwareFault::Device;
    }
    return safety::HardwareFault::Device;
}

control::Estimator& firstEstimator(const std::vector<control::Estimator*>& estimators)
{
    if (estimators.empty() || estimators.front() == nullptr) {
        throw std::invalid_argument("control loop: at least one estimator is needed");
    }
    return *estimators.front();
}

} // namespace

ControlLoop::ControlLoop(const model::RobotDescription& believed, const control::ReducedModel& model,
                         const control::ControlSettings& control, std::vector<control::Estimator*> estimators,
                         const safety::SupervisorSettings& supervisor, const trajectory::Trajectory& trajectory,
                         double periodSeconds)
    : geometry_(believed.geometry),
      model_(model),
      estimators_(std::move(estimators)),
      controller_(model_, control, firstEstimator(estimators_)),
      supervisor_(believed, supervisor),
      period_(periodSeconds),
      pose_(believed.homePose)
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
    for (const Command& c : input.commands) {
        switch (c.type) {
        case CommandType::Start: command = safety::SafetyCommand::Start; break;
        case CommandType::Pause: command = safety::SafetyCommand::Pause; break;
        case CommandType::Resume: command = safety::SafetyCommand::Resume; break;
        case CommandType::Stop: command = safety::SafetyCommand::Stop; break;
        case CommandType::EmergencyStop: command = safety::SafetyCommand::EmergencyStop; break;
        case CommandType::ClearFault: command = safety::SafetyCommand::Recover; break;
        case CommandType::SetGains:
            controller_.setGains(Eigen::Vector4d(c.kp.data()), Eigen::Vector4d(c.kd.data()));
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
    controlInput_.e = q - reference.q;
    controlInput_.e_dot = measured.qDot - reference.qDot;
    controlInput_.q_dot = measured.qDot;
    controlInput_.dt = dt;
    lastControl_ = controller_.tick(controlInput_);

    safety::SupervisorInput check;
    check.measured = measured;
    check.tau = lastControl_.tau_c;
    check.gravity = lastControl_.gravity;
    check.hardwareFault = hardwareFault(input.reading.fault);
    check.deadlineMissed = input.tick > 0 && input.dt > 1.5 * period_;
    const safety::SupervisorOutput& out = supervisor_.tick(check);
    lastSupervision_ = &out;
    if (out.resetRequested) {
        controller_.reset();
    }
    output.tau = out.tau;

    telemetry::Sample& s = output.sample;
    const trajectory::Reference& tracked = out.reference;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        s.qRef[k] = tracked.q[i];
        s.qDot[k] = measured.qDot[i];
        s.e[k] = q[i] - tracked.q[i];
        s.pose[k] = pose_[i];
    }
    const control::Estimator& estimator = controller_.estimator();
    const control::ParameterVector& theta = estimator.estimate();
    const control::ParameterVector sigma = estimator.uncertainty();
    s.estimatedCount = static_cast<std::int32_t>(theta.size());
    for (Eigen::Index i = 0; i < theta.size() && i < telemetry::kMaxEstimated; ++i) {
        s.thetaHat[static_cast<std::size_t>(i)] = theta[i];
        s.sigma[static_cast<std::size_t>(i)] = i < sigma.size() ? sigma[i] : 0.0;
    }
    s.stage = tracked.stage;
    s.flags |= out.flags;
    for (int i = 0; i < out.eventCount; ++i) {
        const safety::SafetyEvent& e = out.events[static_cast<std::size_t>(i)];
        if (e.code == safety::SafetyEventCode::StageChanged) {
            output.raise(EventCode::StageChanged, e.index);
        } else if (e.code == safety::SafetyEventCode::Fault) {
            output.raise(EventCode::SafetyLimit, static_cast<std::int64_t>(e.fault));
        }
    }
}

} // namespace genu::hardware
