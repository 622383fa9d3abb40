#include "hardware/sim_robot.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace genu::hardware {

namespace {

constexpr double kTimeTolerance = 1e-9; // s: a scheduled time at a step boundary belongs to it

double movingMassOf(const model::RobotDescription& d) noexcept
{
    using model::Body;
    double m = 0.0;
    for (Body b : {Body::Rod1, Body::Rod2, Body::Rod3, Body::CentralRod, Body::Platform}) {
        m += d.bodies[static_cast<std::size_t>(b)].mass;
    }
    return m;
}

// Raised cosine 0 -> 1 over ramp seconds.
double ramp(double t, double rampSeconds) noexcept
{
    if (rampSeconds <= 0.0 || t >= rampSeconds) {
        return 1.0;
    }
    if (t <= 0.0) {
        return 0.0;
    }
    return 0.5 - 0.5 * std::cos(std::numbers::pi * t / rampSeconds);
}

} // namespace

model::InertialBody combinedBody(
    const model::InertialBody& a, const model::InertialBody& b) noexcept
{
    model::InertialBody c;
    c.mass = a.mass + b.mass;
    if (c.mass <= 0.0) {
        return c;
    }
    c.centreOfMass = (a.mass * a.centreOfMass + b.mass * b.centreOfMass) / c.mass;
    // Parallel axes: I_c = I_a + m_a (|d|^2 1 - d d^T) with d from the combined COM.
    auto shifted = [&](const model::InertialBody& body) {
        const Eigen::Vector3d d = body.centreOfMass - c.centreOfMass;
        return Eigen::Matrix3d(body.inertia +
            body.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
    };
    c.inertia = shifted(a) + shifted(b);
    return c;
}

SimRobot::SimRobot(SimRobotSettings settings)
    : settings_(std::move(settings)), model_(settings_.truth),
      paced_(settings_.truth.geometry, settings_.paced)
{
    if (!(settings_.physicsRateHz >= 1.0) || !std::isfinite(settings_.physicsRateHz)) {
        throw RobotIoError("sim: physics rate must be a finite number >= 1 Hz");
    }
    if (settings_.commandTimeoutSeconds == 0.0) {
        settings_.commandTimeoutSeconds = settings_.truth.watchdogTimeoutSeconds;
    }
    if (!(settings_.commandTimeoutSeconds > 0.0)) {
        throw RobotIoError("sim: command timeout must be > 0 s");
    }
    if (!(settings_.brakeEngageSeconds >= 0.0 && settings_.brakeEngageSeconds < 1.0) ||
        !(settings_.brakeReleaseSeconds >= 0.0 && settings_.brakeReleaseSeconds < 1.0)) {
        throw RobotIoError("sim: brake engage and release times must be within 0-1 s");
    }
    for (const model::Drive& d : settings_.truth.drives) {
        if (!(d.forcePerVolt > 0.0) || !(d.saturationVolts > 0.0) || !(d.metresPerCount > 0.0) ||
            d.dacBits < 1 || d.dacBits > 32 || d.currentLoopTimeConstant < 0.0) {
            throw RobotIoError("sim: invalid drive data in the twin's description");
        }
    }
    for (const SimFault& f : settings_.faults) {
        if (f.actuator < 0 || f.actuator >= model::kActuatorCount) {
            throw RobotIoError(
                "sim: fault actuator must be 0..3, got " + std::to_string(f.actuator));
        }
    }
    auto byTime = [](const auto& x, const auto& y) { return x.time < y.time; };
    std::stable_sort(settings_.payloads.begin(), settings_.payloads.end(), byTime);
    std::stable_sort(settings_.faults.begin(), settings_.faults.end(), byTime);
    movingMass_ = movingMassOf(settings_.truth);
}

void SimRobot::configure(double controlPeriodSeconds)
{
    if (!(controlPeriodSeconds > 0.0) || !std::isfinite(controlPeriodSeconds)) {
        throw RobotIoError("sim: control period must be > 0 s");
    }
    period_ = controlPeriodSeconds;
    substeps_ =
        std::max(1, static_cast<int>(std::lround(controlPeriodSeconds * settings_.physicsRateHz)));
    step_ = period_ / substeps_;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const double tc =
            settings_.truth.drives[static_cast<std::size_t>(i)].currentLoopTimeConstant;
        lagFactor_[i] = tc > 0.0 ? 1.0 - std::exp(-step_ / tc) : 1.0;
    }
    state_.pose = settings_.initialPose;
    state_.poseRate.setZero();
    volts_.setZero();
    applied_.setZero();
    payload_ = model::InertialBody{};
    motionFiltered_.setZero();
    motionDirection_.setZero();
    motionEnvelope_ = 0.0;
    paced_.restart();
    time_ = 0.0;
    lastWrite_ = 0.0;
    nextPayload_ = nextFault_ = 0;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        frozen_[i] = driveFailed_[i] = false;
        countOffset_[i] = frozenCounts_[i] = 0;
    }
    linkLost_ = false;
    externalUntil_ = -1.0;
    fault_ = RobotFault::None;
    reads_ = 0;
    stepsTaken_ = 0;
    clockOriginNs_ = 0;
    endStopDepth_.setZero();
    active_ = false;
    configured_ = true;
    applySchedules();
    applyBodies();
}

