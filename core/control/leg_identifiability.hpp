#pragma once

// Which of the leg's four platform parameters (leg_parameters.hpp) a planned path identifies,
// checked before the session as part of its validation (docs/leg-mass.md). The path is sampled and
// each sample gives the four rows of K_P(q) (the platform's columns of K_G) of the actuators that
// move out of the friction zone there (the rows the estimator will learn from; the others teach
// nothing). The stacked matrix, each moment column scaled by a typical lever (so a 10 cm shift of
// the centre of mass weighs like the mass), says what the motion excites:
//   - the mass needs rows that weigh it: without motion out of the friction zone nothing does, and
//     when only actuators that carry little of the leg move, a newton of friction or model error
//     moves the estimate by more than massSensitivityMax kilograms;
//   - the moments left out stay at the prior (a centre of mass where the leg model puts it), so
//     the motion must not need them to weigh the leg: a leg whose centre of mass is up to
//     centreOfMassSpread away from the prior's, along a moment left out, may move the mass by at
//     most leakageMax of itself;
//   - a first moment joins when its scaled column carries at least minimumShare of the mass
//     column's norm (below that its force is too small to matter) and the stack with it keeps its
//     condition number below conditionMax (above that it is collinear with what is there: a path at
//     one tilt theta moves mx and mz together, and only their combination is seen).
// Greedy: at each round the moment that keeps the condition number lowest.
// Offline: allocates.

#include "core/control/leg_parameters.hpp"
#include "core/model/robot_description.hpp"
#include "core/trajectory/motion_profile.hpp"

#include <string>

namespace genu::control {

struct LegIdentifiabilityOptions {
    double samplePeriod = 0.05;       // s
    double until = 1e300;             // s: only the path up to this time (the weighing phase)
    double frictionZoneSpeed = 0.003; // m/s, as the controller's (ControlSettings)
    double lever = 0.1;               // m: a first moment of 1 kg x lever weighs like 1 kg
    double conditionMax = 50.0;
    double minimumShare = 0.05;
    // kg per N: beyond this the motion weighs the leg too weakly
    // (LegIdentifiability::massSensitivity).
    double massSensitivityMax = 1.0;
    double centreOfMassSpread = 0.15; // m
    double leakageMax = 0.02;         // of the mass
};

struct LegIdentifiability {
    bool massIdentified = false; // false: the path cannot weigh the leg
    LegParameterSet parameters;  // what to estimate (the mass at least, even when not identified)
    double condition = 0.0;      // of the scaled stack of the chosen parameters
    int rows = 0;                // rows out of the friction zone
    // kg per N: how far the estimated mass moves when every moving actuator's force is off by 1 N
    // in the worst direction (a friction or robot-model error the motion does not average out).
    double massSensitivity = 0.0;
    // The share of the mass a moment left out can move (at centreOfMassSpread): the largest of
    // them.
    double leakage = 0.0;
    std::string reason; // why the mass is not identified, or which moments were left out and why
};

LegIdentifiability legIdentifiability(const model::RobotDescription& robot,
    const trajectory::Trajectory& path, const LegIdentifiabilityOptions& options = {});

} // namespace genu::control
