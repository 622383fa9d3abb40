#include "hardware/thread_name.hpp"

#include <gtest/gtest.h>

#include <sys/syscall.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <thread>

namespace {

using genu::hardware::currentThreadName;
using genu::hardware::kMaxThreadNameLength;
using genu::hardware::ScopedThreadName;
using genu::hardware::setCurrentThreadName;

// What `top -H` and perf read: the kernel's name of the calling thread.
std::string procThreadName()
{
    std::ifstream comm("/proc/self/task/" + std::to_string(syscall(SYS_gettid)) + "/comm");
    std::string name;
    std::getline(comm, name);
    return name;
}

// On a thread of its own, so that the test runner's main thread keeps its name whatever happens.
template <typename Body> void onNewThread(Body body)
{
    std::thread thread(body);
    thread.join();
}

TEST(ScopedThreadName, NamesTheCallingThreadAndGivesBackThePreviousName)
{
    onNewThread([] {
        ASSERT_TRUE(setCurrentThreadName("genu-gui"));
        {
            ScopedThreadName name(genu::hardware::kRealtimeThreadName);
            EXPECT_TRUE(name.applied());
            EXPECT_EQ(currentThreadName(), "genu-rt");
            EXPECT_EQ(procThreadName(), "genu-rt");
        }
        EXPECT_EQ(currentThreadName(), "genu-gui");
        EXPECT_EQ(procThreadName(), "genu-gui");
    });
}

TEST(ScopedThreadName, NestedNamesAreGivenBackInOrder)
{
    onNewThread([] {
        ASSERT_TRUE(setCurrentThreadName("outer"));
        {
            ScopedThreadName first("first");
            {
                ScopedThreadName second("second");
                EXPECT_EQ(currentThreadName(), "second");
            }
            EXPECT_EQ(currentThreadName(), "first");
        }
        EXPECT_EQ(currentThreadName(), "outer");
    });
}

TEST(ScopedThreadName, CutsANameLongerThanTheKernelKeeps)
{
    onNewThread([] {
        ScopedThreadName name("genu-a-name-far-longer-than-fifteen");
        EXPECT_TRUE(name.applied());
        EXPECT_EQ(currentThreadName().size(), kMaxThreadNameLength);
        EXPECT_EQ(currentThreadName(), "genu-a-name-far");
    });
}

TEST(ScopedThreadName, NamesOnlyTheCallingThread)
{
    const std::string mine = currentThreadName();
    onNewThread([] {
        ScopedThreadName name("genu-other");
        EXPECT_EQ(currentThreadName(), "genu-other");
    });
    EXPECT_EQ(currentThreadName(), mine);
}

} // namespace