void SimRobot::activate()
{
    if (!configured_) {
        throw RobotIoError("sim: activate() before configure()");
    }
    volts_.setZero();
    lastWrite_ = time_;
    active_ = true;
    brakesCommanded_ = brakesHolding_ = false;
}

void SimRobot::setBrakes(bool applied) noexcept
{
    if (applied != brakesCommanded_) {
        brakesCommanded_ = applied;
        brakesChanged_ = time_;
    }
}

void SimRobot::deactivate() noexcept
{
    active_ = false;
    volts_.setZero();
}

model::ActuatorVector SimRobot::trueQ() const noexcept
{
    return model::actuatorLengths(model_.geometry(), state_.pose);
}

void SimRobot::latch(RobotFault fault) noexcept
{
    if (fault_ == RobotFault::None) {
        fault_ = fault;
    }
    volts_.setZero();
}

void SimRobot::applyBodies() noexcept
{
    if (settings_.legPresent) {
        model_.setPayload(combinedBody(settings_.leg, payload_));
    } else if (payload_.mass > 0.0) {
        model_.setPayload(payload_);
    } else {
        model_.clearPayload();
    }
}

void SimRobot::setPayload(const model::InertialBody& payload) noexcept
{
    payload_ = payload;
    applyBodies();
}

void SimRobot::applySchedules() noexcept
{
    bool bodiesChanged = false;
    while (nextPayload_ < settings_.payloads.size() &&
        settings_.payloads[nextPayload_].time <= time_ + kTimeTolerance) {
        payload_ = settings_.payloads[nextPayload_++].body;
        bodiesChanged = true;
    }
    if (bodiesChanged) {
        applyBodies();
    }
    while (nextFault_ < settings_.faults.size() &&
        settings_.faults[nextFault_].time <= time_ + kTimeTolerance) {
        const SimFault& f = settings_.faults[nextFault_++];
        const auto i = static_cast<std::size_t>(f.actuator);
        switch (f.kind) {
        case SimFaultKind::EncoderFreeze:
            if (!frozen_[i]) {
                const model::ActuatorVector q = trueQ();
                frozenCounts_[i] = static_cast<std::int64_t>(std::floor(
                                       q[f.actuator] / settings_.truth.drives[i].metresPerCount)) +
                    countOffset_[i];
            }
            frozen_[i] = true;
            if (f.reported) {
                latch(RobotFault::EncoderFault);
            }
            break;
        case SimFaultKind::EncoderJump:
            countOffset_[i] += f.counts;
            if (f.reported) {
                latch(RobotFault::EncoderFault);
            }
            break;
        case SimFaultKind::DriveFault:
            driveFailed_[i] = true;
            if (f.reported) {
                latch(RobotFault::DriveFault);
            }
            break;
        case SimFaultKind::CommandTimeout:
            linkLost_ = true;
            break;
        case SimFaultKind::ExternalForce:
            external_ = f.wrench;
            externalUntil_ = f.time + f.duration;
            break;
        }
    }
}

