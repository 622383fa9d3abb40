// The worker loop in real-time mode next to a bare absolute-deadline sleep loop, in the same run,
// at 100 Hz and 1 kHz: period jitter |s_k - s_{k-1} - T| p50/p99/max and missed deadlines for both.
// Each runs 2 s; GENU_BENCH_REALTIME_SECONDS=60 gives the 60 s figures of issue 4.

#include "hardware/clock.hpp"
#include "hardware/loop_statistics.hpp"
#include "hardware/realtime_thread.hpp"
#include "hardware/worker.hpp"
#include "tests/bench/bare_deadline_loop.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

using namespace genu::hardware;

double runSeconds()
{
    const char* text = std::getenv("GENU_BENCH_REALTIME_SECONDS");
    const double seconds = text != nullptr ? std::atof(text) : 0.0;
    return seconds > 0.0 ? seconds : 2.0;
}

RealtimeOptions realtimeOptions()
{
    RealtimeOptions options;
    options.scheduling = Scheduling::Fifo;
    options.priority = 80;
    options.memory = MemoryLocking::LockAll;
    return options;
}

void report(
    benchmark::State& state, const LoopStatistics& statistics, const RealtimeReport& granted)
{
    const auto& jitter = statistics.periodJitter();
    state.counters["ticks"] = static_cast<double>(statistics.ticks());
    state.counters["jitter_p50_us"] = static_cast<double>(jitter.percentileNs(0.50)) / 1e3;
    state.counters["jitter_p99_us"] = static_cast<double>(jitter.percentileNs(0.99)) / 1e3;
    state.counters["jitter_max_us"] = static_cast<double>(jitter.maxNs()) / 1e3;
    state.counters["wake_max_us"] = static_cast<double>(statistics.wakeLatency().maxNs()) / 1e3;
    state.counters["missed"] = static_cast<double>(statistics.missedDeadlines());
    state.counters["max_in_row"] = static_cast<double>(statistics.maxConsecutiveMisses());
    state.counters["skipped"] = static_cast<double>(statistics.skippedReleases());
    state.counters["fifo"] = granted.fifo ? 1.0 : 0.0;
    state.counters["mlocked"] = granted.memoryLocked ? 1.0 : 0.0;
    state.SetLabel(std::string("kernel ") + kernelPreemptionName(granted.kernel.preemption));
}

// The baseline: nothing but the absolute-deadline sleep, on the same kind of thread, re-aligned
// like the worker when it falls more than a period behind, so that both count missed deadlines
// alike.
void BareSleepLoop(benchmark::State& state)
{
    const std::int64_t periodNs = state.range(0) * 1000;
    const auto runNs = static_cast<std::int64_t>(runSeconds() * 1e9);
    LoopStatistics statistics(periodNs);
    RealtimeReport granted;
    for (auto _ : state) {
        statistics.clear();
        granted = genu::bench::runBareDeadlineLoop(statistics, periodNs, runNs, realtimeOptions());
    }
    report(state, statistics, granted);
}

class NullRobot final : public RobotIo {
public:
    void configure(double) override { }
    void activate() override { }
    void deactivate() noexcept override { }
    RobotReading read() noexcept override
    {
        RobotReading reading;
        reading.q = q_;
        reading.status = RobotStatus::Ok;
        return reading;
    }
    void write(const genu::model::ActuatorVector& tau) noexcept override { q_ += 1e-9 * tau; }
    void setHeartbeat(bool) noexcept override { }
    void setBrakes(bool) noexcept override { }
    void onError() noexcept override { }
    RobotFault fault() const noexcept override { return RobotFault::None; }

private:
    genu::model::ActuatorVector q_ = genu::model::ActuatorVector::Constant(0.3);
};

// The whole worker path with a trivial tick (a PD toward a fixed point), the GUI and the recorder
// draining their rings every 100 ms from this thread as they would in the application.
void WorkerLoop(benchmark::State& state)
{
    const std::int64_t periodNs = state.range(0) * 1000;
    const auto drainPeriodNs = std::int64_t{100'000'000};
    const auto runNs = static_cast<std::int64_t>(runSeconds() * 1e9);
    WorkerSettings settings;
    settings.periodSeconds = static_cast<double>(periodNs) / 1e9;
    NullRobot robot;
    RealClock clock;
    auto tick = [](const TickInput& input, TickOutput& output) noexcept {
        output.tau = -1000.0 * (input.reading.q - genu::model::ActuatorVector::Constant(0.3));
    };
    TickFunction<decltype(tick)> handler(tick);
    std::array<genu::telemetry::Sample, 512> batch{};
    std::array<Event, 64> events{};
    RealtimeReport granted;
    std::uint64_t lost = 0;
    std::unique_ptr<Worker> worker;
    for (auto _ : state) {
        worker = std::make_unique<Worker>(robot, clock, handler, settings);
        granted = worker->start(realtimeOptions());
        const std::int64_t end = clock.nowNs() + runNs;
        for (std::int64_t now = clock.nowNs(); now < end; now = clock.nowNs()) {
            clock.sleepUntilNs(now + drainPeriodNs);
            while (worker->guiSamples().popInto(batch) == batch.size()) { }
            while (worker->recordedSamples().popInto(batch) == batch.size()) { }
            worker->events().popInto(events);
        }
        worker->stop();
        lost = worker->samplesLost();
    }
    report(state, worker->statistics(), granted);
    state.counters["samples_lost"] = static_cast<double>(lost);
}

BENCHMARK(BareSleepLoop)
    ->Arg(10'000)
    ->Arg(1'000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(WorkerLoop)
    ->Arg(10'000)
    ->Arg(1'000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

} // namespace
