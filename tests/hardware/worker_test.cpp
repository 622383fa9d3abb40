#include "hardware/worker.hpp"

#include "hardware/replay_robot.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace {

using namespace genu::hardware;
using genu::model::ActuatorVector;
using genu::telemetry::Sample;

constexpr std::int64_t kPeriodNs = 10'000'000; // 100 Hz

// A robot whose q_ind is 1 mm per read plus the last force / 1000, so that a test sees what was
// read and written; it reports a fault from a chosen read on.
class FakeRobot final : public RobotIo {
public:
    void configure(double) override { }
    void activate() override { }
    void deactivate() noexcept override { }
    RobotReading read() noexcept override
    {
        RobotReading reading;
        reading.q =
            ActuatorVector::Constant(1e-3 * static_cast<double>(reads)) + lastForce / 1000.0;
        reading.status = reads >= faultFromRead ? RobotStatus::Faulted : RobotStatus::Ok;
        reading.fault = reads >= faultFromRead ? RobotFault::DriveFault : RobotFault::None;
        ++reads;
        return reading;
    }
    void write(const ActuatorVector& tau) noexcept override
    {
        lastForce = tau;
        ++writes;
    }
    void setHeartbeat(bool high) noexcept override
    {
        toggles += high != heartbeat ? 1 : 0;
        heartbeat = high;
    }
    void setBrakes(bool applied) noexcept override { brakes = applied; }
    void onError() noexcept override { ++errors; }
    RobotFault fault() const noexcept override { return RobotFault::None; }

    std::uint64_t faultFromRead = ~std::uint64_t{0};
    std::uint64_t reads = 0;
    bool brakes = false;
    std::uint64_t writes = 0;
    std::uint64_t toggles = 0;
    std::uint64_t errors = 0;
    bool heartbeat = false;
    ActuatorVector lastForce = ActuatorVector::Zero();
};

// Commands tau = -100 (q - 0.01) and counts what it saw; tests add behaviour through hooks.
struct RecordingHandler final : TickHandler {
    void onTick(const TickInput& input, TickOutput& output) noexcept override
    {
        ++ticks;
        lastInput = input;
        for (const Command& command : input.commands) {
            if (command.type == CommandType::EmergencyStop) {
                emergencyStopTick = input.tick;
            }
        }
        output.tau = -100.0 * (input.reading.q - ActuatorVector::Constant(0.01));
        output.sample.stage = static_cast<std::int32_t>(input.tick % 3);
        if (input.tick % 3 == 0) {
            output.raise(EventCode::StageChanged, output.sample.stage);
        }
        holdSeen = holdSeen || input.holdRequested;
        output.brakesApplied = input.tick >= brakeFrom;
        if (clock != nullptr && input.tick >= lateFrom && input.tick < lateUntil) {
            clock->advanceNs(lateByNs);
        }
    }

    std::uint64_t ticks = 0;
    TickInput lastInput;
    std::uint64_t emergencyStopTick = ~std::uint64_t{0};
    bool holdSeen = false;
    VirtualClock* clock = nullptr;
    std::uint64_t lateFrom = 0;
    std::uint64_t lateUntil = 0;
    std::int64_t lateByNs = 0;
    std::uint64_t brakeFrom = ~std::uint64_t{0}; // the handler asks for the brakes from this tick
};

std::vector<Sample> drainAll(RingConsumer<Sample> ring)
{
    std::vector<Sample> samples;
    Sample sample;
    while (ring.pop(sample)) {
        samples.push_back(sample);
    }
    return samples;
}

// Ticks [from, until) of HANDLER take lateByNs longer on CLOCK.
void delayTicks(RecordingHandler& handler, VirtualClock& clock, std::uint64_t from,
    std::uint64_t until, std::int64_t lateByNs)
{
    handler.clock = &clock;
    handler.lateFrom = from;
    handler.lateUntil = until;
    handler.lateByNs = lateByNs;
}

// Drains the ring; keeps the events of CODE, oldest first.
std::vector<Event> eventsOf(RingConsumer<Event> ring, EventCode code)
{
    std::vector<Event> events;
    Event event;
    while (ring.pop(event)) {
        if (event.code == code) {
            events.push_back(event);
        }
    }
    return events;
}

