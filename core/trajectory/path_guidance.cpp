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

double towards(double value, double goal, double step) noexcept
{
    return goal > value ? std::min(goal, value + step) : std::max(goal, value - step);
}

} // namespace

bool validGuidanceSettings(const GuidanceSettings& s) noexcept
{
    return std::isfinite(s.guidance) && s.guidance >= 0.0 && s.guidance <= 1.0 &&
        positive(s.rampPerSecond) && positive(s.followSeconds) && positive(s.massSeconds) &&
        std::isfinite(s.speedLimit) && s.speedLimit >= 1.0 && positive(s.turningSpeed) &&
        positive(s.assistLead) && positive(s.accelerationLimit) && positive(s.corridorHalfWidth) &&
        std::isfinite(s.isokineticSpeed) && s.isokineticSpeed >= 0.0 &&
        std::isfinite(s.isokineticStiffness) && s.isokineticStiffness >= 1.0 &&
        std::isfinite(s.resistanceN) && s.resistanceN >= 0.0 && positive(s.maxTrail) &&
        positive(s.trailRatePerSecond);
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
    alongShare_ = 1.0;
    direction_.setZero();
    pace_ = settings_.turningSpeed;
    hasDirection_ = false;
    plannedHold_ = false;
    trail_ = 0.0;
    alongForcePerMetre_ = 0.0;
}

bool PathGuidance::setGuidance(double guidance) noexcept
{
    if (!settings_.enabled || !std::isfinite(guidance)) {
        return false;
    }
    target_ = std::clamp(guidance, 0.0, 1.0);
    return true;
}

void PathGuidance::advance(
    const Reference& reference, const ActuatorVector& q, bool engaged, double dt) noexcept
{
    const double period = std::max(dt, 0.0);
    inForce_ = towards(inForce_, engaged ? target_ : 1.0, settings_.rampPerSecond * period);
    if (reference.qDirection.squaredNorm() > 0.5) {
        direction_ = reference.qDirection;
        hasDirection_ = true;
    }
    pace_ = std::max(reference.qTangent.norm(), settings_.turningSpeed);
    fastest_ = reference.qTangent.cwiseAbs().maxCoeff();
    centrePace_ = std::isfinite(reference.centrePace) ? reference.centrePace : 0.0;
    plannedHold_ = reference.plannedHold;
    const double share = ahead(q - reference.q) < 0.0 ? inForce_ : 1.0;
    alongShare_ =
        std::clamp(towards(alongShare_, share, kAlongChangePerSecond * period), inForce_, 1.0);
    // The PD's force along the path at the centre per metre of lead: f = K (a u), F_path = f .
    // share with share = J X_dot / |(x_dot, z_dot)| = qTangent / centrePace.
    if (centrePace_ > settings_.turningSpeed) {
        alongForcePerMetre_ =
            stiffness_.cwiseProduct(direction_).dot(reference.qTangent / centrePace_);
    }
    double trail = 0.0;
    if (resisted() && hasDirection_ && alongForcePerMetre_ > 0.0) {
        trail = std::min(settings_.resistanceN / alongForcePerMetre_, settings_.maxTrail) *
            (1.0 - inForce_);
    }
    trail_ = towards(trail_, trail, settings_.trailRatePerSecond * period);
}

double PathGuidance::rate(const Reference& reference, const ActuatorVector& q,
    const ActuatorVector& qDot, double currentRate, double dt) const noexcept
{
    const double g = inForce_;
    double target = 1.0;
    if (hasDirection_ && g < 1.0) {
        const double lead = ahead(q - reference.q);
        // Resisted, the reference runs trail_ behind the leg: the PD pushes back with the force.
        const double follow =
            (qDot.dot(direction_) + (lead - trail_) / settings_.followSeconds) / pace_;
        // The assist's pace, fading out between half the assist's lead and all of it behind.
        const double waitBehind = settings_.assistLead / (1.0 - g);
        double floor = g * std::clamp(2.0 + 2.0 * lead / waitBehind, 0.0, 1.0);
        // Where the path slows to rest (a stroke's end, its start), the protocol's time while the
        // patient is there: the patient's lead shrinks with the path's pace, and a reference that
        // only followed would creep towards the end of a stroke without reaching it.
        // In a planned hold, the protocol's time too, unless the patient leaves it early along
        // the path's way on.
        if (plannedHold_ || (fastest_ < settings_.turningSpeed && -lead < settings_.assistLead)) {
            floor = 1.0;
        }
        // The speed limit as a rate (the player caps the speed itself): at least the planned
        // pace, and finite where the path slows to rest.
        const double limit =
            std::clamp(speedLimit() / std::max(fastest_, 1e-12), 1.0, kMaximumRate);
        const double ceiling = std::min(g + (1.0 - g) * limit, isokineticRate());
        target = std::clamp(follow, std::min(floor, ceiling), ceiling);
    }
    if (!std::isfinite(target)) {
        target = g;
    }
    const double period = std::max(dt, 0.0);
    const double rate =
        currentRate + (target - currentRate) * period / (settings_.massSeconds + period);
    // Come to rest rather than creep towards it. (The player holds the isokinetic speed itself,
    // where the path's sample is: out of a turn it speeds up within a tick.)
    return target == 0.0 && rate < kRestRate ? 0.0 : std::max(0.0, rate);
}

double PathGuidance::isokineticRate() const noexcept
{
    if (!isokinetic() || !(centrePace_ * kMaximumRate > settings_.isokineticSpeed)) {
        return kMaximumRate;
    }
    return settings_.isokineticSpeed / centrePace_;
}

double PathGuidance::ahead(const ActuatorVector& e) const noexcept
{
    return hasDirection_ ? e.dot(direction_) : 0.0;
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
    const ActuatorVector a = along(e);
    if (!isokinetic()) {
        return alongShare_ * a + inForce_ * (e - a);
    }
    // Isokinetic, the leg is held as a dynamometer holds its arm: across the path (one degree of
    // freedom) and ahead of the set speed by isokineticStiffness times the PD, not by its lag: the
    // paper's gains are soft where the centre moves along x (a 50 N push at the centre ran the
    // leg at 140 mm/s across the corridor). The factor grows as the guidance in force leaves 1
    // (the weighing tracks as every exercise does), so the force never steps.
    // Behind, the whole PD too: a leg the patient does not press is held where it is on the path
    // (the reference waits for it), not left to drift back along it as a guided one at 0 % is.
    const double stiffer = 1.0 + (settings_.isokineticStiffness - 1.0) * (1.0 - inForce_);
    return stiffer * e;
}

} // namespace genu::trajectory
