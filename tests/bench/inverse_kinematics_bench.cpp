#include "core/model/inverse_kinematics.hpp"
#include "tests/support/cf1_geometry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace genu::model;

void InverseKinematics(benchmark::State& state)
{
    const Geometry g = genu::test::cf1();
    Pose x(0.02, 0.70, 0.05, 0.02);
    for (auto _ : state) {
        benchmark::DoNotOptimize(x);
        Coordinates q = inverseKinematics(g, x);
        benchmark::DoNotOptimize(q);
    }
}
BENCHMARK(InverseKinematics);

} // namespace
