#include "core/trajectory/trajectory_player.hpp"

#include "core/model/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace genu::trajectory {

namespace {

// Below these the path's tangent, and the chord ahead, have no direction (m/s, m).
constexpr double kTangentMin = 1e-4;
constexpr double kChordMin = 1e-6;
// s of path time: the furthest a path at rest is looked along for its way on (a hold's length).
constexpr double kDirectionHorizon = 10.0;

} // namespace

void TrajectoryPlayer::load(const Trajectory& trajectory) noexcept
{
    trajectory_ = &trajectory;
    restart();
}

void TrajectoryPlayer::restart() noexcept
{
    mode_ = PlayerMode::Path;
    pathTime_ = 0.0;
    rate_ = rateStart_ = rateTarget_ = 0.0;
    rampElapsed_ = rampDuration_ = 0.0;
    speedCap_ = 0.0;
    centreSpeedCap_ = 0.0;
    lastSpeed_ = 0.0;
    evaluate();
}

bool TrajectoryPlayer::finished() const noexcept
{
    return trajectory_ != nullptr && pathTime_ >= trajectory_->duration();
}

void TrajectoryPlayer::rampRate(double target, double duration) noexcept
{
    rateStart_ = rate_;
    rateTarget_ = std::max(0.0, target);
    speedCap_ = 0.0;
    centreSpeedCap_ = 0.0;
    rampElapsed_ = 0.0;
    rampDuration_ = std::max(0.0, duration);
    if (rampDuration_ == 0.0) {
        rate_ = rateTarget_;
    }
    if (mode_ == PlayerMode::Transfer && rateTarget_ == 0.0) {
        resumeAfterTransfer_ = false; // a stop during the transfer ends at rest
    }
}

void TrajectoryPlayer::transferFrom(const Pose& from, const SpeedLimits& limits,
    double minimumDuration, double resumeDuration, bool resume) noexcept
{
    const Pose to = trajectory_ != nullptr ? trajectory_->sample(pathTime_).pose : from;
    const Pose delta = to - from;
    // Peak speed of a minimum-jerk line: 1.875 |delta| / T (motion_profile.hpp).
    const double linear = std::hypot(delta(0), delta(1)) / std::max(limits.linear, 1e-9);
    const double angular =
        std::max(std::abs(delta(2)), std::abs(delta(3))) / std::max(limits.angular, 1e-9);
    transferFrom_ = from;
    transferTo_ = to;
    transferTime_ = 0.0;
    transferDuration_ =
        std::max(kMinimumJerkPeakRate * std::max(linear, angular), std::max(minimumDuration, 1e-3));
    resumeDuration_ = resumeDuration;
    resumeAfterTransfer_ = resume;
    mode_ = PlayerMode::Transfer;
    // The transfer's own time runs at rate 1 (it starts and ends at rest by itself).
    rate_ = rateStart_ = rateTarget_ = 1.0;
    rampElapsed_ = rampDuration_ = 0.0;
    speedCap_ = 0.0;
    centreSpeedCap_ = 0.0;
    evaluate();
}

void TrajectoryPlayer::setRate(
    double rate, double speedCap, double accelerationCap, double centreSpeedCap) noexcept
{
    if (mode_ != PlayerMode::Path || !std::isfinite(rate) || !(speedCap > 0.0) ||
        !(accelerationCap > 0.0)) {
        return;
    }
    rate_ = rateStart_ = rateTarget_ = std::max(0.0, rate);
    rampElapsed_ = rampDuration_ = 0.0;
    speedCap_ = speedCap;
    centreSpeedCap_ = std::isfinite(centreSpeedCap) ? std::max(centreSpeedCap, 0.0) : 0.0;
    accelerationCap_ = accelerationCap;
}

void TrajectoryPlayer::hold(const Pose& pose, const ActuatorVector& q) noexcept
{
    mode_ = PlayerMode::Hold;
    holdPose_ = pose;
    holdQ_ = q;
    rate_ = rateStart_ = rateTarget_ = 0.0;
    rampElapsed_ = rampDuration_ = 0.0;
    speedCap_ = 0.0;
    centreSpeedCap_ = 0.0;
    evaluate();
}

double TrajectoryPlayer::advanceRate(double dt) noexcept
{
    const double previous = rate_;
    if (!rampDone()) {
        rampElapsed_ = std::min(rampElapsed_ + dt, rampDuration_);
        const double s = minimumJerk(rampElapsed_ / rampDuration_).s;
        rate_ = rateStart_ + (rateTarget_ - rateStart_) * s;
    }
    return 0.5 * (previous + rate_) * dt; // trapezoid: exact to O(dt^3) for the smooth ramp
}

