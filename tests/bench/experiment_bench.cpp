// The paper's payload experiment on the digital twin (hardware/paper_experiment.hpp):
//   - ExperimentSpeed: the whole 580 s scenario (1 kHz physics, 100 Hz control) per controller on
//   the
//     virtual clock; the figure is the ratio simulated seconds / wall seconds (and / CPU seconds),
//     issue 4 asks >= 100x, target 500x. Integrator 1 is the experiment's Heun (two forward
//     dynamics per physics step), 0 RK4 (four): PD+G with RK4 is the fixed-work baseline measured
//     in the same run, so that machine load cancels in the ratio Heun / RK4.
//   - WorkerWithTwinJitter: the worker in real-time mode running the ControlLoop (controller, RLS,
//     supervisor) against the twin on the experiment's path, at 100 Hz and 1 kHz, next to a bare
//     absolute-deadline sleep loop measured in the same benchmark run right before it; the figures
//     are the period jitter p50/p99/max and missed deadlines of both and their ratios.
// Each real-time loop runs 2 s; GENU_BENCH_REALTIME_SECONDS=60 gives the 60 s figures of issue 4.

#include "core/control/controller.hpp"
#include "core/control/recursive_least_squares.hpp"
#include "core/control/reduced_model.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/clock.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/loop_statistics.hpp"
#include "hardware/paper_experiment.hpp"
#include "hardware/realtime_thread.hpp"
#include "hardware/sim_robot.hpp"
#include "hardware/worker.hpp"
#include "tests/bench/bare_deadline_loop.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using namespace genu;
using namespace genu::hardware;

double runSeconds()
{
    const char* text = std::getenv("GENU_BENCH_REALTIME_SECONDS");
    const double seconds = text != nullptr ? std::atof(text) : 0.0;
    return seconds > 0.0 ? seconds : 2.0;
}

void ExperimentSpeed(benchmark::State& state)
{
    ExperimentOptions options = defaultExperimentOptions();
    options.controller = static_cast<ExperimentController>(state.range(0));
    options.integrator = static_cast<SimIntegrator>(state.range(1));
    ExperimentResult result;
    double cpuSeconds = 0.0;
    for (auto _ : state) {
        const std::clock_t cpuStart = std::clock();
        result = runPaperExperiment(options);
        cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        benchmark::DoNotOptimize(result.maeMm);
    }
    state.SetLabel(result.controller +
        (options.integrator == SimIntegrator::Heun ? " heun" : " rk4") +
        (result.completed ? "" : " NOT completed"));
    state.counters["simulated_s"] = result.simulatedSeconds;
    state.counters["wall_s"] = result.wallSeconds;
    state.counters["cpu_s"] = cpuSeconds;
    state.counters["x_realtime_wall"] = result.simulatedSeconds / result.wallSeconds;
    state.counters["x_realtime_cpu"] =
        cpuSeconds > 0.0 ? result.simulatedSeconds / cpuSeconds : 0.0;
}

RealtimeOptions realtimeOptions()
{
    RealtimeOptions options;
    options.scheduling = Scheduling::Fifo;
    options.priority = 80;
    options.memory = MemoryLocking::LockAll;
    return options;
}

struct JitterFigures {
    double p50 = 0.0, p99 = 0.0, max = 0.0; // us
    double missed = 0.0;
    double ticks = 0.0;
};

JitterFigures figures(const LoopStatistics& statistics)
{
    const auto& jitter = statistics.periodJitter();
    JitterFigures f;
    f.p50 = static_cast<double>(jitter.percentileNs(0.50)) / 1e3;
    f.p99 = static_cast<double>(jitter.percentileNs(0.99)) / 1e3;
    f.max = static_cast<double>(jitter.maxNs()) / 1e3;
    f.missed = static_cast<double>(statistics.missedDeadlines());
    f.ticks = static_cast<double>(statistics.ticks());
    return f;
}

JitterFigures bareLoop(std::int64_t periodNs, std::int64_t runNs)
{
    LoopStatistics statistics(periodNs);
    bench::runBareDeadlineLoop(statistics, periodNs, runNs, realtimeOptions());
    return figures(statistics);
}

