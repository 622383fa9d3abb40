#pragma once

#include <Eigen/Core>

namespace genu::model {

// Platform pose X = (x_m, z_m, theta, psi) (m, m, rad, rad).
using Pose = Eigen::Vector4d;
// Actuated coordinates q_ind = (q13, q23, q33, q42) (m).
using ActuatorVector = Eigen::Vector4d;
// All 15 generalized coordinates, secondary first then actuated (the paper's eq. 1-2).
using Coordinates = Eigen::Matrix<double, 15, 1>;

inline constexpr int kCoordinateCount = 15;
inline constexpr int kSecondaryCount = 11;

// Index of each generalized coordinate in Coordinates (robot-model.md, "Frames and coordinates").
enum Coordinate : int {
    kQ11 = 0,
    kQ12,
    kQ21,
    kQ22,
    kQ31,
    kQ32,
    kQ41,
    kXm,
    kZm,
    kTheta,
    kPsi, // secondary q_s
    kQ13,
    kQ23,
    kQ33,
    kQ42 // actuated q_ind
};

} // namespace genu::model
