// Gravity regressor, mass matrix + Coriolis term, and one forward-dynamics step, each next to the
// same quantity by central finite differences of the body frames (the baseline of the same run).

#include "core/model/body_frames.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"

#include <Eigen/Dense>
#include <benchmark/benchmark.h>

namespace {

using namespace genu::model;
using PoseJacobian = Eigen::Matrix<double, 3, 4>;

const DynamicModel& model()
{
    static const DynamicModel m(defaultRobotDescription());
    return m;
}

const Pose kPose(0.02, 0.70, 0.05, 0.02);
const Pose kRate(0.01, -0.02, 0.03, 0.01);
const double kStep = 1e-6;

BodyFrames<double> frames(const Pose& x)
{
    return bodyFrames<double>(model().geometry(), {x[0], x[1], x[2], x[3]});
}

Eigen::Matrix3d rotationOf(const BodyFrame<double>& f)
{
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.rotation.data());
}

// Row u(X) with U = u(X) . Phi_G.
Eigen::Matrix<double, 1, kGravityParameterCount> potentialRow(const Pose& x)
{
    const BodyFrames<double> f = frames(x);
    Eigen::Matrix<double, 1, kGravityParameterCount> u;
    for (int b = 0; b < kBodyCount; ++b) {
        const BodyFrame<double>& body = f.body[static_cast<std::size_t>(b)];
        u(4 * b) = kGravity * body.origin[2];
        for (int k = 0; k < 3; ++k) {
            u(4 * b + 1 + k) = kGravity * body.rotation[static_cast<std::size_t>(6 + k)];
        }
    }
    return u;
}

Eigen::Matrix4d jacobianByDifferences(const Pose& x)
{
    Eigen::Matrix4d j;
    for (int c = 0; c < 4; ++c) {
        const Pose step = Pose::Unit(c) * kStep;
        j.col(c) = (actuatorLengths(model().geometry(), x + step) -
                       actuatorLengths(model().geometry(), x - step)) /
            (2 * kStep);
    }
    return j;
}

GravityTerms gravityByDifferences(const Pose& x)
{
    GravityRegressor poseRegressor;
    for (int c = 0; c < 4; ++c) {
        const Pose step = Pose::Unit(c) * kStep;
        poseRegressor.row(c) = (potentialRow(x + step) - potentialRow(x - step)) / (2 * kStep);
    }
    GravityTerms t;
    t.regressor = jacobianByDifferences(x).transpose().partialPivLu().solve(poseRegressor);
    t.gravity = t.regressor * model().gravityParameters();
    return t;
}

// M from body Jacobians by central differences of the body frames.
Eigen::Matrix4d massByDifferences(const Pose& x)
{
    std::array<BodyFrames<double>, 8> f;
    for (int c = 0; c < 4; ++c) {
        const Pose step = Pose::Unit(c) * kStep;
        f[static_cast<std::size_t>(2 * c)] = frames(x + step);
        f[static_cast<std::size_t>(2 * c + 1)] = frames(x - step);
    }
    const BodyFrames<double> f0 = frames(x);
    Eigen::Matrix4d poseMass = Eigen::Matrix4d::Zero();
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        const InertialBody& body = model().bodies()[b];
        const Eigen::Matrix3d r = rotationOf(f0.body[b]);
        PoseJacobian linear, angular;
        for (int c = 0; c < 4; ++c) {
            const BodyFrame<double>& p = f[static_cast<std::size_t>(2 * c)].body[b];
            const BodyFrame<double>& m = f[static_cast<std::size_t>(2 * c + 1)].body[b];
            const Eigen::Vector3d comP = Eigen::Map<const Eigen::Vector3d>(p.origin.data()) +
                rotationOf(p) * body.centreOfMass;
            const Eigen::Vector3d comM = Eigen::Map<const Eigen::Vector3d>(m.origin.data()) +
                rotationOf(m) * body.centreOfMass;
            linear.col(c) = (comP - comM) / (2 * kStep);
            const Eigen::Matrix3d spin =
                (rotationOf(p) - rotationOf(m)) / (2 * kStep) * r.transpose();
            angular.col(c) = Eigen::Vector3d(spin(2, 1), spin(0, 2), spin(1, 0));
        }
        poseMass += body.mass * linear.transpose() * linear +
            angular.transpose() * (r * body.inertia * r.transpose()) * angular;
    }
    const Eigen::Matrix4d inverse = jacobianByDifferences(x).inverse();
    Eigen::Matrix4d m = inverse.transpose() * poseMass * inverse;
    m.diagonal() += model().reflectedInertia();
    return m;
}

