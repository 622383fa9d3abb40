#pragma once

// The patient's leg as the controller sees it: a mass resting on the platform (foot in the boot,
// shank, part of the thigh), and how the first estimated parameter Phi_1 of the reduced model
// (control/reduced_model.hpp, the paper's eq. 21) maps to that mass (leg_mass_scale.hpp). A mass m
// fixed to the platform at c (in M) adds m to the platform's mass and m c to its first moments
// (Phi_G of eq. 12), so Phi_1 = sum(coefficient * Phi_G[term]) is affine in m.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

namespace genu::clinical {

struct LegModel {
    // Where the leg's load acts in the platform frame M (m): above the boot's centre of mass, the
    // same point the path validation loads (trajectory::ValidationOptions).
    Eigen::Vector3d centreOfMass = Eigen::Vector3d(0.12, 0.0, 0.10);
    // Share of the body mass that rests on the platform: shank and foot (Winter, Biomechanics and
    // Motor Control of Human Movement, table 4.1: 0.0465 + 0.0145).
    double bodyMassFraction = 0.061;
    // Radius of gyration of the leg about its centre of mass (m): a 0.4 m cylinder of 0.05 m
    // radius.
    double radiusOfGyration = 0.12;
};

// The expected leg mass (kg) of a patient of bodyMassKg. Throws std::invalid_argument for a
// non-positive or non-finite body mass.
double expectedLegMass(const LegModel& leg, double bodyMassKg);

// The leg as a rigid body in M, for the digital twin.
model::InertialBody legBody(const LegModel& leg, double legMassKg);

// Phi_1 of the empty platform and its change per kg at the leg's centre of mass. Phi_1 takes the
// description's identified value when it has one (then only the slope comes from the terms).
// Throws std::invalid_argument when the description has no relevant parameter or the slope is zero
// (Phi_1 does not see a mass at that point, so no leg mass can be read from it).
LegMassScale legMassScale(const model::RobotDescription& robot, const LegModel& leg = {});

} // namespace genu::clinical
