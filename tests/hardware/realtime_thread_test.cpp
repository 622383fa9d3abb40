#include "hardware/realtime_thread.hpp"

#include "hardware/thread_name.hpp"

#include <gtest/gtest.h>

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <string>

namespace {

using genu::hardware::KernelPreemption;
using genu::hardware::kernelPreemptionFrom;
using genu::hardware::MemoryLocking;
using genu::hardware::RealtimeOptions;
using genu::hardware::RealtimeThread;
using genu::hardware::Scheduling;

TEST(KernelPreemption, ReadsTheKindFromUnameAndSysKernelRealtime)
{
    EXPECT_EQ(
        kernelPreemptionFrom("#1 SMP PREEMPT_RT Debian 6.1.69-1", ""), KernelPreemption::Realtime);
    EXPECT_EQ(kernelPreemptionFrom("#1 SMP PREEMPT_DYNAMIC Debian 6.1.69-1", "1"),
        KernelPreemption::Realtime);
    EXPECT_EQ(kernelPreemptionFrom("#1 SMP PREEMPT_DYNAMIC Debian 6.1.69-1", ""),
        KernelPreemption::Dynamic);
    EXPECT_EQ(kernelPreemptionFrom("#1 SMP PREEMPT Tue", ""), KernelPreemption::Preemptible);
    EXPECT_EQ(kernelPreemptionFrom("#1 SMP Tue", "0"), KernelPreemption::None);
}

TEST(RealtimeThread, ReportsTheSchedulingTheThreadActuallyRunsWith)
{
    RealtimeThread thread;
    std::atomic<int> policy{-1};
    std::atomic<int> priority{-1};
    RealtimeOptions options;
    options.scheduling = Scheduling::Fifo;
    options.priority = 10;
    options.memory = MemoryLocking::Leave;
    const auto report = thread.start(
        [&] {
            int p = 0;
            sched_param parameters{};
            pthread_getschedparam(pthread_self(), &p, &parameters);
            policy = p;
            priority = parameters.sched_priority;
        },
        options);
    EXPECT_TRUE(thread.running());
    thread.join();
    EXPECT_FALSE(thread.running());
    EXPECT_EQ(report.fifo, policy.load() == SCHED_FIFO);
    EXPECT_EQ(report.priority, report.fifo ? 10 : 0);
    EXPECT_EQ(priority.load(), report.priority);
    EXPECT_FALSE(report.memoryLocked);
}

TEST(RealtimeThread, RunsWithNormalSchedulingWhenAskedAndRefusesASecondStart)
{
    RealtimeThread thread;
    std::atomic<bool> ran{false};
    RealtimeOptions options;
    options.scheduling = Scheduling::Normal;
    options.memory = MemoryLocking::Leave;
    const auto report = thread.start([&] { ran = true; }, options);
    EXPECT_FALSE(report.fifo);
    EXPECT_THROW(thread.start([] {}, options), std::logic_error);
    thread.join();
    EXPECT_TRUE(ran.load());
}

TEST(RealtimeThread, NamesItsThreadGenuRtBeforeTheBodyRuns)
{
    const std::string starter = genu::hardware::currentThreadName();
    RealtimeThread thread;
    std::string name;
    RealtimeOptions options;
    options.scheduling = Scheduling::Normal;
    options.memory = MemoryLocking::Leave;
    thread.start([&] { name = genu::hardware::currentThreadName(); }, options);
    thread.join(); // orders the body's write before the read below
    EXPECT_EQ(name, "genu-rt");
    EXPECT_EQ(genu::hardware::currentThreadName(), starter); // the starting thread keeps its own
}

} // namespace
