#include "core/trajectory/path_guidance.hpp"

#include <algorithm>
#include <cmath>

namespace genu::trajectory {

namespace {

// The fastest the path time may run (times its planned pace), where the path slows to rest.
constexpr double kMaximumRate = 20.0;
// Below this rate, going to rest, the reference is at rest.
constexpr double kRestRate = 1e-3;

bool positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }

} // namespace

bool validGuidanceSettings(const GuidanceSettings& s) noexcept
{
    return std::isfinite(s.guidance) && s.guidance >= 0.0 && s.guidance <= 1.0 &&
        positive(s.rampPerSecond) && positive(s.followSeconds) && positive(s.massSeconds) &&
        std::isfinite(s.speedLimit) && s.speedLimit >= 1.0 && positive(s.turningSpeed) &&
        positive(s.assistLead) && positive(s.corridorHalfWidth);
}

PathGuidance::PathGuidance(const GuidanceSettings& settings) noexcept : settings_(settings)
{
    restart();
}

void PathGuidance::setPathPeakSpeed(double speed) noexcept
{
    peakSpeed_ = std::isfinite(speed) ? std::max(speed, 0.0) : 0.0;
}

void PathGuidance::restart() noexcept
{
    target_ = settings_.enabled ? std::clamp(settings_.guidance, 0.0, 1.0) : 1.0;
    inForce_ = 1.0;
    direction_.setZero();
    pace_ = settings_.turningSpeed;
    hasDirection_ = false;
    plannedHold_ = false;
}

bool PathGuidance::setGuidance(double guidance) noexcept
{
    if (!settings_.enabled || !std::isfinite(guidance)) {
        return false;
    }
    target_ = std::clamp(guidance, 0.0, 1.0);
    return true;
}

void PathGuidance::advance(const Reference& reference, bool engaged, double dt) noexcept
{
    const double goal = engaged ? target_ : 1.0;
    const double step = settings_.rampPerSecond * std::max(dt, 0.0);
    inForce_ = goal > inForce_ ? std::min(goal, inForce_ + step) : std::max(goal, inForce_ - step);
    if (reference.qDirection.squaredNorm() > 0.5) {
        direction_ = reference.qDirection;
        hasDirection_ = true;
    }
    pace_ = std::max(reference.qTangent.norm(), settings_.turningSpeed);
    fastest_ = reference.qTangent.cwiseAbs().maxCoeff();
    plannedHold_ = reference.plannedHold;
}

double PathGuidance::rate(const Reference& reference, const ActuatorVector& q,
    const ActuatorVector& qDot, double currentRate, double dt) const noexcept
{
    const double g = inForce_;
    double target = 1.0;
    if (hasDirection_ && !plannedHold_ && g < 1.0) {
        const double ahead = (q - reference.q).dot(direction_); // m, < 0: behind the reference
        const double follow = (qDot.dot(direction_) + ahead / settings_.followSeconds) / pace_;
        // The assist's pace, fading out between half the assist's lead and all of it behind.
        const double lead = settings_.assistLead / (1.0 - g);
        double floor = g * std::clamp(2.0 - 2.0 * (-ahead) / lead, 0.0, 1.0);
        // Where the path slows to rest (a stroke's end, its start), the protocol's time while the
        // patient is there: the patient's lead shrinks with the path's pace, and a reference that
        // only followed would creep towards the end of a stroke without reaching it.
        if (fastest_ < settings_.turningSpeed && -ahead < settings_.assistLead) {
            floor = 1.0;
        }
        // The speed limit as a rate (the player caps the speed itself): at least the planned
        // pace, and finite where the path slows to rest.
        const double limit =
            std::clamp(speedLimit() / std::max(fastest_, 1e-12), 1.0, kMaximumRate);
        target = std::clamp(follow, floor, g + (1.0 - g) * limit);
    }
    if (!std::isfinite(target)) {
        target = g;
    }
    const double lag = std::max(dt, 0.0) / (settings_.massSeconds + std::max(dt, 0.0));
    const double rate = currentRate + (target - currentRate) * lag;
    // Come to rest rather than creep towards it.
    return target == 0.0 && rate < kRestRate ? 0.0 : std::max(0.0, rate);
}

ActuatorVector PathGuidance::along(const ActuatorVector& e) const noexcept
{
    return hasDirection_ ? ActuatorVector(e.dot(direction_) * direction_)
                         : ActuatorVector(ActuatorVector::Zero());
}

double PathGuidance::across(const ActuatorVector& e) const noexcept
{
    return (e - along(e)).norm();
}

ActuatorVector PathGuidance::shaped(const ActuatorVector& e) const noexcept
{
    if (!hasDirection_) {
        return e;
    }
    const double ahead = e.dot(direction_);
    const ActuatorVector a = ahead * direction_;
    return (ahead >= 0.0 ? 1.0 : inForce_) * a + inForce_ * (e - a);
}

} // namespace genu::trajectory
