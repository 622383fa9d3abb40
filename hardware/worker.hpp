#pragma once

// The real-time worker loop of architecture.md ("Threads and the path of one sample"), generic over
// what a tick computes: commands in -> RobotIo::read -> tick handler (the controller, estimator and
// supervisor later; computes tau) -> RobotIo::write -> heartbeat -> publish the Sample into the GUI
// and recording rings -> loop statistics -> sleep to the next absolute deadline. The same code runs
// on a real clock in its own thread and on a virtual clock in the caller's thread (runTicks).
// Nothing on the tick path allocates, locks, logs, throws or does I/O.

#include "core/model/coordinates.hpp"
#include "core/telemetry/sample.hpp"
#include "hardware/clock.hpp"
#include "hardware/command.hpp"
#include "hardware/event.hpp"
#include "hardware/loop_statistics.hpp"
#include "hardware/realtime_thread.hpp"
#include "hardware/robot_io.hpp"
#include "hardware/spsc_ring.hpp"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

namespace genu::hardware {

inline constexpr std::size_t kMaxCommandsPerTick = 16; // more wait for the next tick
inline constexpr std::size_t kMaxEventsPerTick = 8;    // a handler's events per tick

// Faults the worker latches (bits of Worker::faults() and TickInput::faults) until an Acknowledge
// command finds their cause gone; the command reaches the handler in the same tick. Late ticks
// are not one of them: what a stall leads to is the supervisor's stall policy (one policy).
enum WorkerFault : std::uint32_t {
    kWorkerFaultRobot = 1u << 1,     // the backend reported a fault
    kWorkerFaultRecording = 1u << 2, // a sample could not be recorded
};

// A machine stall on demand (genu-cli --fault stall-MS): at the first tick released at or after
// `at` (s since begin()), the worker does not run for `durationSeconds`, as if the kernel had not
// scheduled it. On the virtual clock the clock jumps; on the real one the thread sleeps.
struct InjectedStall {
    double at = 0.0;
    double durationSeconds = 0.0;
};
inline constexpr std::size_t kMaxInjectedStalls = 16;

struct WorkerSettings {
    double periodSeconds = 0.01;    // control period: 100 Hz default, down to 0.001 (1 kHz)
    double recordingSeconds = 60.0; // the recording ring holds at least this long
    // No more free space than this in the recording ring asks for a controlled hold (the alarm),
    // so that the hold itself is still recorded; twice this much free again lifts the request.
    double holdMarginSeconds = 5.0;
    std::size_t guiRingCapacity = 1024; // the plot is a view: drops are counted, not alarmed
    std::size_t commandRingCapacity = 64;
    std::size_t eventRingCapacity = 256;
    // Low-priority events (stage changes, acknowledgements) are not queued into the last quarter
    // of the events ring: a GUI that lags loses those, never an alarm.
    std::array<InjectedStall, kMaxInjectedStalls> stalls{}; // the first stallCount, by time
    std::size_t stallCount = 0;
};

// What the handler gets each tick.
struct TickInput {
    std::uint64_t tick = 0;
    double t = 0.0;  // s since begin(), from the tick's release time
    double dt = 0.0; // measured time since the previous tick started (s); the period on tick 0
    RobotReading reading;
    std::span<const Command> commands; // arrived since the previous tick, oldest first
    // The recording ring is nearly full: bring the exercise to a controlled hold.
    bool holdRequested = false;
    std::uint32_t faults = 0; // WorkerFault bits latched so far
};

// What the handler produces. The worker fills sample.tick, t, q and tau and ORs its flags in; the
// handler fills the rest of the sample.
class TickOutput {
public:
    model::ActuatorVector tau = model::ActuatorVector::Zero(); // commanded forces (N)
    // The drives must go off now (the backend's onError(): zero force, brakes), for a fault the
    // backend itself has not seen (a counter found frozen).
    bool disableDrives = false;
    std::int64_t disableReason = 0; // what turned them off (the supervisor's SafetyFault)
    // The brakes hold the platform this tick (the supervisor's standstill in a hold).
    bool brakesApplied = false;
    telemetry::Sample sample;

    // Queues an event for the GUI with the code's default priority; false when this tick already
    // raised kMaxEventsPerTick.
    // Thread: real-time (no alloc, no lock, no throw).
    bool raise(EventCode code, std::int64_t value = 0, std::uint32_t sequence = 0) noexcept
    {
        return raise(code, defaultPriority(code), value, sequence);
    }
    // Thread: real-time (no alloc, no lock, no throw).
    bool raise(EventCode code, EventPriority priority, std::int64_t value,
        std::uint32_t sequence) noexcept;

