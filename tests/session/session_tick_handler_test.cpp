// The whole session tick, allocation-free on the worker's own thread (README "The worker's tick";
// architecture.md "Threads and the path of one sample"): a live session's objects
// (live_session.hpp), the Worker started on its real-time thread on the real clock, driven through
// every command and every state of the safety supervisor. What is measured is the thread's own
// count of allocations between the starts of consecutive ticks, so a tick's whole cycle is covered:
// commands, read, handler, write, rings, statistics and the sleep to the next release.
//
// The checks are about correctness, never wall time: each wait has a generous timeout and only
// says which state was not reached.

#include "tests/session/live_session.hpp"

#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using namespace genu;
using hardware::CommandType;
using hardware::EventCode;
using safety::SafetyState;
using test::LiveSession;
using test::TickExtra;
using test::TickMode;

TEST(SessionTickHandler, WholeTickAllocatesNothingOnTheWorkerThreadThroughEveryCommandAndState)
{
    ASSERT_NE(test::allocationCounting(), test::AllocationCounting::Unavailable);
    LiveSession live(TickExtra::None);
    live.start();
    // Visited rather than current: the knock may already have stopped it.
    ASSERT_TRUE(live.waitUntil([&] { return live.states().visited(SafetyState::Running); }))
        << live.history();

    // Named while it ticks, as the kernel (and so top -H and perf) sees it.
    EXPECT_EQ(test::threadName(live.counting().threadId()), "genu-rt");

    // The knock trips a limit; acknowledged once its cause has gone, the robot holds where it
    // stopped.
    ASSERT_TRUE(live.waitFor(SafetyState::Fault)) << live.history();
    ASSERT_TRUE(live.waitUntil([&] { return live.twinTimeAfterKnock() > 1.0 && live.atRest(); }))
        << live.history();
    live.send(CommandType::Acknowledge);
    ASSERT_TRUE(live.waitFor(SafetyState::Held)) << live.history();
    live.send(CommandType::Resume);
    ASSERT_TRUE(live.waitFor(SafetyState::Running)) << live.history();

    // While the path runs: new gains, and control handed to each estimator in turn.
    Eigen::Vector4d kp = 1.2 * live.robot().paperGains.kp;
    Eigen::Vector4d kd = 1.2 * live.robot().paperGains.kd;
    live.send(CommandType::SetGains, [&](hardware::Command& c) {
        for (int j = 0; j < 4; ++j) {
            c.kp[static_cast<std::size_t>(j)] = kp[j];
            c.kd[static_cast<std::size_t>(j)] = kd[j];
        }
    });
    for (const std::int32_t index : {1, 2, 3, 0}) {
        live.send(CommandType::SwitchEstimator, [&](hardware::Command& c) { c.estimator = index; });
    }
    const std::uint32_t switched = live.lastSequence();
    ASSERT_TRUE(live.waitUntil([&] { return live.received(switched); }));

    live.send(CommandType::Pause);
    ASSERT_TRUE(live.waitFor(SafetyState::Paused)) << live.history();
    live.send(CommandType::ResetEstimate); // allowed while holding
    ASSERT_TRUE(live.waitForEvent(EventCode::EstimateReset));
    live.send(CommandType::Resume);
    ASSERT_TRUE(live.waitFor(SafetyState::Running)) << live.history();
    live.send(CommandType::Stop);
    ASSERT_TRUE(live.waitFor(SafetyState::Stopped)) << live.history();

    // Again from the start of the path, then an emergency stop, acknowledged, and resumed to the
    // end.
    live.send(CommandType::Start);
    ASSERT_TRUE(live.waitFor(SafetyState::Running)) << live.history();
    live.send(CommandType::EmergencyStop);
    ASSERT_TRUE(live.waitFor(SafetyState::EmergencyStopped)) << live.history();
    live.send(CommandType::Acknowledge);
    ASSERT_TRUE(live.waitFor(SafetyState::Held)) << live.history();
    live.send(CommandType::SwitchEstimator, [](hardware::Command& c) { c.estimator = 3; });
    live.send(CommandType::Resume);
    ASSERT_TRUE(live.waitFor(SafetyState::Completed)) << live.history();
    live.stop();

    for (const SafetyState s : {SafetyState::Transferring, SafetyState::Running,
             SafetyState::Pausing, SafetyState::Paused, SafetyState::Stopping, SafetyState::Stopped,
             SafetyState::EmergencyStopping, SafetyState::EmergencyStopped, SafetyState::Fault,
             SafetyState::Held, SafetyState::Completed}) {
        EXPECT_TRUE(live.states().visited(s)) << "never in " << safety::safetyStateName(s);
    }
    // Every command reached the worker and none was refused in the state it was sent in.
    for (std::uint32_t sequence = 1; sequence <= live.lastSequence(); ++sequence) {
        EXPECT_TRUE(live.received(sequence)) << "command #" << sequence;
    }
    EXPECT_EQ(live.count(EventCode::CommandRefused), 0u);
    EXPECT_TRUE(live.raised(EventCode::SafetyLimit));
    EXPECT_EQ(live.count(EventCode::Acknowledged), 2u);
    EXPECT_EQ(live.count(EventCode::EstimateReset), 1u);
    EXPECT_EQ(
        live.loop().controller().estimator().kind(), control::EstimatorKind::Fixed); // index 3
    EXPECT_TRUE(live.loop().controller().currentKp().isApprox(kp));
    EXPECT_TRUE(live.loop().controller().currentKd().isApprox(kd));
    EXPECT_EQ(live.worker().samplesLost(), 0u);
    EXPECT_EQ(live.worker().eventsDropped(), 0u);
    EXPECT_EQ(live.recorded(), live.worker().ticks());

    // The claim itself: not one allocation on the worker's thread in any tick after the first few.
    EXPECT_GT(live.counting().measuredTicks(), 100u);
    EXPECT_EQ(live.counting().allocations(), 0u)
        << "over " << live.counting().measuredTicks() << " ticks";
}

