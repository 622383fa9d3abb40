#pragma once

// The product's own identification trajectories: generated versions of the nine knee-rehabilitation
// shapes of the lab's TRR1-9 for configuration CF1 (robot-model.md "Trajectories"; the paper's
// section 2.6 stacks its data over these). The lab's files stay outside the product; these paths
// have the same kind of motion, in the same region of CF1's workspace, at the clinical speeds.
// Each path is a chain of segments between rest points, run forth and back several times; along a
// segment the path parameter follows s(t) = (1 - cos(pi t / T)) / 2, so that the platform starts
// and stops at rest and its peak speed is the nominal speed. Offline code: allocates.

#include "core/model/coordinates.hpp"

#include <string>
#include <vector>

namespace genu::identification {

struct IdentificationTrajectoryOptions {
    double samplePeriod = 0.01;        // s (the controller's 100 Hz)
    double linearSpeed = 0.010;        // m/s, peak translational speed of P
    double angularSpeed = 0.034906585; // rad/s (2 deg/s), peak rate of theta and of psi
    int repetitions = 3;               // forth-and-back runs of each path
};

struct IdentificationTrajectory {
    std::string name;               // "TRR1" .. "TRR9"
    std::string motion;             // what moves, e.g. "x translation"
    std::vector<model::Pose> poses; // X = (x_m, z_m, theta, psi), one per sample period, from t = 0
};

// The nine trajectories, TRR1 .. TRR9 in that order:
//   TRR1 x translation (z 0.70 m);  TRR2 x with theta linear in x (-8 .. 20 deg);
//   TRR3 z translation at x 0.11 m, theta 18 deg;  TRR4 z translation at psi -20 deg;
//   TRR5 psi (tibial rotation, -25 .. 5 deg);  TRR6, TRR7 flexion-like arcs in x-z at theta 15 and
//   20 deg;  TRR8 an arc in x-z with theta and psi linear in x;  TRR9 psi at x 0.15 m, theta 20
//   deg.
// Throws std::invalid_argument for a non-positive period, speed or repetition count.
std::vector<IdentificationTrajectory> identificationTrajectories(
    const IdentificationTrajectoryOptions& options = {});

} // namespace genu::identification
