#include "core/trajectory/motion_profile.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace genu::trajectory {

namespace {

// Poses closer than this join (m and rad): a chain of segments must be continuous.
constexpr double kContinuityTolerance = 1e-9;
// Samples per path when searching its peak rates; the safety factor covers a peak between samples.
constexpr int kRateSamples = 2048;
constexpr double kRateSafetyFactor = 1.001;

} // namespace

TimeLaw minimumJerk(double u) noexcept
{
    u = std::clamp(u, 0.0, 1.0);
    const double u2 = u * u;
    const double u3 = u2 * u;
    TimeLaw law;
    law.s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
    law.rate = 30.0 * u2 * (1.0 - 2.0 * u + u2);
    law.acceleration = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2);
    return law;
}

PathSegment PathSegment::hold(const Pose& pose)
{
    PathSegment p;
    p.shape_ = PathShape::Hold;
    p.from_ = pose;
    p.to_ = pose;
    return p;
}

PathSegment PathSegment::line(const Pose& from, const Pose& to)
{
    PathSegment p;
    p.shape_ = PathShape::Line;
    p.from_ = from;
    p.to_ = to;
    return p;
}

PathSegment PathSegment::ellipse(const EllipseArc& arc)
{
    PathSegment p;
    p.shape_ = PathShape::Ellipse;
    p.ellipse_ = arc;
    return p;
}

PathSegment PathSegment::kneeArc(const KneeArc& arc)
{
    PathSegment p;
    p.shape_ = PathShape::KneeArc;
    p.knee_ = arc;
    return p;
}

PathSegment PathSegment::sinusoid(const Sinusoid& motion, double duration)
{
    if (!(duration > 0.0) || !std::isfinite(duration)) {
        throw std::invalid_argument("sinusoid: the duration must be positive");
    }
    if (!(motion.envelopeRamp >= 0.0) || motion.envelopeRamp > 0.5 * duration) {
        throw std::invalid_argument("sinusoid: the envelope ramp must lie in [0, duration / 2]");
    }
    PathSegment p;
    p.shape_ = PathShape::Sinusoid;
    p.sinusoid_ = motion;
    p.duration_ = duration;
    return p;
}

PathPoint PathSegment::at(double s) const noexcept
{
    s = std::clamp(s, 0.0, 1.0);
    PathPoint point;
    switch (shape_) {
    case PathShape::Hold:
        point.pose = from_;
        break;
    case PathShape::Line:
        point.pose = from_ + s * (to_ - from_);
        point.tangent = to_ - from_;
        break;
    case PathShape::Ellipse: {
        const EllipseArc& e = ellipse_;
        const double span = e.angleEnd - e.angleStart;
        const double a = e.angleStart + s * span;
        const double c = std::cos(a), sn = std::sin(a);
        point.pose = Pose(e.centreX + e.semiAxisX * c, e.centreZ + e.semiAxisZ * sn,
            e.thetaCentre + e.thetaAmplitude * c, e.psiCentre + e.psiAmplitude * c);
        point.tangent = span *
            Pose(-e.semiAxisX * sn, e.semiAxisZ * c, -e.thetaAmplitude * sn, -e.psiAmplitude * sn);
        break;
    }
    case PathShape::KneeArc: {
        const KneeArc& k = knee_;
        const double dPhi = k.phiEnd - k.phiStart;
        const double dPsi = k.psiEnd - k.psiStart;
        const double dOffset = k.anteriorEnd - k.anteriorStart;
        const double phi = k.phiStart + s * dPhi;
        const double psi = k.psiStart + s * dPsi;
        const double offset = k.anteriorStart + s * dOffset;
        const double theta = k.theta0 + phi;
        const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(psi),
                     sp = std::sin(psi);
        // Anterior direction in the x-z plane and its derivative along s (theta' = phi').
        const double ax = ct * cp, az = -st * cp;
        const double axDot = -st * cp * dPhi - ct * sp * dPsi;
        const double azDot = -ct * cp * dPhi + st * sp * dPsi;
        point.pose = Pose(k.kneeX + k.shankLength * std::sin(phi) + offset * ax,
            k.kneeZ - k.shankLength * std::cos(phi) + offset * az, theta, psi);
        point.tangent = Pose(k.shankLength * std::cos(phi) * dPhi + dOffset * ax + offset * axDot,
            k.shankLength * std::sin(phi) * dPhi + dOffset * az + offset * azDot, dPhi, dPsi);
        break;
    }
    case PathShape::Sinusoid:
        point = sinusoidAt(s);
        break;
    }
    return point;
}

PathPoint PathSegment::sinusoidAt(double s) const noexcept
{
    const Sinusoid& m = sinusoid_;
    const double t = s * duration_;
    // Envelope w(t) and dw/dt: minimum-jerk ramps at both ends.
    double w = 1.0, wDot = 0.0;
    if (m.envelopeRamp > 0.0) {
        if (t < m.envelopeRamp) {
            const TimeLaw law = minimumJerk(t / m.envelopeRamp);
            w = law.s;
            wDot = law.rate / m.envelopeRamp;
        } else if (t > duration_ - m.envelopeRamp) {
            const TimeLaw law = minimumJerk((duration_ - t) / m.envelopeRamp);
            w = law.s;
            wDot = -law.rate / m.envelopeRamp;
        }
    }
    PathPoint point;
    for (Eigen::Index i = 0; i < 4; ++i) {
        const double angle = m.angularFrequency(i) * t + m.phase(i);
        const double sn = std::sin(angle), c = std::cos(angle);
        point.pose(i) = m.centre(i) + w * m.amplitude(i) * sn;
        // dX/ds = duration dX/dt.
        point.tangent(i) = duration_ * m.amplitude(i) * (wDot * sn + w * m.angularFrequency(i) * c);
    }
    return point;
}