TEST(Worker, RunsTicksOnTheVirtualClockAtExactlyThePeriod)
{
    FakeRobot robot;
    VirtualClock clock(5'000'000);
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(50);

    EXPECT_EQ(worker.ticks(), 50u);
    EXPECT_EQ(handler.ticks, 50u);
    EXPECT_EQ(robot.reads, 50u);
    EXPECT_EQ(robot.writes, 50u);
    EXPECT_EQ(robot.toggles, 50u);
    EXPECT_EQ(clock.nowNs(), 5'000'000 + 49 * kPeriodNs);
    EXPECT_DOUBLE_EQ(handler.lastInput.t, 0.49);
    EXPECT_DOUBLE_EQ(handler.lastInput.dt, 0.01);
    EXPECT_EQ(worker.statistics().ticks(), 50u);
    EXPECT_EQ(worker.statistics().missedDeadlines(), 0u);
    EXPECT_EQ(worker.statistics().periodJitter().maxNs(), 0);
    EXPECT_EQ(worker.faults(), 0u);

    const auto gui = drainAll(worker.guiSamples());
    const auto recorded = drainAll(worker.recordedSamples());
    ASSERT_EQ(gui.size(), 50u);
    ASSERT_EQ(recorded.size(), 50u);
    for (std::size_t k = 0; k < recorded.size(); ++k) {
        EXPECT_EQ(recorded[k].tick, k);
        EXPECT_DOUBLE_EQ(recorded[k].t, 0.01 * static_cast<double>(k));
        EXPECT_EQ(recorded[k].stage, static_cast<std::int32_t>(k % 3));
        EXPECT_EQ(recorded[k].flags, 0u);
        EXPECT_EQ(gui[k].tick, k);
    }
    // The sample carries what was read and what was written in that tick.
    EXPECT_DOUBLE_EQ(recorded[1].q[0], 1e-3 + recorded[0].tau[0] / 1000.0);
    EXPECT_DOUBLE_EQ(recorded[1].tau[2], -100.0 * (recorded[1].q[2] - 0.01));
}

TEST(Worker, TwoRunsOnTheVirtualClockPublishTheSameSamples)
{
    auto run = [] {
        FakeRobot robot;
        VirtualClock clock;
        RecordingHandler handler;
        Worker worker(robot, clock, handler);
        worker.begin();
        worker.runTicks(200);
        return drainAll(worker.recordedSamples());
    };
    const auto first = run();
    const auto second = run();
    ASSERT_EQ(first.size(), 200u);
    ASSERT_EQ(second.size(), 200u);
    for (std::size_t k = 0; k < first.size(); ++k) {
        EXPECT_EQ(first[k].q, second[k].q);
        EXPECT_EQ(first[k].tau, second[k].tau);
        EXPECT_EQ(first[k].t, second[k].t);
    }
}

TEST(Worker, EmergencyStopCommandReachesTheVeryNextTick)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(7);
    Command command;
    command.type = CommandType::EmergencyStop;
    command.sequence = 42;
    ASSERT_TRUE(worker.commands().push(command));
    worker.runTicks(1);
    EXPECT_EQ(handler.emergencyStopTick, 7u);
    ASSERT_EQ(handler.lastInput.commands.size(), 1u);
    worker.runTicks(1);
    EXPECT_TRUE(handler.lastInput.commands.empty());

    const std::vector<Event> received = eventsOf(worker.events(), EventCode::CommandReceived);
    ASSERT_FALSE(received.empty());
    for (const Event& event : received) {
        EXPECT_EQ(event.sequence, 42u);
        EXPECT_EQ(event.tick, 7u);
        EXPECT_EQ(event.value, static_cast<std::int64_t>(CommandType::EmergencyStop));
    }
}

