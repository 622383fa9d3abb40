#pragma once

// Plays a Trajectory on the worker's ticks with a time scale: the path time advances at rate r
// times real time, r = 1 as planned. Stops and pauses ramp r down to 0 (minimum jerk in r), so the
// robot decelerates along the path itself rather than leaving it; resumes ramp r back up. Besides
// the path the player can run a transfer (a minimum-jerk line from a measured pose back to the
// path's pose at the current path time, after which the path ramps up from rest) and a fixed hold.
// Every mode starts from the reference it replaces or from the measured pose, so the reference
// never jumps (architecture.md, "Safety semantics": no jump to a stale reference).

#include "core/model/robot_description.hpp"
#include "core/trajectory/motion_profile.hpp"

#include <cstdint>

namespace genu::trajectory {

// What the controller tracks this tick.
struct Reference {
    Pose pose = Pose::Zero();                     // X_ref
    Pose poseRate = Pose::Zero();                 // X_ref_dot
    ActuatorVector q = ActuatorVector::Zero();    // q_ref = IK(X_ref) (m)
    ActuatorVector qDot = ActuatorVector::Zero(); // q_ref_dot = J X_ref_dot (m/s)
    // dq_ref / d(path time) at the path's planned pace, whatever the rate (m/s): the direction the
    // path goes on, and how fast (zero in a hold, a transfer or at the path's end).
    ActuatorVector qTangent = ActuatorVector::Zero();
    // The unit direction in actuator space the path goes on from here: qTangent's, or where the
    // path is at rest (its start, a turning point, a planned hold) the chord to the first point
    // ahead (in steps of kDirectionLookAhead, up to 10 s) where it has moved; zero in a fixed
    // hold, a transfer, or at the path's end.
    ActuatorVector qDirection = ActuatorVector::Zero();
    // |d(x, z)_ref / d(path time)| at the path's planned pace (m/s): how fast the platform's centre
    // moves per unit of rate (zero where qTangent is).
    double centrePace = 0.0;
    int stage = 0;
    int repetition = 0;
    bool holding =
        false; // at rest on purpose (a planned hold, a paused or stopped path, a fixed hold)
    bool plannedHold = false; // a hold the protocol plans (the path's own, whatever the rate)
};

enum class PlayerMode : std::uint8_t { Path, Transfer, Hold };

// s of path time: how far ahead Reference::qDirection looks where the path is at rest.
inline constexpr double kDirectionLookAhead = 0.25;

class TrajectoryPlayer {
public:
    explicit TrajectoryPlayer(const model::Geometry& geometry) : geometry_(geometry) { }

    // The trajectory outlives the player (or the next load). Path time 0, rate 0: at its start, at
    // rest.
    void load(const Trajectory& trajectory) noexcept;

    // Thread: real-time (no alloc, no lock, no throw) for everything below.
    // Path time back to 0 at rate 0.
    void restart() noexcept;
    // Ramps the rate from its current value to target (>= 0) over duration (s); 0 = at once.
    void rampRate(double target, double duration) noexcept;
    // A minimum-jerk line from `from` to the path's pose at the current path time, no faster than
    // limits and no shorter than minimumDuration (s); the line's own time runs at the player's
    // rate. When it arrives, the path continues from rest, its rate ramping to 1 over
    // resumeDuration when resume is true (otherwise it stays at rest).
    void transferFrom(const Pose& from, const SpeedLimits& limits, double minimumDuration,
        double resumeDuration, bool resume) noexcept;
    // The rate at once (a guided path, where the patient's lead sets it each tick:
    // path_guidance.hpp), lowered where it would move an actuator faster than speedCap (m/s, > 0)
    // or speed the fastest one up by more than accelerationCap (m/s^2, > 0), or move the
    // platform's centre faster than centreSpeedCap (m/s, > 0; 0: no such cap), until the next
    // ramp, transfer or hold; ends any ramp. Only on the path.
    void setRate(
        double rate, double speedCap, double accelerationCap, double centreSpeedCap = 0.0) noexcept;
    // Holds this pose and these actuator lengths (they may differ from IK(pose) when the pose is
    // unknown); the path time stays where it is.
    void hold(const Pose& pose, const ActuatorVector& q) noexcept;

    // Advances by dt (s) and returns the reference.
    const Reference& step(double dt) noexcept;
    const Reference& reference() const noexcept { return reference_; }

    PlayerMode mode() const noexcept { return mode_; }
    double pathTime() const noexcept { return pathTime_; }
    double rate() const noexcept { return rate_; }
    // The rate has reached its target and that target is 0.
    bool atRest() const noexcept { return rampDone() && rateTarget_ == 0.0; }
    bool rampDone() const noexcept { return rampElapsed_ >= rampDuration_; }
    // The path time reached the end of the trajectory.
    bool finished() const noexcept;
    bool loaded() const noexcept { return trajectory_ != nullptr; }

private:
    void evaluate() noexcept;
    double advanceRate(double dt) noexcept; // returns the time advance scaled by the rate

    model::Geometry geometry_;
    const Trajectory* trajectory_ = nullptr;
    PlayerMode mode_ = PlayerMode::Hold;
    Reference reference_;

    double pathTime_ = 0.0; // s
    double rate_ = 0.0;
    double rateStart_ = 0.0;
    double rateTarget_ = 0.0;
    double rampElapsed_ = 0.0;
    double rampDuration_ = 0.0;
    double speedCap_ = 0.0;        // m/s, 0: none (setRate)
    double centreSpeedCap_ = 0.0;  // m/s, 0: none (setRate)
    double accelerationCap_ = 0.0; // m/s^2
    double lastSpeed_ = 0.0;       // m/s, the fastest actuator's in the last evaluation
    double lastStep_ = 0.0;        // s, the last step's dt

    Pose transferFrom_ = Pose::Zero();
    Pose transferTo_ = Pose::Zero();
    double transferTime_ = 0.0;     // s, the line's own time
    double transferDuration_ = 0.0; // s
    double resumeDuration_ = 0.0;
    bool resumeAfterTransfer_ = false;

    Pose holdPose_ = Pose::Zero();
    ActuatorVector holdQ_ = ActuatorVector::Zero();
};

} // namespace genu::trajectory
