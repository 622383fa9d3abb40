#pragma once

// Closed-form inverse kinematics of the 3UPS+RPU robot (robot-model.md, "Kinematics").
// Templated on the scalar so that the dynamics can differentiate it exactly (dual/jet numbers);
// the double versions are what everything else calls.

#include "core/model/coordinates.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cmath>

namespace genu::model {

// Rotation of M in F: R(theta, psi) = Ry(theta) * Rz(psi), row-major 3x3.
template <class Scalar>
std::array<Scalar, 9> platformRotation(const Scalar& theta, const Scalar& psi)
{
    using std::cos;
    using std::sin;
    const Scalar ct = cos(theta), st = sin(theta), cp = cos(psi), sp = sin(psi);
    return {ct * cp, -ct * sp, st, sp, cp, Scalar(0.0), -st * cp, st * sp, ct};
}

// All 15 generalized coordinates (order of Coordinate) from the pose x = (x_m, z_m, theta, psi).
// Thread: real-time (no alloc, no lock, no throw).
template <class Scalar>
std::array<Scalar, kCoordinateCount> inverseKinematicsAll(
    const Geometry& g, const std::array<Scalar, 4>& x)
{
    using std::atan2;
    using std::sqrt;
    const std::array<Scalar, 9> r = platformRotation(x[2], x[3]);
    std::array<Scalar, kCoordinateCount> q{};
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d& b = g.platformJoints[static_cast<std::size_t>(i)];
        const Eigen::Vector3d& a = g.baseJoints[static_cast<std::size_t>(i)];
        // l_i = P + R b_i - A_i, with P = (x_m, 0, z_m).
        const Scalar lx = x[0] + r[0] * b.x() + r[1] * b.y() + r[2] * b.z() - a.x();
        const Scalar ly = r[3] * b.x() + r[4] * b.y() + r[5] * b.z() - a.y();
        const Scalar lz = x[1] + r[6] * b.x() + r[7] * b.y() + r[8] * b.z() - a.z();
        const Scalar horizontal = sqrt(lx * lx + lz * lz);
        q[static_cast<std::size_t>(2 * i)] = atan2(lz, lx);                        // q_i1
        q[static_cast<std::size_t>(2 * i + 1)] = atan2(horizontal, -ly);           // q_i2
        q[static_cast<std::size_t>(kQ13 + i)] = sqrt(lx * lx + ly * ly + lz * lz); // q_i3
    }
    const Scalar dx = g.centralOffset - x[0];
    q[kQ41] = atan2(dx, x[1]);
    q[kQ42] = sqrt(dx * dx + x[1] * x[1]);
    q[kXm] = x[0];
    q[kZm] = x[1];
    q[kTheta] = x[2];
    q[kPsi] = x[3];
    return q;
}

// Thread: real-time (no alloc, no lock, no throw).
Coordinates inverseKinematics(const Geometry& g, const Pose& x) noexcept;
ActuatorVector actuatorLengths(const Geometry& g, const Pose& x) noexcept;

} // namespace genu::model
