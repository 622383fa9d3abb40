#include "core/model/velocity_model.hpp"

#include "core/model/inverse_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace genu::model {

namespace {

// |det DepJ| relative to the product of its row norms below which DepJ is treated as singular.
constexpr double kSingularRatio = 1e-12;

Eigen::Matrix3d rotationOf(const Coordinates& q) noexcept
{
    const std::array<double, 9> r = platformRotation(q[kTheta], q[kPsi]);
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
}

// Unit limb vector u(q1, q2) and its partial derivatives.
struct LimbDirection {
    Eigen::Vector3d u, du1, du2, du11, du12, du22;
};

LimbDirection limbDirection(double q1, double q2) noexcept
{
    const double c1 = std::cos(q1), s1 = std::sin(q1), c2 = std::cos(q2), s2 = std::sin(q2);
    LimbDirection d;
    d.u = {c1 * s2, -c2, s1 * s2};
    d.du1 = {-s1 * s2, 0.0, c1 * s2};
    d.du2 = {c1 * c2, s2, s1 * c2};
    d.du11 = {-c1 * s2, 0.0, -s1 * s2};
    d.du12 = {-s1 * c2, 0.0, c1 * c2};
    d.du22 = -d.u;
    return d;
}

} // namespace

ClosureVector closureResidual(const Geometry& g, const Coordinates& q) noexcept
{
    ClosureVector phi;
    const Eigen::Matrix3d rotation = rotationOf(q);
    const Eigen::Vector3d p(q[kXm], 0.0, q[kZm]);
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const LimbDirection d = limbDirection(q[2 * i], q[2 * i + 1]);
        phi.segment<3>(3 * i) =
            g.baseJoints[k] + q[kQ13 + i] * d.u - p - rotation * g.platformJoints[k];
    }
    phi[9] = q[kXm] - g.centralOffset + q[kQ42] * std::sin(q[kQ41]);
    phi[10] = q[kZm] - q[kQ42] * std::cos(q[kQ41]);
    return phi;
}

ClosureJacobians closureJacobians(const Geometry& g, const Coordinates& q) noexcept
{
    ClosureJacobians j{DependentJacobian::Zero(), IndependentJacobian::Zero()};
    const Eigen::Matrix3d rotation = rotationOf(q);
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d n = rotation.col(2);
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const LimbDirection d = limbDirection(q[2 * i], q[2 * i + 1]);
        const Eigen::Vector3d rb = rotation * g.platformJoints[k];
        const double length = q[kQ13 + i];
        const int row = 3 * i;
        j.dependent.block<3, 1>(row, 2 * i) = length * d.du1;
        j.dependent.block<3, 1>(row, 2 * i + 1) = length * d.du2;
        j.dependent.block<3, 1>(row, kXm) = -Eigen::Vector3d::UnitX();
        j.dependent.block<3, 1>(row, kZm) = -Eigen::Vector3d::UnitZ();
        // d(R b)/d theta = y x R b, d(R b)/d psi = n x R b (w = theta_dot y + psi_dot n).
        j.dependent.block<3, 1>(row, kTheta) = -y.cross(rb);
        j.dependent.block<3, 1>(row, kPsi) = -n.cross(rb);
        j.independent.block<3, 1>(row, i) = d.u;
    }
    const double c41 = std::cos(q[kQ41]), s41 = std::sin(q[kQ41]);
    j.dependent(9, kXm) = 1.0;
    j.dependent(9, kQ41) = q[kQ42] * c41;
    j.independent(9, 3) = s41;
    j.dependent(10, kZm) = 1.0;
    j.dependent(10, kQ41) = q[kQ42] * s41;
    j.independent(10, 3) = -c41;
    return j;
}

ClosureVector closureVelocityProducts(
    const Geometry& g, const Coordinates& q, const Coordinates& qDot) noexcept
{
    ClosureVector gamma;
    const Eigen::Matrix3d rotation = rotationOf(q);
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d n = rotation.col(2);
    const double thetaDot = qDot[kTheta], psiDot = qDot[kPsi];
    const Eigen::Vector3d w = thetaDot * y + psiDot * n;
    // d2(R b)/dt2 = w_dot x R b + w x (w x R b) with w_dot = theta_ddot y + psi_ddot n + psi_dot
    // n_dot, n_dot = theta_dot y x n: the velocity-product part of w_dot is psi_dot theta_dot (y x
    // n).
    const Eigen::Vector3d wDotProducts = psiDot * thetaDot * y.cross(n);
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const LimbDirection d = limbDirection(q[2 * i], q[2 * i + 1]);
        const Eigen::Vector3d rb = rotation * g.platformJoints[k];
        const double q1d = qDot[2 * i], q2d = qDot[2 * i + 1], q3d = qDot[kQ13 + i];
        const Eigen::Vector3d uDot = d.du1 * q1d + d.du2 * q2d;
        const Eigen::Vector3d uProducts =
            d.du11 * (q1d * q1d) + d.du12 * (2.0 * q1d * q2d) + d.du22 * (q2d * q2d);
        const Eigen::Vector3d rbProducts = wDotProducts.cross(rb) + w.cross(w.cross(rb));
        gamma.segment<3>(3 * i) = 2.0 * q3d * uDot + q[kQ13 + i] * uProducts - rbProducts;
    }
    const double c41 = std::cos(q[kQ41]), s41 = std::sin(q[kQ41]);
    const double q41d = qDot[kQ41], q42d = qDot[kQ42], q42 = q[kQ42];
    gamma[9] = 2.0 * q42d * q41d * c41 - q42 * q41d * q41d * s41;
    gamma[10] = 2.0 * q42d * q41d * s41 + q42 * q41d * q41d * c41;
    return gamma;
}

VelocityModel velocityModel(
    const Geometry& g, const Coordinates& q, const ActuatorVector& qIndDot) noexcept
{
    VelocityModel model;
    const ClosureJacobians j = closureJacobians(g, q);
    const Eigen::PartialPivLU<DependentJacobian> lu(j.dependent);
    model.regular =
        std::abs(lu.determinant()) > kSingularRatio * j.dependent.rowwise().norm().prod();
    model.map.topRows<kSecondaryCount>() = -lu.solve(j.independent);
    model.map.bottomRows<kActuatorCount>().setIdentity();
    model.velocity = model.map * qIndDot;
    model.bias.head<kSecondaryCount>() = -lu.solve(closureVelocityProducts(g, q, model.velocity));
    model.bias.tail<kActuatorCount>().setZero();
    return model;
}

VelocityMap velocityMap(const Geometry& g, const Coordinates& q) noexcept
{
    const ClosureJacobians j = closureJacobians(g, q);
    VelocityMap map;
    map.topRows<kSecondaryCount>() = -j.dependent.partialPivLu().solve(j.independent);
    map.bottomRows<kActuatorCount>().setIdentity();
    return map;
}

} // namespace genu::model