// The twin, the controller with RLS and the supervisor on the experiment's path, as genu-cli
// experiment builds them, driven by the real clock from a real-time thread.
struct TwinRig {
    explicit TwinRig(double period)
        : options(defaultExperimentOptions()),
          scenario(trajectory::paperExperiment(options.scenario)),
          model(control::ReducedModel::fromDescription(options.believed, 1))
    {
        control::RecursiveLeastSquaresOptions r;
        r.theta0 = Eigen::VectorXd(model.initialEstimate());
        estimator.configure(r);
        SimRobotSettings twin;
        twin.truth = options.truth;
        twin.physicsRateHz = options.physicsRateHz;
        twin.integrator = options.integrator;
        twin.initialPose = scenario.trajectory.startPose();
        twin.clock = &twinClock; // as a live session: the physics follows the real clock
        robot = std::make_unique<SimRobot>(twin);
        robot->configure(period);
        robot->activate();
        loop = std::make_unique<ControlLoop>(options.believed, model,
            control::controlSettingsFromDescription(options.believed, options.believed.paperGains),
            std::vector<control::Estimator*>{&estimator},
            safety::defaultSupervisorSettings(options.believed), scenario.trajectory, period);
    }

    ExperimentOptions options;
    trajectory::Scenario scenario;
    control::ReducedModel model;
    control::RecursiveLeastSquares estimator;
    RealClock twinClock;
    std::unique_ptr<SimRobot> robot;
    std::unique_ptr<ControlLoop> loop;
};

void WorkerWithTwinJitter(benchmark::State& state)
{
    const std::int64_t periodNs = state.range(0) * 1000;
    const double period = static_cast<double>(periodNs) / 1e9;
    const auto runNs = static_cast<std::int64_t>(runSeconds() * 1e9);
    const auto drainPeriodNs = std::int64_t{100'000'000};
    JitterFigures bare, worker;
    RealtimeReport granted;
    std::uint64_t lost = 0;
    std::string supervisor;
    std::array<telemetry::Sample, 512> batch{};
    std::array<Event, 64> events{};
    for (auto _ : state) {
        bare = bareLoop(periodNs, runNs);

        TwinRig rig(period);
        RealClock clock;
        WorkerSettings settings;
        settings.periodSeconds = period;
        Worker w(*rig.robot, clock, *rig.loop, settings);
        Command start;
        start.type = CommandType::Start;
        if (!w.commands().push(start)) {
            throw std::logic_error("the worker's command ring refused the start");
        }
        granted = w.start(realtimeOptions());
        const std::int64_t end = clock.nowNs() + runNs;
        for (std::int64_t now = clock.nowNs(); now < end; now = clock.nowNs()) {
            clock.sleepUntilNs(now + drainPeriodNs);
            while (w.guiSamples().popInto(batch) == batch.size()) { }
            while (w.recordedSamples().popInto(batch) == batch.size()) { }
            w.events().popInto(events);
        }
        w.stop();
        lost = w.samplesLost();
        const safety::SafetyState s = rig.loop->supervisor().state();
        // Under load the bare loop misses deadlines too; several in a row are the supervisor's
        // fault.
        supervisor = s == safety::SafetyState::Fault
            ? std::string(", supervisor fault ") +
                safety::safetyFaultName(rig.loop->supervisor().fault())
            : std::string(", supervisor ") + safety::safetyStateName(s);
        worker = figures(w.statistics());
    }
    state.counters["bare_p50_us"] = bare.p50;
    state.counters["bare_p99_us"] = bare.p99;
    state.counters["bare_max_us"] = bare.max;
    state.counters["bare_missed"] = bare.missed;
    state.counters["twin_p50_us"] = worker.p50;
    state.counters["twin_p99_us"] = worker.p99;
    state.counters["twin_max_us"] = worker.max;
    state.counters["twin_missed"] = worker.missed;
    state.counters["twin_ticks"] = worker.ticks;
    state.counters["p50_ratio"] = bare.p50 > 0.0 ? worker.p50 / bare.p50 : 0.0;
    state.counters["p99_ratio"] = bare.p99 > 0.0 ? worker.p99 / bare.p99 : 0.0;
    state.counters["max_ratio"] = bare.max > 0.0 ? worker.max / bare.max : 0.0;
    state.counters["samples_lost"] = static_cast<double>(lost);
    state.counters["fifo"] = granted.fifo ? 1.0 : 0.0;
    state.SetLabel(
        std::string("kernel ") + kernelPreemptionName(granted.kernel.preemption) + supervisor);
}

BENCHMARK(ExperimentSpeed)
    ->ArgNames({"controller", "integrator"})
    ->Args({0, static_cast<int>(SimIntegrator::RungeKutta4)})
    ->Args({0, static_cast<int>(SimIntegrator::Heun)})
    ->Args({1, static_cast<int>(SimIntegrator::Heun)})
    ->Args({2, static_cast<int>(SimIntegrator::Heun)})
    ->Args({3, static_cast<int>(SimIntegrator::Heun)})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(WorkerWithTwinJitter)
    ->Arg(10'000)
    ->Arg(1'000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

} // namespace