TEST(SessionTickHandler, TheDurationStopComesFromTheTickItselfAllocationFree)
{
    // --duration: the handler stops the session on the worker's own tick (no second producer on
    // the command ring), says so in an event, and allocates nothing doing it.
    ASSERT_NE(test::allocationCounting(), test::AllocationCounting::Unavailable);
    LiveSession live(TickExtra::None);
    live.handler().stopAt(0.8); // on the path, and stopped before the fixture's knock at 1.5 s
    live.start();
    ASSERT_TRUE(live.waitUntil([&] { return live.states().visited(SafetyState::Stopped); }))
        << live.history();
    live.stop();
    EXPECT_TRUE(live.states().visited(SafetyState::Stopping));
    EXPECT_EQ(live.count(EventCode::CommandReceived), 2u) << "start, and the duration's stop";
    EXPECT_EQ(live.lastSequence(), 1u) << "only the start came through the ring";
    EXPECT_GT(live.counting().measuredTicks(), 100u);
    EXPECT_EQ(live.counting().allocations(), 0u)
        << "over " << live.counting().measuredTicks() << " ticks";
}

TEST(SessionTickHandler, AnIsokineticTickAllocatesNothingEither)
{
    // The guidance's rate and shaping, the player's centre cap, the measured pose rate and the
    // load range's metrics, on the worker's thread.
    ASSERT_NE(test::allocationCounting(), test::AllocationCounting::Unavailable);
    LiveSession live(TickExtra::None, TickMode::Isokinetic);
    live.handler().stopAt(1.2); // before the fixture's knock at 1.5 s
    live.start();
    ASSERT_TRUE(live.waitUntil([&] { return live.states().visited(SafetyState::Stopped); }))
        << live.history();
    live.stop();
    ASSERT_TRUE(live.loop().supervisor().guidance().isokinetic());
    EXPECT_DOUBLE_EQ(live.handler().metrics().isokinetic.setSpeed(), test::kIsokineticSpeed);
    EXPECT_GT(live.counting().measuredTicks(), 100u);
    EXPECT_EQ(live.counting().allocations(), 0u)
        << "over " << live.counting().measuredTicks() << " ticks";
}

TEST(SessionTickHandler, TickMeasurementCountsAnAllocationInsideTheTick)
{
    ASSERT_NE(test::allocationCounting(), test::AllocationCounting::Unavailable);
    LiveSession live(TickExtra::Allocate);
    live.start();
    ASSERT_TRUE(live.waitUntil([&] { return live.counting().measuredTicks() >= 20; }));
    live.stop();
    EXPECT_GE(live.counting().allocations(),
        live.counting().measuredTicks()); // one vector per tick at least
}

} // namespace
