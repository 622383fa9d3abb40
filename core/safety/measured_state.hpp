#pragma once

// What the robot's sensors say in one tick, as the safety supervisor and its monitors read it.

#include "core/model/coordinates.hpp"

namespace genu::safety {

using model::ActuatorVector;
using model::Pose;

struct MeasuredState {
    ActuatorVector q = ActuatorVector::Zero();    // m
    ActuatorVector qDot = ActuatorVector::Zero(); // m/s
    Pose pose = Pose::Zero();                     // forward kinematics of q
    bool poseValid = true;                        // false when forward kinematics failed
};

} // namespace genu::safety
