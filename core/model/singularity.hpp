#pragma once

// Type II singularity indices of the 3UPS+RPU robot (robot-model.md, "Type II singularity"):
// the determinant of J = dq_ind/dX and the six output-twist-screw (OTS) angles.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <Eigen/Core>

#include <array>

namespace genu::model {

// The OTS angle pairs, in this order: actuators (1,2), (1,3), (1,4), (2,3), (2,4), (3,4).
inline constexpr int kOtsPairCount = 6;
inline constexpr std::array<std::array<int, 2>, kOtsPairCount> kOtsPairs{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

struct SingularityIndices {
    double determinant = 0.0;                      // det J (m^2/rad^2 for CF1's units mix)
    std::array<double, kOtsPairCount> otsAngles{}; // rad in [0, pi/2], pairs of kOtsPairs
    double otsAngleSmallest = 0.0;                 // rad, the smallest of otsAngles
    bool singular = false; // |det J| < determinantMin or smallest OTS < otsAngleMin
};

// Column k of J^-1 is the platform twist when only actuator k moves; its angular part
// (theta_dot_k, psi_dot_k) lies on the orthogonal axes y and n. The OTS angle of a pair is the
// angle between the two angular parts, folded into [0, 90] deg. The directions are taken from the
// adjugate of J (J^-1 up to the factor 1/det), so the indices stay finite at the singularity
// itself, where the angles collapse to 0. Thread: real-time (no alloc, no lock, no throw).
SingularityIndices singularityIndices(
    const Eigen::Matrix4d& jacobian, const Limits& limits) noexcept;
SingularityIndices singularityIndices(
    const Geometry& g, const Limits& limits, const Pose& x) noexcept;

} // namespace genu::model