TEST(Worker, HandsCommandsOverInOrderAndKeepsTheExcessForTheNextTick)
{
    FakeRobot robot;
    VirtualClock clock;
    std::vector<std::uint32_t> seen;
    std::vector<std::uint64_t> seenTick;
    seen.reserve(64);
    seenTick.reserve(64);
    auto record = [&](const TickInput& input, TickOutput&) noexcept {
        for (const Command& command : input.commands) {
            seen.push_back(command.sequence);
            seenTick.push_back(input.tick);
        }
    };
    TickFunction<decltype(record)> handler(record);
    Worker worker(robot, clock, handler);
    worker.begin();
    for (std::uint32_t i = 1; i <= kMaxCommandsPerTick + 3; ++i) {
        Command command;
        command.type = i % 2 == 0 ? CommandType::Pause : CommandType::Resume;
        command.sequence = i;
        ASSERT_TRUE(worker.commands().push(command));
    }
    worker.runTicks(2);
    ASSERT_EQ(seen.size(), kMaxCommandsPerTick + 3);
    for (std::size_t i = 0; i < seen.size(); ++i) {
        EXPECT_EQ(seen[i], i + 1);
        EXPECT_EQ(seenTick[i], i < kMaxCommandsPerTick ? 0u : 1u);
    }
}

TEST(Worker, ReplaysARecordingThroughTheWholeTickPath)
{
    std::vector<ActuatorVector> rows;
    for (int k = 0; k < 30; ++k) {
        rows.push_back(ActuatorVector(0.30 + 1e-4 * k, 0.31, 0.32 - 1e-4 * k, 0.60));
    }
    ReplayRobot robot(rows, 0.01, rows.size());
    robot.configure(0.01);
    robot.activate();
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(rows.size());
    const auto samples = drainAll(worker.recordedSamples());
    ASSERT_EQ(samples.size(), rows.size());
    ASSERT_EQ(robot.forceLog().size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        for (std::size_t i = 0; i < 4; ++i) {
            const auto row = static_cast<Eigen::Index>(i);
            EXPECT_EQ(samples[k].q[i], rows[k][row]);
            EXPECT_EQ(samples[k].tau[i], robot.forceLog()[k][row]);
        }
    }
    EXPECT_EQ(robot.heartbeatToggles(), rows.size());
    worker.runTicks(1);
    EXPECT_EQ(handler.lastInput.reading.status, RobotStatus::EndOfData);
}

TEST(Worker, PassesTheHandlersEventsOnWithTheirTick)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(7);
    std::vector<std::uint64_t> stageTicks;
    for (const Event& event : eventsOf(worker.events(), EventCode::StageChanged)) {
        stageTicks.push_back(event.tick);
        EXPECT_EQ(event.priority, EventPriority::Low);
    }
    EXPECT_EQ(stageTicks, (std::vector<std::uint64_t>{0, 3, 6}));
}

TEST(Worker, LateTicksAreFlaggedAndCountedButLatchNothing)
{
    // What a stall leads to is the supervisor's stall policy: the worker only measures it.
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    delayTicks(handler, clock, 5, 8, kPeriodNs * 12 / 10);
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(12);
    EXPECT_EQ(worker.statistics().missedDeadlines(), 3u);
    EXPECT_EQ(worker.statistics().maxConsecutiveMisses(), 3u);
    EXPECT_EQ(worker.faults(), 0u);
    const auto samples = drainAll(worker.recordedSamples());
    ASSERT_EQ(samples.size(), 12u);
    EXPECT_NE(samples[5].flags & genu::telemetry::kFlagDeadlineMissed, 0u);
    EXPECT_EQ(samples[8].flags & genu::telemetry::kFlagDeadlineMissed, 0u);
    EXPECT_EQ(samples[7].flags & genu::telemetry::kFlagFault, 0u);
}

TEST(Worker, AnInjectedStallStopsTheLoopForItsLengthAndCountsItByElapsedTime)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    WorkerSettings settings;
    settings.stalls[0] = {0.05, 0.2};
    settings.stallCount = 1;
    Worker worker(robot, clock, handler, settings);
    worker.begin();
    worker.runTicks(10);
    const auto samples = drainAll(worker.recordedSamples());
    ASSERT_EQ(samples.size(), 10u);
    // Tick 5 (released at 50 ms) started 200 ms late: the handler saw the gap, and the 20 periods
    // it lasted are 20 missed deadlines (the late tick and 19 releases given up).
    EXPECT_NEAR(samples[5].t, 0.05, 1e-12);
    EXPECT_NEAR(samples[6].t, 0.25, 1e-12);
    EXPECT_EQ(worker.statistics().missedDeadlines(), 20u);
    EXPECT_EQ(worker.statistics().skippedReleases(), 19u);
    EXPECT_EQ(worker.faults(), 0u);
    settings.stalls[1] = {0.01, 0.1}; // out of order
    settings.stallCount = 2;
    EXPECT_THROW(Worker(robot, clock, handler, settings), std::invalid_argument);
}

