#pragma once

// Guidance from full to none (assist-as-needed; docs/active-exercises.md, "Guidance"). In a guided
// exercise the patient leads along the protocol's path and the therapist's guidance g (0..1) sets
// how much the robot does. The reference is a virtual mass the patient moves along the path: its
// path-time rate is the patient's own rate plus the patient's lead closed over followSeconds,
// reached through a lag of massSeconds, never backwards and never faster than the speed limit
// (speedLimit times the path's own peak actuator speed, wherever on the path: a patient may take
// the slow ends of a minimum-jerk stroke at the speed of its middle). What the PD's stiffness sees:
//   - along the path, a patient ahead of the reference pushes the virtual mass: the whole error,
//     which the follower keeps to the lag. A patient behind it is pulled by the robot's assist:
//     g of the error, the reference advancing at no less than g times the protocol's pace while
//     the patient is less than assistLead / (1 - g) behind it (beyond that it waits, so a weak
//     assist never stretches the leg to the tracking-error limit).
//   - across the path, g of the error: deviations are pulled back as firmly as the therapist
//     sets. The damping stays whole: the error rate reaches the PD unshaped.
//   - in the path's planned holds, and where the path slows to rest (slower than turningSpeed at
//     its pace: a stroke's end and start) with the patient there (less than assistLead behind),
//     at least the protocol's time: a patient who leaves a hold early along the path's way on is
//     followed, and one who waits rests for the hold's time.
// g = 1 is today's position tracking: the protocol's rate, the whole error. Before the guidance
// engages (while the leg is weighed, in transfers, pauses and stops) the guidance in force goes to
// 1; every change of it, the therapist's included, runs at most rampPerSecond, so the commanded
// force never steps. The corridor: the safety supervisor holds the leg when it is further than
// corridorHalfWidth across the path; along the path the tracking-error limit still holds (a
// patient faster than the speed limit, or pushing back against the assist, is held).
// Two modes on top (docs/active-exercises.md): isokinetic (the reference never moves the centre
// faster than isokineticSpeed, and the PD holds the leg stiffer) and resisted (the reference
// trails the leg so that the PD pushes back with resistanceN along the path).
//
// Directions are in actuator space: u is the path's Reference::qDirection (in a hold, the way the
// path goes on after it). The patient's lead along u is
// measured in path time at the path's pace there, taken no slower than turningSpeed.

#include "core/trajectory/trajectory_player.hpp"

namespace genu::trajectory {

struct GuidanceSettings {
    bool enabled = false;        // a guided exercise (otherwise g is 1 and nothing here acts)
    double guidance = 1.0;       // the therapist's g at the start, 0..1
    double rampPerSecond = 1.0;  // 1/s: g in force changes at most this fast
    double followSeconds = 0.05; // s: the reference closes the patient's lead over this time
    double massSeconds = 0.03;   // s: the virtual mass's lag on the rate
    double speedLimit = 1.5;     // the reference's fastest, times the path's peak actuator speed
    // m/s^2: the reference's speed (its fastest actuator's) grows at most this fast, a mass and
    // not a jump: the effort estimate's inertial force follows the reference's acceleration, and
    // the central drive carries some 550 kg (the player applies it, as the speed limit).
    double accelerationLimit = 0.1;
    double turningSpeed = 0.002; // m/s: the slowest pace the lead is measured at
    double assistLead = 0.002;   // m: how far behind at g = 0 the reference waits (grows with g)
    double corridorHalfWidth = 0.010; // m across the path
    // m/s of the platform's centre, > 0: an isokinetic exercise. The reference never moves the
    // centre faster: below it the robot follows the patient as at the guidance set, and a patient
    // who pushes for more is held at it by the stiffness along the path, times
    // isokineticStiffness where the leg is ahead (the effort at that speed is the measurement).
    double isokineticSpeed = 0.0;
    double isokineticStiffness = 4.0;
    // N at the platform's centre along the path, > 0: a resisted exercise. The reference trails
    // the leg by the lead at which the PD's stiffness along the path pushes back with this force
    // (at most maxTrail), as a weight does: the patient moves the leg against it, and a patient
    // who lets go is pulled back to the reference, never past it. It grows with 1 - g in force.
    double resistanceN = 0.0;
    double maxTrail = 0.005;           // m along the path (half the tracking-error limit)
    double trailRatePerSecond = 0.005; // m/s: the trail changes at most this fast
};

// Whether the settings are usable (finite, g and the shares in range, times > 0).
bool validGuidanceSettings(const GuidanceSettings& settings) noexcept;

class PathGuidance {
public:
    // 1/s: how fast the stiffness along the path changes between g and the whole.
    static constexpr double kAlongChangePerSecond = 5.0;