PathRates peakPathRates(const PathSegment& path)
{
    PathRates rates;
    for (int k = 0; k <= kRateSamples; ++k) {
        const PathPoint p = path.at(static_cast<double>(k) / kRateSamples);
        rates.linear = std::max(rates.linear, std::hypot(p.tangent(0), p.tangent(1)));
        rates.angular = std::max({rates.angular, std::abs(p.tangent(2)), std::abs(p.tangent(3))});
    }
    rates.linear *= kRateSafetyFactor;
    rates.angular *= kRateSafetyFactor;
    return rates;
}

double moveDuration(const PathSegment& path, const SpeedLimits& limits, double minimumDuration)
{
    if (!(limits.linear > 0.0) || !(limits.angular > 0.0)) {
        throw std::invalid_argument("speed limits must be positive");
    }
    const PathRates rates = peakPathRates(path);
    const double duration = kMinimumJerkPeakRate *
        std::max(rates.linear / limits.linear, rates.angular / limits.angular);
    return std::max(duration, minimumDuration);
}

ActuatorReference actuatorReference(
    const model::Geometry& geometry, const Pose& pose, const Pose& poseRate) noexcept
{
    ActuatorReference reference;
    reference.q = model::actuatorLengths(geometry, pose);
    reference.qDot = model::actuatorJacobian(geometry, pose) * poseRate;
    return reference;
}

void Trajectory::append(const PathSegment& path, TimeLawKind law, double duration, int stage,
    int repetition, bool holding)
{
    if (!segments_.empty()) {
        const Pose gap = path.startPose() - endPose();
        if (gap.cwiseAbs().maxCoeff() > kContinuityTolerance) {
            throw std::invalid_argument(
                "trajectory: a segment must start where the previous one ends");
        }
    }
    if (!path.startPose().allFinite() || !path.endPose().allFinite()) {
        throw std::invalid_argument("trajectory: a path has non-finite poses");
    }
    Segment segment{path, law, this->duration(), duration, stage, repetition, holding};
    segments_.push_back(segment);
}

void Trajectory::appendTrajectory(const Trajectory& other)
{
    for (const Segment& s : other.segments_) {
        append(s.path, s.law, s.duration, s.stage, s.repetition, s.holding);
    }
}

void Trajectory::appendMove(
    const PathSegment& path, const SpeedLimits& limits, int stage, int repetition)
{
    append(path, TimeLawKind::MinimumJerk, moveDuration(path, limits, kMinimumMoveDuration), stage,
        repetition, false);
}

void Trajectory::appendTimed(const PathSegment& path, double duration, int stage, int repetition)
{
    if (!(duration > 0.0) || !std::isfinite(duration)) {
        throw std::invalid_argument("trajectory: a timed segment needs a positive duration");
    }
    append(path, TimeLawKind::Linear, duration, stage, repetition, false);
}

void Trajectory::appendHold(double duration, int stage, int repetition)
{
    if (segments_.empty()) {
        throw std::invalid_argument(
            "trajectory: a hold needs a pose to hold (append a move first)");
    }
    if (!(duration >= 0.0) || !std::isfinite(duration)) {
        throw std::invalid_argument("trajectory: a hold needs a non-negative duration");
    }
    if (duration == 0.0) {
        return;
    }
    append(PathSegment::hold(endPose()), TimeLawKind::Constant, duration, stage, repetition, true);
}

double Trajectory::duration() const noexcept
{
    return segments_.empty() ? 0.0 : segments_.back().startTime + segments_.back().duration;
}

Pose Trajectory::startPose() const noexcept
{
    return segments_.empty() ? Pose::Zero() : segments_.front().path.startPose();
}

Pose Trajectory::endPose() const noexcept
{
    return segments_.empty() ? Pose::Zero() : segments_.back().path.endPose();
}

TrajectorySample Trajectory::sample(double t) const noexcept
{
    TrajectorySample out;
    if (segments_.empty()) {
        out.finished = true;
        return out;
    }
    const double total = duration();
    if (!(t < total)) {
        const Segment& last = segments_.back();
        out.pose = last.path.endPose();
        out.stage = last.stage;
        out.repetition = last.repetition;
        out.segment = static_cast<int>(segments_.size()) - 1;
        out.holding = true;
        out.finished = true;
        return out;
    }
    if (!(t > 0.0)) {
        t = 0.0;
    }
    // The last segment starting at or before t.
    const auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
        [](double time, const Segment& s) { return time < s.startTime; });
    const Segment& segment = *(it - 1);
    const double u = segment.duration > 0.0 ? (t - segment.startTime) / segment.duration : 1.0;
    double s = u;
    double rate = 1.0; // ds/du
    switch (segment.law) {
    case TimeLawKind::MinimumJerk: {
        const TimeLaw law = minimumJerk(u);
        s = law.s;
        rate = law.rate;
        break;
    }
    case TimeLawKind::Linear:
        break;
    case TimeLawKind::Constant:
        rate = 0.0;
        break;
    }
    const PathPoint point = segment.path.at(s);
    out.pose = point.pose;
    out.poseRate = segment.duration > 0.0 ? Pose(point.tangent * (rate / segment.duration))
                                          : Pose(Pose::Zero());
    out.stage = segment.stage;
    out.repetition = segment.repetition;
    out.segment = static_cast<int>(it - 1 - segments_.begin());
    out.holding = segment.holding;
    return out;
}

} // namespace genu::trajectory