TEST(Worker, ATickLongerThanTwoPeriodsSkipsThePassedReleases)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    delayTicks(handler, clock, 3, 4, kPeriodNs * 35 / 10);
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(6);
    // Tick 3 ends at 6.5 T: releases 4 and 5 passed, tick 4 runs at once for release 6.
    EXPECT_EQ(worker.statistics().skippedReleases(), 2u);
    EXPECT_EQ(worker.faults(), 0u);
    const auto samples = drainAll(worker.recordedSamples());
    ASSERT_EQ(samples.size(), 6u);
    EXPECT_DOUBLE_EQ(samples[4].t, 0.06);
    EXPECT_DOUBLE_EQ(samples[5].t, 0.07);
    // Tick 3 missed and so did the two releases given up; tick 4 started 0.5 T after its
    // (re-aligned) release and met its deadline.
    EXPECT_EQ(worker.statistics().missedDeadlines(), 3u);
    EXPECT_EQ(worker.statistics().overruns(), 1u);
}

TEST(Worker, ARecordingBacklogRaisesAnAlarmAndAsksForAHoldBeforeAnySampleIsLost)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    const std::size_t capacity = worker.recordedSamples().capacity();
    const std::size_t margin = worker.holdMarginSlots();
    EXPECT_GE(capacity, 6000u); // >= 60 s at 100 Hz
    EXPECT_EQ(margin, 500u);    // 5 s
    worker.begin();
    // The recorder stalls: the hold is asked for while a margin is still free.
    worker.runTicks(capacity - margin);
    EXPECT_FALSE(handler.holdSeen);
    worker.runTicks(1);
    EXPECT_TRUE(handler.holdSeen);
    EXPECT_TRUE(worker.holdRequested());
    EXPECT_EQ(worker.samplesLost(), 0u);
    EXPECT_EQ(worker.faults(), 0u);

    const std::vector<Event> backlogAlarms = eventsOf(worker.events(), EventCode::RecordingBacklog);
    ASSERT_EQ(backlogAlarms.size(), 1u);
    EXPECT_EQ(backlogAlarms[0].priority, EventPriority::Medium);
    EXPECT_EQ(backlogAlarms[0].tick, capacity - margin);
    // The undrained events ring filled with stage changes; the alarm still found room.
    EXPECT_GT(worker.eventsDropped(), 0u);

    // The recorder catches up: the request is lifted once twice the margin is free.
    std::vector<Sample> batch(capacity);
    std::size_t drained = worker.recordedSamples().popInto(batch);
    EXPECT_EQ(drained, capacity - margin + 1);
    worker.runTicks(1);
    EXPECT_FALSE(worker.holdRequested());
    EXPECT_FALSE(handler.lastInput.holdRequested);
    EXPECT_FALSE(eventsOf(worker.events(), EventCode::RecordingRecovered).empty());
}

TEST(Worker, ASampleThatCannotBeRecordedIsCountedLatchedAndAlarmedOnce)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    const std::size_t capacity = worker.recordedSamples().capacity();
    worker.begin();
    worker.runTicks(capacity + 5);
    EXPECT_EQ(worker.samplesLost(), 5u);
    EXPECT_EQ(worker.recordedSamples().dropped(), 5u);
    EXPECT_NE(worker.faults() & kWorkerFaultRecording, 0u);
    const std::vector<Event> lostAlarms = eventsOf(worker.events(), EventCode::RecordingLost);
    ASSERT_EQ(lostAlarms.size(), 1u);
    EXPECT_EQ(lostAlarms[0].priority, EventPriority::High);
    EXPECT_EQ(lostAlarms[0].value, 1);
}

