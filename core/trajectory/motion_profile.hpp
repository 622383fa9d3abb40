#pragma once

// Smooth, velocity-limited motion profiles for the exercise protocols (clinical.md, "Exercise
// protocols"; robot-model.md, "Clinical tests" and the knee arc). A Trajectory is a chain of
// segments, each a geometric path X(s), s in [0, 1], run with a time law s(t): minimum jerk for
// moves (rest to rest, zero acceleration at both ends, so the reference never jumps in position,
// speed or acceleration), constant for holds, linear for time-driven motions (the paper's
// sinusoids, section 4.1). A move's duration is the shortest one whose peak speeds respect the
// segment's SpeedLimits. The reference is sampled on demand: sample(t) is what the worker calls
// every tick.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <cstdint>
#include <vector>

namespace genu::trajectory {

using model::ActuatorVector;
using model::Pose;

inline constexpr double kDegree = 0.017453292519943295; // rad per degree

// Peak speeds a move may reach: of the point P = (x_m, 0, z_m) and of each of theta and psi.
struct SpeedLimits {
    double linear = 0.020;          // m/s (clinical default 20 mm/s)
    double angular = 2.0 * kDegree; // rad/s (clinical default 2 deg/s)
};

// Minimum-jerk time law s(u) = 10u^3 - 15u^4 + 6u^5, u in [0, 1]; rate = ds/du, acceleration =
// d2s/du2.
struct TimeLaw {
    double s = 0.0;
    double rate = 0.0;
    double acceleration = 0.0;
};
// u is clamped to [0, 1].
TimeLaw minimumJerk(double u) noexcept;
// The largest ds/du of minimumJerk (at u = 1/2): a move of duration T has peak speed 1.875 |dX/ds|
// / T.
inline constexpr double kMinimumJerkPeakRate = 1.875;

// A point of a path: X(s) and dX/ds.
struct PathPoint {
    Pose pose = Pose::Zero();
    Pose tangent = Pose::Zero();
};

// Part of an ellipse in the x-z plane with theta and psi following x:
//   x = cx + ax cos a,  z = cz + az sin a,  theta = thetaCentre + thetaAmplitude cos a,
//   psi = psiCentre + psiAmplitude cos a,   a from angleStart to angleEnd.
// (angleStart = pi, angleEnd = 2 pi is the lower half, left to right: the foot's path in a knee
// flexion-extension combined with hip flexion, the paper's Table 1.)
struct EllipseArc {
    double centreX = 0.0, centreZ = 0.0;            // m
    double semiAxisX = 0.0, semiAxisZ = 0.0;        // m
    double angleStart = 0.0, angleEnd = 0.0;        // rad
    double thetaCentre = 0.0, thetaAmplitude = 0.0; // rad
    double psiCentre = 0.0, psiAmplitude = 0.0;     // rad
};

// The knee arc of robot-model.md: P = K + L (sin phi, 0, -cos phi) + d a_xz, theta = theta0 + phi,
// with phi, psi and the anterior offset d linear along the path. a = R x_M is the anterior
// direction of the tibia; P stays in the plane y = 0, so the offset uses its x-z part (cos theta
// cos psi, -sin theta cos psi).
struct KneeArc {
    double kneeX = 0.0, kneeZ = 0.0;               // K (m)
    double shankLength = 0.55;                     // L (m)
    double theta0 = 0.0;                           // theta at phi = 0 (rad)
    double phiStart = 0.0, phiEnd = 0.0;           // knee flexion along the arc (rad)
    double psiStart = 0.0, psiEnd = 0.0;           // rad
    double anteriorStart = 0.0, anteriorEnd = 0.0; // d (m)
};

// X(t) = centre + w(t) amplitude .* sin(angularFrequency t + phase) over the segment's duration,
// with w a minimum-jerk envelope rising over envelopeRamp at the start and falling over it at the
// end, so that the motion starts and ends at rest at the centre.
struct Sinusoid {
    Pose centre = Pose::Zero();
    Pose amplitude = Pose::Zero();        // m, m, rad, rad
    Pose angularFrequency = Pose::Zero(); // rad/s
    Pose phase = Pose::Zero();            // rad
    double envelopeRamp = 0.0;            // s
};

enum class PathShape : std::uint8_t { Hold, Line, Ellipse, KneeArc, Sinusoid };

// One geometric path, s in [0, 1]. A sinusoid is time-driven: its s is t / duration.
class PathSegment {
public:
    static PathSegment hold(const Pose& pose);
    static PathSegment line(const Pose& from, const Pose& to);
    static PathSegment ellipse(const EllipseArc& arc);
    static PathSegment kneeArc(const KneeArc& arc);
    // Throws std::invalid_argument for a non-positive duration or a ramp longer than half of it.
    static PathSegment sinusoid(const Sinusoid& motion, double duration);

