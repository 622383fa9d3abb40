#include "core/model/inverse_kinematics.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace genu::model;

void InverseKinematics(benchmark::State& state)
{
    GeometryParameters p;
    p.baseRadius = {0.4, 0.4, 0.4};
    p.centralOffset = 0.15;
    p.beta2 = M_PI / 2;
    p.beta3 = M_PI / 4;
    p.platformRadius = {0.3, 0.3, 0.3};
    p.alpha2 = 50.0 * M_PI / 180.0;
    p.alpha3 = M_PI / 2;
    const Geometry g = geometryFromParameters(p);
    Pose x(0.02, 0.70, 0.05, 0.02);
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        Coordinates q = inverseKinematics(g, x);
        benchmark::DoNotOptimize(q);
    }
}
BENCHMARK(InverseKinematics);

} // namespace