TEST(Worker, ARobotFaultCallsOnErrorOnceAndIsLatched)
{
    FakeRobot robot;
    robot.faultFromRead = 4;
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(4);
    EXPECT_EQ(robot.errors, 0u);
    worker.runTicks(3);
    EXPECT_EQ(robot.errors, 1u);
    EXPECT_EQ(worker.faults(), kWorkerFaultRobot);
    EXPECT_EQ(handler.lastInput.reading.status, RobotStatus::Faulted);
    const std::vector<Event> robotFaults = eventsOf(worker.events(), EventCode::RobotFault);
    ASSERT_EQ(robotFaults.size(), 1u);
    EXPECT_EQ(robotFaults[0].tick, 4u);
    EXPECT_EQ(robotFaults[0].value, static_cast<std::int64_t>(RobotFault::DriveFault));

    // Acknowledge cannot release it while the robot still reports the fault.
    Command clear;
    clear.type = CommandType::Acknowledge;
    ASSERT_TRUE(worker.commands().push(clear));
    worker.runTicks(1);
    EXPECT_EQ(worker.faults(), kWorkerFaultRobot);
    EXPECT_EQ(robot.errors, 1u);
    robot.faultFromRead = ~std::uint64_t{0};
    ASSERT_TRUE(worker.commands().push(clear));
    worker.runTicks(1);
    EXPECT_EQ(worker.faults(), 0u);
    EXPECT_EQ(handler.lastInput.faults, 0u);
}

// The handler's standstill reaches the backend's brakes in the same tick, every tick.
TEST(Worker, PassesTheHandlersBrakesToTheRobotEveryTick)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    handler.brakeFrom = 5;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(5);
    EXPECT_FALSE(robot.brakes);
    worker.runTicks(1);
    EXPECT_TRUE(robot.brakes);
    handler.brakeFrom = ~std::uint64_t{0};
    worker.runTicks(1);
    EXPECT_FALSE(robot.brakes);
}

TEST(Worker, TicksAllocateNothingAfterBegin)
{
    std::vector<ActuatorVector> rows;
    for (int k = 0; k < 3000; ++k) {
        rows.push_back(ActuatorVector::Constant(0.3 + 1e-5 * k));
    }
    ReplayRobot robot(rows, 0.01, 2000);
    robot.configure(0.01);
    robot.activate();
    VirtualClock clock;
    RecordingHandler handler;
    Worker worker(robot, clock, handler);
    worker.begin();
    worker.runTicks(10);
    Command command;
    command.type = CommandType::SetGains;
    ASSERT_TRUE(worker.commands().push(command));
    std::array<Sample, 64> gui{};
    std::array<Event, 64> events{};
    {
        genu::test::AllocationGuard guard;
        for (int burst = 0; burst < 100; ++burst) {
            worker.runTicks(10);
            worker.guiSamples().popInto(gui);
            worker.events().popInto(events);
        }
        EXPECT_EQ(guard.allocations(), 0u);
    }
    EXPECT_EQ(worker.ticks(), 1010u);
    EXPECT_EQ(robot.writes(), 1010u);
}

TEST(Worker, RunsOnItsOwnThreadOnTheRealClockUntilStopped)
{
    FakeRobot robot;
    RealClock clock;
    RecordingHandler handler;
    WorkerSettings settings;
    settings.periodSeconds = 0.001;
    Worker worker(robot, clock, handler, settings);
    RealtimeOptions options;
    options.memory = MemoryLocking::Leave;
    options.priority = 10;
    worker.start(options);
    while (worker.ticks() < 20) {
        clock.sleepUntilNs(clock.nowNs() + 1'000'000);
    }
    worker.stop();
    const std::uint64_t ticks = worker.ticks();
    EXPECT_GE(ticks, 20u);
    EXPECT_EQ(worker.statistics().ticks(), ticks);
    EXPECT_EQ(robot.writes, ticks);
    const auto samples = drainAll(worker.recordedSamples());
    ASSERT_EQ(samples.size(), ticks);
    EXPECT_EQ(samples.back().tick, ticks - 1);
}

TEST(Worker, RejectsAPeriodOutsideOneMillisecondToOneSecond)
{
    FakeRobot robot;
    VirtualClock clock;
    RecordingHandler handler;
    WorkerSettings settings;
    settings.periodSeconds = 0.0005;
    EXPECT_THROW(Worker(robot, clock, handler, settings), std::invalid_argument);
    settings.periodSeconds = 0.01;
    settings.recordingSeconds = 30.0;
    EXPECT_THROW(Worker(robot, clock, handler, settings), std::invalid_argument);
    settings.recordingSeconds = 60.0;
    settings.stalls[0] = {0.1, -1.0};
    settings.stallCount = 1;
    EXPECT_THROW(Worker(robot, clock, handler, settings), std::invalid_argument);
}

} // namespace