model::PlatformWrench SimRobot::scriptedWrench() const noexcept
{
    model::PlatformWrench w;
    for (const ScriptedWrench& s : settings_.voluntary) {
        const double local = time_ - s.start;
        if (local < 0.0 || local > s.duration) {
            continue;
        }
        const double k =
            std::min(ramp(local, s.rampSeconds), ramp(s.duration - local, s.rampSeconds));
        // Voluntary efforts act at the leg's contact point: the first script's point stands for
        // all.
        w.point = s.wrench.point;
        w.force += k * s.wrench.force;
        w.torque += k * s.wrench.torque;
        w.force += k * motionEnvelope_ * s.alongMotion *
            Eigen::Vector3d(motionDirection_.x(), 0.0, motionDirection_.y());
    }
    return w;
}

void SimRobot::integrate(
    const model::ActuatorVector& tau, const model::PlatformWrench& wrench) noexcept
{
    constexpr auto law = model::FrictionLaw::Smooth;
    switch (settings_.integrator) {
    case SimIntegrator::RungeKutta4:
        state_ = model_.rungeKuttaStep(state_, tau, wrench, law, step_);
        return;
    case SimIntegrator::Heun: {
        const model::Pose a1 = model_.forwardDynamics(state_, tau, wrench, law).poseAcceleration;
        model::DynamicState predicted;
        predicted.pose = state_.pose + step_ * state_.poseRate;
        predicted.poseRate = state_.poseRate + step_ * a1;
        const model::Pose a2 = model_.forwardDynamics(predicted, tau, wrench, law).poseAcceleration;
        state_.pose += 0.5 * step_ * (state_.poseRate + predicted.poseRate);
        state_.poseRate += 0.5 * step_ * (a1 + a2);
        return;
    }
    case SimIntegrator::SemiImplicitEuler:
        state_.poseRate +=
            step_ * model_.forwardDynamics(state_, tau, wrench, law).poseAcceleration;
        state_.pose += step_ * state_.poseRate;
        return;
    }
}

void SimRobot::followMotion() noexcept
{
    const Eigen::Vector2d v(state_.poseRate[0], state_.poseRate[1]);
    motionFiltered_ += std::min(1.0, step_ / kMotionFilterSeconds) * (v - motionFiltered_);
    const double speed = motionFiltered_.norm();
    const double fade = step_ / kMotionFadeSeconds;
    if (speed > kMotionSpeedMin) {
        const Eigen::Vector2d direction = motionFiltered_ / speed;
        if (motionEnvelope_ <= 0.0 || direction.dot(motionDirection_) > 0.0) {
            motionDirection_ = direction; // the same stroke, or a new one from rest
            motionEnvelope_ = std::min(1.0, motionEnvelope_ + fade);
        } else {
            motionEnvelope_ = std::max(0.0, motionEnvelope_ - fade); // reversed: fade out first
        }
    } else {
        motionEnvelope_ = std::max(0.0, motionEnvelope_ - fade);
    }
}

void SimRobot::advance(int steps) noexcept
{
    for (int s = 0; s < steps; ++s) {
        applySchedules();
        const double sinceChange = time_ - brakesChanged_ + kTimeTolerance;
        brakesHolding_ = brakesCommanded_
            ? brakesHolding_ || sinceChange >= settings_.brakeEngageSeconds
            : brakesHolding_ && sinceChange < settings_.brakeReleaseSeconds;
        followMotion();
        if (active_ && fault_ == RobotFault::None &&
            time_ - lastWrite_ > settings_.commandTimeoutSeconds + kTimeTolerance) {
            latch(RobotFault::CommandTimeout);
        }
        const bool enabled = active_ && fault_ == RobotFault::None;
        model::ActuatorVector target = model::ActuatorVector::Zero();
        for (int i = 0; i < model::kActuatorCount; ++i) {
            const auto d = static_cast<std::size_t>(i);
            if (enabled && !driveFailed_[d]) {
                target[i] = volts_[i] * settings_.truth.drives[d].forcePerVolt;
            }
            applied_[i] += lagFactor_[i] * (target[i] - applied_[i]);
        }
        if (brakesApplied()) {
            state_.poseRate.setZero();
        } else {
            const model::ActuatorVector q = trueQ();
            model::ActuatorVector tau = applied_ + endStopForces(q);
            if (settings_.paced.path != nullptr) {
                const model::ActuatorVector qDot =
                    model::actuatorJacobian(model_.geometry(), state_.pose) * state_.poseRate;
                tau += paced_.step(time_, step_, q, qDot);
            }
            if (time_ < externalUntil_) {
                tau += model_.externalForces(state_.pose, external_);
            }
            integrate(tau, scriptedWrench());
        }
        ++stepsTaken_;
        time_ += step_;
    }
}

