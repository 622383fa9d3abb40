#include "core/model/gravity_regressor.hpp"

#include "core/model/body_frames.hpp"
#include "core/model/dual_number.hpp"

#include <Eigen/LU>

namespace genu::model {

namespace {

using Dual4 = Dual<4>;

std::array<Dual4, 4> seed(const Pose& x) noexcept
{
    return {Dual4::variable(x[0], 0), Dual4::variable(x[1], 1), Dual4::variable(x[2], 2),
        Dual4::variable(x[3], 3)};
}

Eigen::Vector4d gradient(const Dual4& f) noexcept
{
    return Eigen::Vector4d(f.d[0], f.d[1], f.d[2], f.d[3]);
}

// K_X and J from one differentiated evaluation of the body frames.
void evaluate(const Geometry& g, const Pose& x, GravityRegressor& poseRegressor,
    Eigen::Matrix4d& jacobian) noexcept
{
    const BodyFrames<Dual4> frames = bodyFrames<Dual4>(g, seed(x));
    for (int b = 0; b < kBodyCount; ++b) {
        const BodyFrame<Dual4>& f = frames.body[static_cast<std::size_t>(b)];
        poseRegressor.col(4 * b) = kGravity * gradient(f.origin[2]);
        for (int k = 0; k < 3; ++k) {
            poseRegressor.col(4 * b + 1 + k) =
                kGravity * gradient(f.rotation[static_cast<std::size_t>(6 + k)]);
        }
    }
    for (int i = 0; i < kActuatorCount; ++i) {
        jacobian.row(i) = gradient(frames.actuators[static_cast<std::size_t>(i)]).transpose();
    }
}

} // namespace

GravityParameters gravityParameters(const std::array<InertialBody, kBodyCount>& bodies) noexcept
{
    GravityParameters phi;
    for (int b = 0; b < kBodyCount; ++b) {
        const InertialBody& body = bodies[static_cast<std::size_t>(b)];
        phi[4 * b] = body.mass;
        phi.segment<3>(4 * b + 1) = body.mass * body.centreOfMass;
    }
    return phi;
}

GravityRegressor poseGravityRegressor(const Geometry& g, const Pose& x) noexcept
{
    GravityRegressor poseRegressor;
    Eigen::Matrix4d jacobian;
    evaluate(g, x, poseRegressor, jacobian);
    return poseRegressor;
}

GravityRegressor gravityRegressor(const Geometry& g, const Pose& x) noexcept
{
    GravityRegressor poseRegressor;
    Eigen::Matrix4d jacobian;
    evaluate(g, x, poseRegressor, jacobian);
    // G_X = J^T G  =>  G = J^-T G_X (virtual power: tau . q_ind_dot = tau . J X_dot).
    return jacobian.transpose().partialPivLu().solve(poseRegressor);
}

GravityTerms gravityTerms(const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept
{
    GravityTerms terms;
    terms.regressor = gravityRegressor(g, x);
    terms.gravity = terms.regressor * phi;
    return terms;
}

ActuatorVector gravityForces(
    const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept
{
    GravityRegressor poseRegressor;
    Eigen::Matrix4d jacobian;
    evaluate(g, x, poseRegressor, jacobian);
    const Eigen::Vector4d poseForces = poseRegressor * phi;
    return jacobian.transpose().partialPivLu().solve(poseForces);
}

double potentialEnergy(const Geometry& g, const GravityParameters& phi, const Pose& x) noexcept
{
    const BodyFrames<double> frames = bodyFrames<double>(g, {x[0], x[1], x[2], x[3]});
    double u = 0.0;
    for (int b = 0; b < kBodyCount; ++b) {
        const BodyFrame<double>& f = frames.body[static_cast<std::size_t>(b)];
        const Eigen::Index k = 4 * b;
        u += phi[k] * f.origin[2] + f.rotation[6] * phi[k + 1] + f.rotation[7] * phi[k + 2] +
            f.rotation[8] * phi[k + 3];
    }
    return kGravity * u;
}

} // namespace genu::model