    // Thread: real-time (no alloc, no lock, no throw).
    PathPoint at(double s) const noexcept;

    PathShape shape() const noexcept { return shape_; }
    Pose startPose() const noexcept { return at(0.0).pose; }
    Pose endPose() const noexcept { return at(1.0).pose; }

private:
    PathSegment() = default;
    PathPoint sinusoidAt(double s) const noexcept;

    PathShape shape_ = PathShape::Hold;
    Pose from_ = Pose::Zero();
    Pose to_ = Pose::Zero();
    EllipseArc ellipse_;
    KneeArc knee_;
    Sinusoid sinusoid_;
    double duration_ = 0.0; // s, sinusoids only
};

// Peak |dP/ds| (m) and peak |dtheta/ds|, |dpsi/ds| (rad) of a path, from dense sampling.
struct PathRates {
    double linear = 0.0;
    double angular = 0.0;
};
PathRates peakPathRates(const PathSegment& path);

// The shortest minimum-jerk duration (s) of a move along path whose peak speeds respect limits, at
// least minimumDuration. Throws std::invalid_argument for non-positive limits.
double moveDuration(const PathSegment& path, const SpeedLimits& limits, double minimumDuration);

enum class TimeLawKind : std::uint8_t { MinimumJerk, Linear, Constant };

struct Segment {
    PathSegment path;
    TimeLawKind law = TimeLawKind::Constant;
    double startTime = 0.0; // s
    double duration = 0.0;  // s
    int stage = 0;
    int repetition = 0;
    bool holding = false; // a hold (flagged kFlagHold in the Sample)
};

// The reference at one instant.
struct TrajectorySample {
    Pose pose = Pose::Zero();     // X_ref (m, m, rad, rad)
    Pose poseRate = Pose::Zero(); // X_ref_dot (m/s, m/s, rad/s, rad/s)
    int stage = 0;
    int repetition = 0;
    int segment = 0;
    bool holding = false;
    bool finished = false; // t is at or past the end: the end pose, at rest
};

// q_ref = IK(X_ref), q_ref_dot = J(X_ref) X_ref_dot (m, m/s).
struct ActuatorReference {
    ActuatorVector q = ActuatorVector::Zero();
    ActuatorVector qDot = ActuatorVector::Zero();
};

// Thread: real-time (no alloc, no lock, no throw).
ActuatorReference actuatorReference(
    const model::Geometry& geometry, const Pose& pose, const Pose& poseRate) noexcept;

class Trajectory {
public:
    // Minimum length of a move (s): a tiny move still starts and ends gently.
    static constexpr double kMinimumMoveDuration = 0.5;

    Trajectory() = default;

    // Appends a minimum-jerk move along path, as fast as limits allow. The first segment sets the
    // start pose; every later path must start where the trajectory ends (to 1e-9). Throws
    // std::invalid_argument otherwise.
    void appendMove(const PathSegment& path, const SpeedLimits& limits, int stage, int repetition);
    // Appends a time-driven path (a sinusoid) of the given duration.
    void appendTimed(const PathSegment& path, double duration, int stage, int repetition);
    // Appends a hold at the end pose. Throws std::invalid_argument for an empty trajectory or a
    // negative duration; a zero duration appends nothing.
    void appendHold(double duration, int stage, int repetition);
    // Appends every segment of other, in order (its stages and repetitions kept); other must start
    // where this one ends. Throws std::invalid_argument otherwise.
    void appendTrajectory(const Trajectory& other);

    double duration() const noexcept;
    bool empty() const noexcept { return segments_.empty(); }
    const std::vector<Segment>& segments() const noexcept { return segments_; }
    Pose startPose() const noexcept;
    Pose endPose() const noexcept;

    // The reference at t (s from the start); before 0 the start pose, after the end the end pose,
    // both at rest. Binary search over the segments: O(log n), allocation-free.
    // Thread: real-time (no alloc, no lock, no throw).
    TrajectorySample sample(double t) const noexcept;

private:
    void append(const PathSegment& path, TimeLawKind law, double duration, int stage,
        int repetition, bool holding);

    std::vector<Segment> segments_;
};

} // namespace genu::trajectory