model::ActuatorVector SimRobot::endStopForces(const model::ActuatorVector& q) noexcept
{
    model::ActuatorVector force = model::ActuatorVector::Zero();
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Interval& stroke = settings_.truth.limits.strokes[static_cast<std::size_t>(i)];
        // Positive into the stop at either end; its rate from the previous step's depth.
        const double depth = std::max(stroke.min - q[i], q[i] - stroke.max);
        if (depth > 0.0) {
            const double rate = endStopDepth_[i] > 0.0 ? (depth - endStopDepth_[i]) / step_ : 0.0;
            const double push = std::max(0.0, kEndStopStiffness * depth + kEndStopDamping * rate);
            force[i] = q[i] < stroke.min ? push : -push;
        }
        endStopDepth_[i] = std::max(depth, 0.0);
    }
    return force;
}

int SimRobot::stepsToTake() noexcept
{
    if (settings_.clock == nullptr) {
        return reads_ == 0 ? 0 : substeps_;
    }
    const std::int64_t nowNs = settings_.clock->nowNs();
    if (reads_ == 0) {
        clockOriginNs_ = nowNs;
        return 0;
    }
    const double elapsed = static_cast<double>(nowNs - clockOriginNs_) * 1e-9;
    // The small tolerance keeps a clock exactly on a step boundary from landing one step short.
    const auto due = static_cast<std::int64_t>(std::floor(elapsed / step_ + 1e-6)) - stepsTaken_;
    const auto most = static_cast<std::int64_t>(std::ceil(kMaxCatchUpSeconds / step_));
    return static_cast<int>(std::clamp<std::int64_t>(due, 0, most));
}

RobotReading SimRobot::read() noexcept
{
    RobotReading r;
    if (!configured_) {
        return r;
    }
    advance(stepsToTake());
    ++reads_;
    const model::ActuatorVector q = trueQ();
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const auto d = static_cast<std::size_t>(i);
        const double mpc = settings_.truth.drives[d].metresPerCount;
        const std::int64_t counts = frozen_[d]
            ? frozenCounts_[d]
            : static_cast<std::int64_t>(std::floor(q[i] / mpc)) + countOffset_[d];
        r.q[i] = static_cast<double>(counts) * mpc;
    }
    r.sampleTime = time_;
    r.fault = fault_;
    r.status = fault_ != RobotFault::None ? RobotStatus::Faulted
                                          : (active_ ? RobotStatus::Ok : RobotStatus::Inactive);
    return r;
}

void SimRobot::write(const model::ActuatorVector& tau) noexcept
{
    if (!active_ || fault_ != RobotFault::None || linkLost_) {
        return;
    }
    lastWrite_ = time_;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Drive& d = settings_.truth.drives[static_cast<std::size_t>(i)];
        const double v = std::isfinite(tau[i]) ? tau[i] / d.forcePerVolt : 0.0;
        // Bipolar DAC: 2^bits codes over [-Vs, Vs), 0 V exact.
        const double lsb = 2.0 * d.saturationVolts / std::ldexp(1.0, d.dacBits);
        const double top = std::ldexp(1.0, d.dacBits - 1);
        const double code = std::clamp(std::nearbyint(v / lsb), -top, top - 1.0);
        volts_[i] = code * lsb;
    }
}

void SimRobot::setHeartbeat(bool high) noexcept { heartbeat_ = high; }

void SimRobot::onError() noexcept
{
    volts_.setZero();
    if (fault_ == RobotFault::None) {
        fault_ = RobotFault::DeviceError;
    }
}

} // namespace genu::hardware
