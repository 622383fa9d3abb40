#include "hardware/paced_patient.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace genu::hardware {

namespace {

// The centre's speed at the path's pace, below which the intent runs at kMaximumRate (m/s).
constexpr double kSlowestCentre = 1e-4;
constexpr double kSearchStep = 0.01; // s
// A pressing patient's intent: the slowest actuator pace it measures the leg's progress at (m/s)
// and the time it closes the leg's lead over (s).
constexpr double kPressSlowest = 0.002;
constexpr double kPressFollowSeconds = 0.2;

} // namespace

PacedPatient::PacedPatient(
    const model::Geometry& geometry, const PacedPatientSettings& settings) noexcept
    : geometry_(geometry), settings_(settings)
{
}

void PacedPatient::restart() noexcept
{
    started_ = false;
    turned_ = false;
    intent_ = 0.0;
    pace_ = 0.0;
    runs_ = true;
    stoppedFor_ = 0.0;
    relaxFrom_.setZero();
    integral_.setZero();
    force_.setZero();
}

void PacedPatient::findIntent(const model::ActuatorVector& q) noexcept
{
    const trajectory::Trajectory& path = *settings_.path;
    double best = 1e300;
    const double from = std::max(0.0, settings_.pathTime - kSearchSeconds);
    const double to = std::min(path.duration(), settings_.pathTime + kSearchSeconds);
    for (double t = from; t <= to; t += kSearchStep) {
        const double d = (model::actuatorLengths(geometry_, path.sample(t).pose) - q).norm();
        if (d < best) {
            best = d;
            intent_ = t;
        }
    }
}

void PacedPatient::setExerciseRuns(bool runs) noexcept
{
    if (runs && !runs_ && stoppedFor_ >= kReactionSeconds) {
        // Let go: lead afresh from where the leg is, from rest.
        settings_.pathTime = intent_;
        started_ = false;
        pace_ = 0.0;
        integral_.setZero();
    }
    if (runs != runs_) {
        stoppedFor_ = 0.0;
    }
    runs_ = runs;
}

const model::ActuatorVector& PacedPatient::step(
    double t, double h, const model::ActuatorVector& q, const model::ActuatorVector& qDot) noexcept
{
    if (settings_.path == nullptr || t < settings_.start || settings_.path->empty()) {
        force_.setZero();
        return force_;
    }
    if (!started_ && !runs_) {
        force_.setZero(); // waits for the exercise to run
        return force_;
    }
    if (!runs_) {
        stoppedFor_ += h;
        if (stoppedFor_ >= kReactionSeconds) {
            if (stoppedFor_ - h < kReactionSeconds) {
                relaxFrom_ = force_;
            }
            const double left =
                std::max(0.0, 1.0 - (stoppedFor_ - kReactionSeconds) / kRelaxSeconds);
            force_ = left * relaxFrom_;
            return force_;
        }
    }
    if (!started_) {
        findIntent(q);
        started_ = true;
    }
    const trajectory::Trajectory& path = *settings_.path;
    if (settings_.pressForce > 0.0) {
        press(q, qDot, h);
        return force_;
    }
    trajectory::TrajectorySample s = path.sample(intent_);
    const double lag = (model::actuatorLengths(geometry_, s.pose) - q).norm();
    const double wait = std::clamp((kWaitFull - lag) / (kWaitFull - kWaitFrom), 0.0, 1.0);
    const double centre = std::hypot(s.poseRate(0), s.poseRate(1));
    pace_ = s.holding
        ? 0.0
        : std::min(settings_.speed, pace_ + settings_.speed * h / kAccelerationSeconds);
    double rate =
        wait * (s.holding ? 1.0 : std::min(pace_ / std::max(centre, kSlowestCentre), kMaximumRate));
    turned_ = turned_ || (settings_.turnAt >= 0.0 && intent_ >= settings_.turnAt);
    if (turned_ && settings_.intent == PacedIntent::Stopping) {
        rate = 0.0;
    } else if (turned_ && settings_.intent == PacedIntent::Returning) {
        rate = -rate;
    }
    intent_ = std::clamp(intent_ + rate * h, 0.0, path.duration());
    s = path.sample(intent_);
    const model::ActuatorVector qIntent = model::actuatorLengths(geometry_, s.pose);
    const model::ActuatorVector qDotIntent =
        model::actuatorJacobian(geometry_, s.pose) * (s.poseRate * rate);
    const model::ActuatorVector spring = settings_.stiffness * (qIntent - q);
    const double ki = settings_.stiffness / kIntegralSeconds;
    // Persistence that never alone exceeds the force limit (no wind-up).
    integral_ = (integral_ + (qIntent - q) * h)
                    .cwiseMax(-settings_.forceMax / ki)
                    .cwiseMin(settings_.forceMax / ki);
    force_ = (spring + ki * integral_ + settings_.damping * (qDotIntent - qDot))
                 .cwiseMax(-settings_.forceMax)
                 .cwiseMin(settings_.forceMax);
    return force_;
}

void PacedPatient::press(
    const model::ActuatorVector& q, const model::ActuatorVector& qDot, double h) noexcept
{
    // Where the leg is on the path: the intent follows the leg's progress along it (its speed
    // along the path's tangent, and its lead closed over kPressFollowSeconds), never back, and
    // through a hold or a turn at no less than the protocol's time, as a patient who knows the
    // motion.
    const trajectory::Trajectory& path = *settings_.path;
    trajectory::TrajectorySample s = path.sample(intent_);
    const Eigen::Matrix4d j = model::actuatorJacobian(geometry_, s.pose);
    const model::ActuatorVector tangent = j * s.poseRate;
    const double pace = std::max(tangent.norm(), kPressSlowest);
    const model::ActuatorVector u = tangent / pace;
    const model::ActuatorVector lead = q - model::actuatorLengths(geometry_, s.pose);
    // Through a hold and a turn (where the press fades), at least the protocol's time.
    const bool resting = s.holding || std::hypot(s.poseRate(0), s.poseRate(1)) < kPressFadeSpeed;
    const double rate = std::clamp((qDot.dot(u) + lead.dot(u) / kPressFollowSeconds) / pace,
        resting ? 1.0 : 0.0, kMaximumRate);
    intent_ = std::clamp(intent_ + rate * h, 0.0, path.duration());
    s = path.sample(intent_);
    pace_ = s.holding
        ? 0.0
        : std::min(settings_.speed, pace_ + settings_.speed * h / kAccelerationSeconds);
    // Along the path as the actuators move it: the least actuator forces with F_path = f . share
    // = F (share = J X_dot / |(x_dot, z_dot)|), f = F share / |share|^2. A push along the centre's
    // own (x, z) direction instead leaves the path where the centre barely moves (the turns, made
    // of the hip's rotation) and the robot, holding the leg across the path, stalled it there.
    const double along = std::hypot(s.poseRate(0), s.poseRate(1));
    const double fade = std::min(1.0, along / kPressFadeSpeed) * pace_ / settings_.speed;
    force_.setZero();
    if (along > 0.0) {
        const model::ActuatorVector share =
            model::actuatorJacobian(geometry_, s.pose) * s.poseRate / along;
        if (share.squaredNorm() > 0.0) {
            force_ = settings_.pressForce * fade * share / share.squaredNorm();
        }
    }
    if (!force_.allFinite()) {
        force_.setZero();
    }
}

} // namespace genu::hardware
