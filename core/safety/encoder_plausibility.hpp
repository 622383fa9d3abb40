#pragma once

// Encoder plausibility (SupervisorSettings, "Encoder plausibility"): a counter whose reading stands
// still while its drive's push beyond gravity keeps changing is frozen, and when another limit
// trips, a counter that has been still under a smaller push change, or while the other actuators
// drifted off their references, is the suspect cause. Four counters for four degrees of freedom:
// there is no redundancy to tell more. Real-time: no allocation, no throw.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

namespace genu::safety {

using model::ActuatorVector;

struct EncoderPlausibilitySettings {
    double frozenSeconds = 0.05;      // s a reading stands still before the push rule applies
    double suspectShare = 0.5;        // of the frozen limit, for the suspect rule
    double suspectStillSeconds = 0.2; // s still, for the held-still suspect rule
    double suspectMotion = 0.002;     // m another actuator moved off its reference meanwhile
};

class EncoderPlausibility {
public:
    // frozenForceLimit: per actuator, how much the push may change while the reading stands still
    // (N; encoderFrozenForce + 2 Fc).
    EncoderPlausibility(
        const EncoderPlausibilitySettings& settings, const ActuatorVector& frozenForceLimit);

    // Starts again from the next tick: after a re-plan or a latch the push legitimately steps.
    void restart() noexcept { tracked_ = false; }
    // One tick: the measured q, the push tau - G, the reference q and the tick's period. The frozen
    // actuator, with how much its push changed (value) against its limit; -1 when none.
    [[nodiscard]] int frozen(const ActuatorVector& q, const ActuatorVector& push,
        const ActuatorVector& qRef, double dt, double& value, double& limit) noexcept;
    // The actuator whose counter is suspect (value against limit, N or m); -1 when none.
    [[nodiscard]] int suspect(double& value, double& limit) const noexcept;
    // Of suspect's rules, the one for a robot held still: the actuator whose counter has stood
    // still for suspectStillSeconds while another moved more than suspectMotion off its reference
    // (value against limit, m); -1 when none.
    [[nodiscard]] int drifted(double& value, double& limit) const noexcept;

    // How long actuator i's reading has not changed (s).
    double stillSeconds(int i) const noexcept { return still_(i); }

private:
    EncoderPlausibilitySettings settings_;
    ActuatorVector frozenForceLimit_;
    // Per actuator: the reading last seen to change, the push then, how long since (s).
    bool tracked_ = false;
    ActuatorVector q_ = ActuatorVector::Zero();
    ActuatorVector push_ = ActuatorVector::Zero();
    ActuatorVector still_ = ActuatorVector::Zero();
    ActuatorVector pushChange_ = ActuatorVector::Zero(); // the largest |push - push then| since (N)
    // Column i: every q - q_ref when i's reading last changed (m).
    Eigen::Matrix4d snapshot_ = Eigen::Matrix4d::Zero();
    ActuatorVector error_ = ActuatorVector::Zero();     // this tick's q - q_ref (m)
    ActuatorVector lastError_ = ActuatorVector::Zero(); // the previous tick's
};

} // namespace genu::safety