    std::span<const Event> events() const noexcept { return {events_.data(), eventCount_}; }
    // Thread: real-time (no alloc, no lock, no throw).
    void reset(std::uint64_t tick, double t) noexcept;

private:
    std::array<Event, kMaxEventsPerTick> events_{};
    std::size_t eventCount_ = 0;
};

class TickHandler {
public:
    virtual ~TickHandler() = default;
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void onTick(const TickInput& input, TickOutput& output) noexcept = 0;
};

// A handler from a callable void(const TickInput&, TickOutput&) noexcept (tests, benchmarks).
template <typename Function> class TickFunction final : public TickHandler {
public:
    explicit TickFunction(Function function) : function_(std::move(function)) { }
    void onTick(const TickInput& input, TickOutput& output) noexcept override
    {
        function_(input, output);
    }

private:
    Function function_;
};

class Worker {
public:
    // Allocates every ring; the robot must be configured for settings.periodSeconds and activated
    // by the caller. Throws std::invalid_argument on bad settings. robot, clock and handler outlive
    // the worker.
    Worker(RobotIo& robot, Clock& clock, TickHandler& handler, const WorkerSettings& settings = {});
    ~Worker();
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;

    // The other end of each channel (the worker holds this one): one producer and one consumer
    // thread each.
    RingProducer<Command> commands() noexcept { return RingProducer<Command>(commands_); } // GUI ->
    RingConsumer<telemetry::Sample> guiSamples() noexcept                                  // -> GUI
    {
        return RingConsumer<telemetry::Sample>(gui_);
    }
    RingConsumer<telemetry::Sample> recordedSamples() noexcept // -> recorder
    {
        return RingConsumer<telemetry::Sample>(recorded_);
    }
    RingConsumer<Event> events() noexcept { return RingConsumer<Event>(events_); } // -> GUI

    // Headless runs: tick 0 is released now; statistics and counters restart.
    // Thread: real-time (no alloc, no lock, no throw).
    void begin() noexcept;
    // n ticks, each: sleep to its release, then the tick. The worker thread runs this too.
    // Thread: real-time (no alloc, no lock, no throw).
    void runTicks(std::uint64_t n) noexcept;

    // Runs begin() and then ticks on a real-time thread until stop(). The clock should be a
    // RealClock. Throws what RealtimeThread::start throws.
    RealtimeReport start(const RealtimeOptions& options);
    // Ends the loop after the current tick and waits for it; nothing when it does not run.
    void stop() noexcept;

    // Any thread.
    std::uint64_t ticks() const noexcept { return tickCount_.load(std::memory_order_acquire); }
    std::uint32_t faults() const noexcept { return faults_.load(std::memory_order_acquire); }
    std::uint64_t samplesLost() const noexcept
    {
        return samplesLost_.load(std::memory_order_acquire);
    }
    // Events the GUI never got: refused by a full ring, or low-priority ones kept out of its
    // reserve.
    std::uint64_t eventsDropped() const noexcept
    {
        return eventsDropped_.load(std::memory_order_acquire);
    }

    // The worker thread's own: read after stop(), or between runTicks() calls.
    const LoopStatistics& statistics() const noexcept { return statistics_; }
    bool holdRequested() const noexcept { return holdRequested_; }
    std::int64_t periodNs() const noexcept { return periodNs_; }
    std::size_t holdMarginSlots() const noexcept { return holdMarginSlots_; }

private:
    void tick() noexcept;
    void latch(WorkerFault fault, EventCode code, std::int64_t value) noexcept;
    // CommandType::Acknowledge: the latches whose cause has gone.
    void clearFaults(const RobotReading& reading) noexcept;
    void publish(EventCode code, std::int64_t value, std::uint32_t sequence = 0) noexcept;
    void push(const Event& event) noexcept;

    RobotIo& robot_;
    Clock& clock_;
    TickHandler& handler_;
    const WorkerSettings settings_;
    const std::int64_t periodNs_;
    const std::size_t holdMarginSlots_;

    SpscRing<Command> commands_;
    SpscRing<telemetry::Sample> gui_;
    SpscRing<telemetry::Sample> recorded_;
    SpscRing<Event> events_;
    const std::size_t eventReserveSlots_;

    // Per-tick work buffers, preallocated with the worker.
    std::array<Command, kMaxCommandsPerTick> commandBuffer_{};
    TickOutput output_;
    LoopStatistics statistics_;

    std::int64_t beginNs_ = 0;
    std::int64_t releaseNs_ = 0;
    std::int64_t previousStartNs_ = 0;
    std::uint64_t tick_ = 0;
    std::size_t nextStall_ = 0;
    bool heartbeat_ = false;
    bool holdRequested_ = false;
    bool recordingFailing_ = false;

    std::atomic<std::uint64_t> tickCount_{0};
    std::atomic<std::uint32_t> faults_{0};
    std::atomic<std::uint64_t> samplesLost_{0};
    std::atomic<std::uint64_t> eventsDropped_{0};
    std::atomic<bool> stopRequested_{false};
    RealtimeThread thread_;
};

} // namespace genu::hardware