struct MassAndCoriolis {
    Eigen::Matrix4d mass;
    ActuatorVector coriolis;
};

// C q_dot = M_dot q_dot - J^-T d/dX (0.5 q_dot^T M q_dot), all by differences.
MassAndCoriolis massAndCoriolisByDifferences(const Pose& x, const Pose& xDot)
{
    const double h = 1e-5;
    MassAndCoriolis out;
    out.mass = massByDifferences(x);
    const Eigen::Matrix4d j = jacobianByDifferences(x);
    const ActuatorVector qDot = j * xDot;
    const Eigen::Matrix4d mDot =
        (massByDifferences(x + h * xDot) - massByDifferences(x - h * xDot)) / (2 * h);
    Eigen::Vector4d gradient;
    for (int c = 0; c < 4; ++c) {
        const Pose step = Pose::Unit(c) * h;
        gradient[c] = 0.5 *
            (qDot.dot(massByDifferences(x + step) * qDot) -
                qDot.dot(massByDifferences(x - step) * qDot)) /
            (2 * h);
    }
    out.coriolis = mDot * qDot - j.transpose().partialPivLu().solve(gradient);
    return out;
}

Pose accelerationByDifferences(const Pose& x, const Pose& xDot, const ActuatorVector& tau)
{
    const MassAndCoriolis mc = massAndCoriolisByDifferences(x, xDot);
    const ActuatorVector g = gravityByDifferences(x).gravity;
    const ActuatorVector qDot = jacobianByDifferences(x) * xDot;
    const ActuatorVector qDDot = mc.mass.llt().solve(
        tau - mc.coriolis - g - model().frictionForces(qDot, FrictionLaw::Smooth));
    const double h = 1e-4;
    const ActuatorVector rateTerm = (actuatorLengths(model().geometry(), x + h * xDot) -
                                        2 * actuatorLengths(model().geometry(), x) +
                                        actuatorLengths(model().geometry(), x - h * xDot)) /
        (h * h);
    return jacobianByDifferences(x).partialPivLu().solve(qDDot - rateTerm);
}

void GravityRegressorAndGravity(benchmark::State& state)
{
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        GravityTerms t = gravityTerms(model().geometry(), model().gravityParameters(), x);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(GravityRegressorAndGravity);

void GravityRegressorAndGravityFiniteDifferences(benchmark::State& state)
{
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        GravityTerms t = gravityByDifferences(x);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(GravityRegressorAndGravityFiniteDifferences);

void MassMatrixAndCoriolis(benchmark::State& state)
{
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        DynamicTerms t = model().terms(x, kRate);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(MassMatrixAndCoriolis);

void MassMatrixAndCoriolisFiniteDifferences(benchmark::State& state)
{
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        MassAndCoriolis t = massAndCoriolisByDifferences(x, kRate);
        benchmark::DoNotOptimize(t);
    }
}
BENCHMARK(MassMatrixAndCoriolisFiniteDifferences);

void ForwardDynamicsStep(benchmark::State& state)
{
    const ActuatorVector tau = model().gravity(kPose);
    DynamicState s{kPose, kRate};
    for (auto _ : state) {
        benchmark::DoNotOptimize(s);
        DynamicState next =
            model().rungeKuttaStep(s, tau, PlatformWrench{}, FrictionLaw::Smooth, 1e-3);
        benchmark::DoNotOptimize(next);
    }
}
BENCHMARK(ForwardDynamicsStep);

void ForwardDynamicsStepFiniteDifferences(benchmark::State& state)
{
    const ActuatorVector tau = model().gravity(kPose);
    const double dt = 1e-3;
    DynamicState s{kPose, kRate};
    for (auto _ : state) {
        benchmark::DoNotOptimize(s);
        const Pose& x = s.pose;
        const Pose& v = s.poseRate;
        const Pose a1 = accelerationByDifferences(x, v, tau);
        const Pose v2 = v + 0.5 * dt * a1,
                   a2 = accelerationByDifferences(x + 0.5 * dt * v, v2, tau);
        const Pose v3 = v + 0.5 * dt * a2,
                   a3 = accelerationByDifferences(x + 0.5 * dt * v2, v3, tau);
        const Pose v4 = v + dt * a3, a4 = accelerationByDifferences(x + dt * v3, v4, tau);
        DynamicState next{
            x + dt / 6 * (v + 2 * v2 + 2 * v3 + v4), v + dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4)};
        benchmark::DoNotOptimize(next);
    }
}
BENCHMARK(ForwardDynamicsStepFiniteDifferences);

} // namespace
