#pragma once

// Frames of the nine rigid bodies as functions of the platform pose X = (x_m, z_m, theta, psi),
// with the frame definitions of robot-model.md ("Joints (derived)"), in which the lab's inertial
// data are given. Templated on the scalar so that the dynamics differentiate it exactly (Dual<4>
// for the Jacobians, Jet for the velocity-product terms); the paper's eq. 3-8 are then written
// through them.
//
// The limb angles are not formed explicitly: with l_i = P + R b_i - A_i, h = |(l_ix, l_iz)| and
// q_i3 = |l_i|, cos q_i1 = l_ix / h, sin q_i1 = l_iz / h, cos q_i2 = -l_iy / q_i3, sin q_i2 = h /
// q_i3 (the same angles inverseKinematicsAll gives through atan2), which saves the trigonometry.

#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace genu::model {

template <class Scalar> struct BodyFrame {
    std::array<Scalar, 3> origin{};   // origin of the link frame in F (m)
    std::array<Scalar, 9> rotation{}; // row-major 3x3, columns = the link axes expressed in F
};

template <class Scalar> struct BodyFrames {
    std::array<BodyFrame<Scalar>, kBodyCount> body{}; // indexed by Body
    std::array<Scalar, kActuatorCount> actuators{};   // q_ind = (q13, q23, q33, q42) (m)
};

inline constexpr std::size_t bodyIndex(Body b) noexcept { return static_cast<std::size_t>(b); }

// Thread: real-time (no alloc, no lock, no throw).
template <class Scalar>
BodyFrames<Scalar> bodyFrames(const Geometry& g, const std::array<Scalar, 4>& x)
{
    using std::sqrt;
    BodyFrames<Scalar> out;
    const std::array<Scalar, 9> r = platformRotation(x[2], x[3]);
    const Scalar zero(0.0);
    const Scalar one(1.0);

    for (std::size_t i = 0; i < 3; ++i) {
        const Eigen::Vector3d& b = g.platformJoints[i];
        const Eigen::Vector3d& a = g.baseJoints[i];
        // B_i = P + R b_i, l_i = B_i - A_i.
        const Scalar bx = x[0] + r[0] * b.x() + r[1] * b.y() + r[2] * b.z();
        const Scalar by = r[3] * b.x() + r[4] * b.y() + r[5] * b.z();
        const Scalar bz = x[1] + r[6] * b.x() + r[7] * b.y() + r[8] * b.z();
        const Scalar lx = bx - a.x(), ly = by - a.y(), lz = bz - a.z();
        const Scalar h2 = lx * lx + lz * lz;
        const Scalar h = sqrt(h2);
        const Scalar length = sqrt(h2 + ly * ly);
        const Scalar c1 = lx / h, s1 = lz / h;
        const Scalar c2 = -ly / length, s2 = h / length;
        const Scalar ux = lx / length, uy = ly / length, uz = lz / length;
        // Columns x_L = (c1 c2, s2, s1 c2), y_L = (-s1, 0, c1), z_L = u_i.
        const std::array<Scalar, 9> limb{c1 * c2, -s1, ux, s2, zero, uy, s1 * c2, c1, uz};
        BodyFrame<Scalar>& cylinder = out.body[2 * i];
        cylinder.origin = {Scalar(a.x()), Scalar(a.y()), Scalar(a.z())};
        cylinder.rotation = limb;
        BodyFrame<Scalar>& rod = out.body[2 * i + 1];
        rod.origin = {bx, by, bz};
        rod.rotation = limb;
        out.actuators[i] = length;
    }

    // Central limb: w = (P - A4) / q42 = (-sin q41, 0, cos q41).
    const Scalar dx = x[0] - g.centralOffset;
    const Scalar q42 = sqrt(dx * dx + x[1] * x[1]);
    const Scalar wx = dx / q42, wz = x[1] / q42;
    out.actuators[3] = q42;
    // Body 41 at A4: x = (cos q41, 0, sin q41) = (wz, 0, -wx), y = (0, 1, 0), z = w.
    BodyFrame<Scalar>& cylinder = out.body[bodyIndex(Body::CentralCylinder)];
    cylinder.origin = {Scalar(g.centralOffset), zero, zero};
    cylinder.rotation = {wz, zero, wx, zero, one, zero, -wx, zero, wz};
    // Body 42 at P: y = -w (the rod points back toward A4), z = (0, 1, 0), x = y x z = (wz, 0,
    // -wx).
    BodyFrame<Scalar>& rod = out.body[bodyIndex(Body::CentralRod)];
    rod.origin = {x[0], zero, x[1]};
    rod.rotation = {wz, -wx, zero, zero, zero, one, -wx, -wz, zero};
    BodyFrame<Scalar>& platform = out.body[bodyIndex(Body::Platform)];
    platform.origin = {x[0], zero, x[1]};
    platform.rotation = r;
    return out;
}

} // namespace genu::model
