// Per-tick cost of the online estimators (issue 3): incremental WLS against the direct definition,
// RLS, for EP = 1, 2, 4, 8 and S = 400, on a stream that keeps WLS identifying every tick; and the
// whole control tick.
#include "core/control/controller.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/window_least_squares.hpp"
#include "core/control/window_least_squares_direct.hpp"
#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <type_traits>
#include <vector>

namespace {

using namespace genu::control;

// A moving, well-excited stream with a tracking error above et: every tick is a candidate,
// accepted, and (once the window is full) solved: the worst case per tick.
std::vector<EstimatorInput> benchStream(int ep, int ticks)
{
    std::vector<EstimatorInput> stream;
    for (int k = 0; k < ticks; ++k) {
        const double t = 0.01 * k;
        EstimatorInput in;
        in.K_E.resize(4, ep);
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < ep; ++c) {
                in.K_E(r, c) = (c == 0 ? 8.0 : 0.0) +
                    2.0 *
                        std::sin(
                            (1.0 + 0.9 * c + 0.37 * r) * t + 0.7 * (r * r + 3 * c * c + r * c));
            }
            in.e[r] = 0.003 + 0.001 * std::sin(t + r);
            in.q_dot[r] = 0.05 * std::sin(0.9 * t + r) + 0.06;
        }
        in.tau_E = in.K_E * Eigen::VectorXd::LinSpaced(ep, 14.0, 1.0) +
            0.01 * Eigen::Vector4d(std::sin(7.0 * t), std::cos(5.0 * t), std::sin(3.0 * t), 0.0);
        in.dt = 0.01;
        stream.push_back(in);
    }
    return stream;
}

template <class Wls> void runWls(benchmark::State& state)
{
    const int ep = static_cast<int>(state.range(0));
    const std::vector<EstimatorInput> stream = benchStream(ep, 2000);
    Wls wls;
    WindowLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(ep);
    o.windowSize = 400;
    wls.configure(o);
    for (std::size_t k = 0; k < 400; ++k) { // fill the window first
        wls.step(stream[k]);
    }
    std::size_t k = 400;
    for (auto _ : state) {
        wls.step(stream[k]);
        benchmark::DoNotOptimize(wls.estimate().data());
        k = k + 1 == stream.size() ? 400 : k + 1;
    }
    state.counters["solves_per_step"] =
        static_cast<double>(wls.counters().solves) / static_cast<double>(wls.counters().steps);
}

void WlsStep(benchmark::State& state) { runWls<WindowLeastSquares>(state); }
void WlsStepDirect(benchmark::State& state) { runWls<WindowLeastSquaresDirect>(state); }

void RlsStep(benchmark::State& state)
{
    const int ep = static_cast<int>(state.range(0));
    const std::vector<EstimatorInput> stream = benchStream(ep, 2000);
    RecursiveLeastSquares rls;
    RecursiveLeastSquaresOptions o;
    o.theta0 = Eigen::VectorXd::Zero(ep);
    rls.configure(o);
    std::size_t k = 0;
    for (auto _ : state) {
        rls.step(stream[k]);
        benchmark::DoNotOptimize(rls.estimate().data());
        k = k + 1 == stream.size() ? 0 : k + 1;
    }
}

BENCHMARK(WlsStep)->Arg(1)->Arg(2)->Arg(4)->Arg(8);
BENCHMARK(WlsStepDirect)->Arg(1)->Arg(2)->Arg(4)->Arg(8);
BENCHMARK(RlsStep)->Arg(1)->Arg(2)->Arg(4)->Arg(8);

} // namespace

namespace {

// One control tick of the worker: forward kinematics warm-started from the previous pose, K_G at
// that pose, the control law with its K_E / G_NE split, and the estimator update (RLS; WLS for EP =
// 8 too, on a stream that keeps it identifying).
template <class EstimatorType> void runControlTick(benchmark::State& state)
{
    const int ep = static_cast<int>(state.range(0));
    genu::model::RobotDescription robot = genu::model::defaultRobotDescription();
    while (static_cast<int>(robot.relevantParameters.size()) < ep) {
        genu::model::RelevantParameter extra = robot.relevantParameters.back();
        extra.leading = (extra.leading + 1) % genu::model::kGravityParameterCount;
        extra.terms = {{extra.leading, 1.0}};
        robot.relevantParameters.push_back(extra);
    }
    const ReducedModel model = ReducedModel::fromDescription(robot, ep);
    EstimatorType estimator;
    if constexpr (std::is_same_v<EstimatorType, RecursiveLeastSquares>) {
        RecursiveLeastSquaresOptions o;
        o.theta0 = Eigen::VectorXd(model.initialEstimate());
        estimator.configure(o);
    } else {
        WindowLeastSquaresOptions o;
        o.theta0 = Eigen::VectorXd(model.initialEstimate());
        o.conditionThreshold = 1e12;
        estimator.configure(o);
    }
    Controller controller(
        model, controlSettingsFromDescription(robot, robot.paperGains), estimator);
    // A small motion around the home pose, as q_ind samples (the encoder side of the tick).
    std::vector<genu::model::ActuatorVector> q;
    std::vector<genu::model::Pose> poses;
    for (int k = 0; k < 1000; ++k) {
        const double t = 0.01 * k;
        genu::model::Pose x = robot.homePose;
        x[0] += 0.02 * std::sin(t);
        x[1] += 0.03 * std::sin(0.7 * t);
        x[2] += 0.05 * std::sin(0.5 * t);
        x[3] += 0.03 * std::cos(0.3 * t);
        poses.push_back(x);
        q.push_back(genu::model::actuatorLengths(robot.geometry, x));
    }
    genu::model::Pose warm = poses.front();
    ControlInput in;
    in.dt = 0.01;
    std::size_t k = 1;
    for (auto _ : state) {
        const genu::model::ForwardKinematicsResult fk =
            genu::model::forwardKinematics(robot.geometry, q[k], warm);
        warm = fk.pose;
        in.K_G = genu::model::gravityRegressor(robot.geometry, fk.pose);
        in.e = q[k] - q[k - 1] + Eigen::Vector4d::Constant(0.002);
        in.e_dot = (q[k] - q[k - 1]) / in.dt;
        in.q_dot = in.e_dot;
        const ControlOutput& out = controller.command(in);
        controller.learn(out.tau_c, genu::control::Learning::Learn);
        benchmark::DoNotOptimize(out.tau_c.data());
        k = k + 1 == q.size() ? 1 : k + 1;
    }
}

void ControlTick(benchmark::State& state) { runControlTick<RecursiveLeastSquares>(state); }
void ControlTickWls(benchmark::State& state) { runControlTick<WindowLeastSquares>(state); }

BENCHMARK(ControlTick)->Arg(1)->Arg(8);
BENCHMARK(ControlTickWls)->Arg(1)->Arg(8);

} // namespace
