// Kinematics figures, each analytic derivative next to its finite-difference baseline in the same
// run.
#include "core/model/actuator_jacobian.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/singularity.hpp"
#include "core/model/velocity_model.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace genu::model;

using genu::test::cf1;

Limits cf1Limits()
{
    Limits l;
    l.determinantMin = 0.015;
    l.otsAngleMin = 2.0 * M_PI / 180.0;
    return l;
}

const Pose kPose(0.02, 0.70, 0.05, 0.02);
// One 10 ms control period at the TRR speeds (10 mm/s, 2 deg/s): the warm start of a real tick.
const Pose kPreviousTick = kPose - Pose(1e-4, -1e-4, 3.5e-4, 3.5e-4);

void ForwardKinematicsWarmStart(benchmark::State& state)
{
    const Geometry g = cf1();
    const ActuatorVector q = actuatorLengths(g, kPose);
    Pose warm = kPreviousTick;
    for (auto _ : state) {
        benchmark::DoNotOptimize(warm);
        ForwardKinematicsResult r = forwardKinematics(g, q, warm);
        benchmark::DoNotOptimize(r);
    }
    state.counters["iterations"] = forwardKinematics(g, q, kPreviousTick).iterations;
}
BENCHMARK(ForwardKinematicsWarmStart);

void JacobianAndOtsAngles(benchmark::State& state)
{
    const Geometry g = cf1();
    const Limits limits = cf1Limits();
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        SingularityIndices s = singularityIndices(g, limits, x);
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(JacobianAndOtsAngles);

void ActuatorJacobianAnalytic(benchmark::State& state)
{
    const Geometry g = cf1();
    Pose x = kPose;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        Eigen::Matrix4d j = actuatorJacobian(g, x);
        benchmark::DoNotOptimize(j);
    }
}
BENCHMARK(ActuatorJacobianAnalytic);

void ActuatorJacobianFiniteDifference(benchmark::State& state)
{
    const Geometry g = cf1();
    Pose x = kPose;
    const double h = 1e-6;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        Eigen::Matrix4d j;
        for (int c = 0; c < 4; ++c) {
            const Pose step = Pose::Unit(c) * h;
            j.col(c) = (actuatorLengths(g, x + step) - actuatorLengths(g, x - step)) / (2.0 * h);
        }
        benchmark::DoNotOptimize(j);
    }
}
BENCHMARK(ActuatorJacobianFiniteDifference);

void VelocityMapAnalytic(benchmark::State& state)
{
    const Geometry g = cf1();
    Coordinates q = inverseKinematics(g, kPose);
    for (auto _ : state) {
        benchmark::DoNotOptimize(q);
        VelocityMap map = velocityMap(g, q);
        benchmark::DoNotOptimize(map);
    }
}
BENCHMARK(VelocityMapAnalytic);

// dq/dq_ind by central differences through the forward kinematics (warm-started at the pose).
void VelocityMapFiniteDifference(benchmark::State& state)
{
    const Geometry g = cf1();
    const ActuatorVector qInd = actuatorLengths(g, kPose);
    Pose x = kPose;
    const double h = 1e-6;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        VelocityMap map;
        for (int c = 0; c < 4; ++c) {
            const ActuatorVector step = ActuatorVector::Unit(c) * h;
            map.col(c) = (inverseKinematics(g, forwardKinematics(g, qInd + step, x).pose) -
                             inverseKinematics(g, forwardKinematics(g, qInd - step, x).pose)) /
                (2.0 * h);
        }
        benchmark::DoNotOptimize(map);
    }
}
BENCHMARK(VelocityMapFiniteDifference);

void VelocityModelWithAccelerationBias(benchmark::State& state)
{
    const Geometry g = cf1();
    Coordinates q = inverseKinematics(g, kPose);
    const ActuatorVector v(0.01, -0.01, 0.005, 0.01);
    for (auto _ : state) {
        benchmark::DoNotOptimize(q);
        VelocityModel model = velocityModel(g, q, v);
        benchmark::DoNotOptimize(model);
    }
}
BENCHMARK(VelocityModelWithAccelerationBias);

// The same bias by a second difference along q_ind(t) = q_ind0 + v t, through the forward
// kinematics.
void AccelerationBiasFiniteDifference(benchmark::State& state)
{
    const Geometry g = cf1();
    const ActuatorVector qInd = actuatorLengths(g, kPose);
    const Coordinates q = inverseKinematics(g, kPose);
    const ActuatorVector v(0.01, -0.01, 0.005, 0.01);
    Pose x = kPose;
    const double h = 1e-3;
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        const Coordinates ahead = inverseKinematics(g, forwardKinematics(g, qInd + h * v, x).pose);
        const Coordinates behind = inverseKinematics(g, forwardKinematics(g, qInd - h * v, x).pose);
        Coordinates bias = (ahead - 2.0 * q + behind) / (h * h);
        benchmark::DoNotOptimize(bias);
    }
}
BENCHMARK(AccelerationBiasFiniteDifference);

} // namespace