const Reference& TrajectoryPlayer::step(double dt) noexcept
{
    if (!(dt > 0.0) || !std::isfinite(dt)) {
        dt = 0.0;
    }
    lastStep_ = dt;
    switch (mode_) {
    case PlayerMode::Path:
        pathTime_ += advanceRate(dt);
        if (trajectory_ != nullptr) {
            pathTime_ = std::min(pathTime_, trajectory_->duration());
        }
        break;
    case PlayerMode::Transfer:
        transferTime_ += advanceRate(dt);
        if (transferTime_ >= transferDuration_) {
            mode_ = PlayerMode::Path;
            rate_ = rateStart_ = rateTarget_ = 0.0;
            rampElapsed_ = rampDuration_ = 0.0;
            if (resumeAfterTransfer_) {
                rampRate(1.0, resumeDuration_);
            }
        }
        break;
    case PlayerMode::Hold:
        break;
    }
    evaluate();
    return reference_;
}

void TrajectoryPlayer::evaluate() noexcept
{
    switch (mode_) {
    case PlayerMode::Path: {
        if (trajectory_ == nullptr) {
            break;
        }
        const TrajectorySample s = trajectory_->sample(pathTime_);
        // q_ref_dot = J X_ref_dot is linear in the rate: one Jacobian gives the tangent and it.
        const ActuatorReference a = actuatorReference(geometry_, s.pose, s.poseRate);
        const double fastest = a.qDot.cwiseAbs().maxCoeff();
        if (speedCap_ > 0.0) {
            const double cap =
                std::min(speedCap_, lastSpeed_ + accelerationCap_ * std::max(lastStep_, 0.0));
            if (rate_ * fastest > cap) {
                rate_ = rateStart_ = rateTarget_ = cap / fastest;
            }
        }
        // The centre's cap where the sample is, not where the last tick was: out of a turn the
        // path speeds up within a tick.
        const double centre = s.finished ? 0.0 : std::hypot(s.poseRate(0), s.poseRate(1));
        if (centreSpeedCap_ > 0.0 && rate_ * centre > centreSpeedCap_) {
            rate_ = rateStart_ = rateTarget_ = centreSpeedCap_ / centre;
        }
        lastSpeed_ = rate_ * fastest;
        const double speed = s.finished ? 0.0 : a.qDot.norm();
        if (speed > kTangentMin) {
            reference_.qDirection = a.qDot / speed;
        } else {
            // At rest here: the way the path goes on, past a hold.
            reference_.qDirection.setZero();
            for (double ahead = kDirectionLookAhead; ahead <= kDirectionHorizon;
                 ahead += kDirectionLookAhead) {
                const double t = std::min(pathTime_ + ahead, trajectory_->duration());
                const ActuatorVector chord =
                    model::actuatorLengths(geometry_, trajectory_->sample(t).pose) - a.q;
                const double length = chord.norm();
                if (length > kChordMin) {
                    reference_.qDirection = chord / length;
                    break;
                }
                if (t >= trajectory_->duration()) {
                    break;
                }
            }
        }
        reference_.pose = s.pose;
        reference_.poseRate = s.poseRate * rate_;
        reference_.q = a.q;
        reference_.qTangent = s.finished ? ActuatorVector(ActuatorVector::Zero()) : a.qDot;
        reference_.centrePace = centre;
        reference_.qDot = a.qDot * rate_;
        reference_.stage = s.stage;
        reference_.repetition = s.repetition;
        reference_.holding = s.holding || s.finished || rate_ == 0.0;
        reference_.plannedHold = s.holding || s.finished;
        break;
    }
    case PlayerMode::Transfer: {
        const TimeLaw law = minimumJerk(transferTime_ / transferDuration_);
        const Pose delta = transferTo_ - transferFrom_;
        const Pose pose = transferFrom_ + law.s * delta;
        const Pose rate = delta * (law.rate * rate_ / transferDuration_);
        const ActuatorReference a = actuatorReference(geometry_, pose, rate);
        reference_.pose = pose;
        reference_.poseRate = rate;
        reference_.q = a.q;
        reference_.qDot = a.qDot;
        reference_.qTangent.setZero();
        reference_.centrePace = 0.0;
        reference_.qDirection.setZero();
        reference_.holding = false;
        reference_.plannedHold = false;
        break;
    }
    case PlayerMode::Hold:
        reference_.pose = holdPose_;
        reference_.poseRate.setZero();
        reference_.q = holdQ_;
        reference_.qDot.setZero();
        reference_.qTangent.setZero();
        reference_.centrePace = 0.0;
        reference_.qDirection.setZero();
        reference_.holding = true;
        reference_.plannedHold = false;
        break;
    }
}

} // namespace genu::trajectory