    explicit PathGuidance(const GuidanceSettings& settings = {}) noexcept;

    // The loaded path's peak actuator speed at its planned pace (m/s): the speed limit's scale.
    void setPathPeakSpeed(double speed) noexcept;
    // The PD's stiffness per actuator (N/m): the resistance's scale.
    void setStiffness(const ActuatorVector& kp) noexcept { stiffness_ = kp; }
    // The fastest any actuator may move on the guided path (m/s).
    double speedLimit() const noexcept { return settings_.speedLimit * peakSpeed_; }

    // Thread: real-time (no alloc, no lock, no throw) for everything below.
    // A new exercise: g in force 1, no direction yet, the therapist's g from the settings.
    void restart() noexcept;
    // The therapist's g (clamped to 0..1), reached at rampPerSecond. False (nothing changes) when
    // not finite or the exercise is not guided.
    bool setGuidance(double guidance) noexcept;
    // One tick: g in force moves towards the therapist's (engaged: the patient leads) or 1, the
    // direction of the path at `reference` is updated, and the stiffness along it moves towards
    // the whole (the leg at q ahead of the reference) or g (behind) at kAlongChangePerSecond: the
    // direction turns over at a stroke's end, and with it ahead and behind. After the step, before
    // the shaping.
    void advance(
        const Reference& reference, const ActuatorVector& q, bool engaged, double dt) noexcept;
    // The path-time rate for the next step from the measured q, q_dot against `reference` (the one
    // tracked now) and the player's rate now.
    [[nodiscard]] double rate(const Reference& reference, const ActuatorVector& q,
        const ActuatorVector& qDot, double currentRate, double dt) const noexcept;
    // What the PD's stiffness sees of the error e = q - q_ref (the header's rule).
    [[nodiscard]] ActuatorVector shaped(const ActuatorVector& e) const noexcept;
    // How far the leg is ahead along the path (m, < 0 behind), and the error's parts along the
    // path and across it (m; across is its Euclidean length).
    [[nodiscard]] double ahead(const ActuatorVector& e) const noexcept;
    [[nodiscard]] ActuatorVector along(const ActuatorVector& e) const noexcept;
    [[nodiscard]] double across(const ActuatorVector& e) const noexcept;

    const GuidanceSettings& settings() const noexcept { return settings_; }
    bool enabled() const noexcept { return settings_.enabled; }
    double guidance() const noexcept { return inForce_; } // g in force this tick
    double target() const noexcept { return target_; }    // the therapist's g
    bool hasDirection() const noexcept { return hasDirection_; }
    bool isokinetic() const noexcept
    {
        return settings_.enabled && settings_.isokineticSpeed > 0.0;
    }
    bool resisted() const noexcept { return settings_.enabled && settings_.resistanceN > 0.0; }
    // How far behind the leg the reference runs now (m along the path), and the force along the
    // path at the centre that makes at the PD's stiffness (N).
    double trail() const noexcept { return trail_; }
    double trailForce() const noexcept { return trail_ * alongForcePerMetre_; }
    // The rate that moves the platform's centre at the isokinetic speed here (kMaximumRate where
    // the path is at rest or the exercise is not isokinetic).
    double isokineticRate() const noexcept;

private:
    GuidanceSettings settings_;
    double target_ = 1.0;
    double inForce_ = 1.0;
    double alongShare_ = 1.0;                           // of the stiffness along the path, g..1
    ActuatorVector direction_ = ActuatorVector::Zero(); // u (unit)
    double pace_ = 0.0;       // |dq_ref/d(path time)| now, at least turningSpeed (m/s)
    double fastest_ = 0.0;    // its largest component now (m/s)
    double peakSpeed_ = 0.0;  // of the path (m/s)
    double centrePace_ = 0.0; // the reference's Reference::centrePace now (m/s)
    ActuatorVector stiffness_ = ActuatorVector::Zero();
    double trail_ = 0.0;              // m
    double alongForcePerMetre_ = 0.0; // N at the centre along the path per m of lead
    bool hasDirection_ = false;
    bool plannedHold_ = false;
};

} // namespace genu::trajectory
