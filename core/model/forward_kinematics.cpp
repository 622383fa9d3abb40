#include "core/model/forward_kinematics.hpp"

#include "core/model/inverse_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace genu::model {

namespace {

// Below this step (rad or m) the iterate is at round-off: the next step would be noise (~1e-16).
constexpr double kRoundOffStep = 1e-14;
// Quadratic convergence ends in steps of about 1e-16; a step that no longer shrinks below this
// size is round-off noise too.
constexpr double kStagnationStep = 1e-12;
// |det| of the Newton matrix relative to the product of its row norms (Hadamard bound) below which
// it is treated as singular.
constexpr double kSingularRatio = 1e-12;

// f(X) and, when df is given, df/dX.
void evaluate(const Geometry& g, const ActuatorVector& q, const Pose& x, Eigen::Vector4d& f,
    Eigen::Matrix4d* df) noexcept
{
    const std::array<double, 9> r = platformRotation(x[2], x[3]);
    const Eigen::Matrix3d rotation =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
    const Eigen::Vector3d p(x[0], 0.0, x[1]);
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Vector3d rb = rotation * g.platformJoints[k];
        const Eigen::Vector3d l = p + rb - g.baseJoints[k];
        f[i] = l.squaredNorm() - q[i] * q[i];
        if (df != nullptr) {
            // d l/d theta = y x R b, d l/d psi = n x R b (w = theta_dot y + psi_dot n).
            const Eigen::Vector3d dTheta(rb.z(), 0.0, -rb.x());
            const Eigen::Vector3d dPsi = rotation.col(2).cross(rb);
            (*df)(i, 0) = 2.0 * l.x();
            (*df)(i, 1) = 2.0 * l.z();
            (*df)(i, 2) = 2.0 * l.dot(dTheta);
            (*df)(i, 3) = 2.0 * l.dot(dPsi);
        }
    }
    const double dx = x[0] - g.centralOffset;
    f[3] = dx * dx + x[1] * x[1] - q[3] * q[3];
    if (df != nullptr) {
        (*df)(3, 0) = 2.0 * dx;
        (*df)(3, 1) = 2.0 * x[1];
        (*df)(3, 2) = 0.0;
        (*df)(3, 3) = 0.0;
    }
}

// max_i |q_i(X) - q_i| from f_i = q_i(X)^2 - q_i^2 = (q_i(X) - q_i)(q_i(X) + q_i).
double lengthResidual(const Geometry& g, const ActuatorVector& q, const Pose& x) noexcept
{
    Eigen::Vector4d f;
    evaluate(g, q, x, f, nullptr);
    double worst = 0.0;
    for (int i = 0; i < 4; ++i) {
        const double length = std::sqrt(f[i] + q[i] * q[i]);
        worst = std::max(worst, std::abs(f[i]) / (length + q[i]));
    }
    return worst;
}

ForwardKinematicsResult failure(
    ForwardKinematicsStatus status, int iterations, double residual) noexcept
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {Pose::Constant(nan), false, iterations, residual, status};
}

} // namespace

const char* statusText(ForwardKinematicsStatus status) noexcept
{
    switch (status) {
    case ForwardKinematicsStatus::Converged:
        return "converged";
    case ForwardKinematicsStatus::NotConverged:
        return "no convergence within 30 Newton steps";
    case ForwardKinematicsStatus::SingularJacobian:
        return "singular Jacobian (Type II singularity)";
    case ForwardKinematicsStatus::NonFinite:
        return "non-finite values";
    case ForwardKinematicsStatus::AssemblyModeChanged:
        return "solution in another assembly mode than the warm start";
    }
    return "unknown status";
}

ForwardKinematicsResult forwardKinematics(
    const Geometry& g, const ActuatorVector& q, const Pose& warmStart) noexcept
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!q.allFinite() || !warmStart.allFinite() || (q.array() <= 0.0).any()) {
        return failure(ForwardKinematicsStatus::NonFinite, 0, nan);
    }
    Pose x = warmStart;
    Eigen::Vector4d f;
    Eigen::Matrix4d df;
    double previousStep = std::numeric_limits<double>::infinity();
    // det(df) = 16 q13 q23 q33 q42 det J near the root: its sign is the assembly mode.
    bool positiveAtStart = true;
    for (int iteration = 1; iteration <= kForwardKinematicsMaxIterations; ++iteration) {
        evaluate(g, q, x, f, &df);
        if (!f.allFinite() || !df.allFinite()) {
            return failure(ForwardKinematicsStatus::NonFinite, iteration - 1, nan);
        }
        const Eigen::PartialPivLU<Eigen::Matrix4d> lu(df);
        const double bound = df.rowwise().norm().prod();
        if (!(std::abs(lu.determinant()) > kSingularRatio * bound)) {
            return failure(
                ForwardKinematicsStatus::SingularJacobian, iteration - 1, lengthResidual(g, q, x));
        }
        const bool positive = lu.determinant() > 0.0;
        if (iteration == 1) {
            positiveAtStart = positive;
        }
        const Eigen::Vector4d step = lu.solve(-f);
        x += step;
        const double size = step.cwiseAbs().maxCoeff();
        if (!std::isfinite(size)) {
            return failure(ForwardKinematicsStatus::NonFinite, iteration, nan);
        }
        if (size <= kRoundOffStep || (size <= kStagnationStep && size >= previousStep)) {
            const double residual = lengthResidual(g, q, x);
            if (residual > kForwardKinematicsResidualMax) {
                return failure(ForwardKinematicsStatus::NotConverged, iteration, residual);
            }
            if (positive != positiveAtStart) {
                return failure(ForwardKinematicsStatus::AssemblyModeChanged, iteration, residual);
            }
            return {x, true, iteration, residual, ForwardKinematicsStatus::Converged};
        }
        previousStep = size;
    }
    return failure(ForwardKinematicsStatus::NotConverged, kForwardKinematicsMaxIterations,
        lengthResidual(g, q, x));
}

} // namespace genu::model
