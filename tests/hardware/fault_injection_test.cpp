#include "hardware/fault_injection.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

using genu::hardware::InjectedFault;
using genu::hardware::InjectedFaultKind;
using genu::hardware::parseInjectedFault;
using genu::hardware::SimFaultKind;

std::string whyRefused(const std::string& text)
{
    try {
        parseInjectedFault(text);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(FaultOption, EveryKindReadsBackAsItsOwnText)
{
    for (const char* text : {"encoder-freeze", "encoder-freeze-unreported", "encoder-jump",
             "drive-fault", "command-loss", "knock", "stall-200", "db-unwritable"}) {
        const InjectedFault f = parseInjectedFault(std::string(text) + "@12.5");
        EXPECT_EQ(genu::hardware::injectedFaultText(f), text);
        EXPECT_DOUBLE_EQ(f.at, 12.5);
    }
    const InjectedFault stall = parseInjectedFault("stall-60@3");
    EXPECT_EQ(stall.kind, InjectedFaultKind::Stall);
    EXPECT_DOUBLE_EQ(stall.stallSeconds, 0.06);
}

TEST(FaultOption, BadTextSaysWhatIsWrong)
{
    EXPECT_NE(whyRefused("knock").find("KIND@SECONDS"), std::string::npos);
    EXPECT_NE(whyRefused("kick@3").find("unknown fault 'kick'"), std::string::npos);
    EXPECT_NE(whyRefused("kick@3").find("stall-MS"), std::string::npos); // lists what it takes
    EXPECT_NE(whyRefused("knock@soon").find("the time 'soon'"), std::string::npos);
    EXPECT_NE(whyRefused("knock@-1").find("negative"), std::string::npos);
    EXPECT_NE(whyRefused("stall-0@1").find("1..10000 ms"), std::string::npos);
    EXPECT_NE(whyRefused("stall-x@1").find("the stall's length 'x'"), std::string::npos);
    EXPECT_NE(whyRefused("knock@inf").find("not a number"), std::string::npos);
}

TEST(FaultOption, KindsBecomeTheTwinsFaultsAndTheWorkersStallsInTimeOrder)
{
    genu::hardware::SimRobotSettings twin;
    genu::hardware::WorkerSettings worker;
    const std::vector<InjectedFault> faults{parseInjectedFault("stall-200@9"),
        parseInjectedFault("knock@2"), parseInjectedFault("stall-20@4"),
        parseInjectedFault("encoder-freeze-unreported@5"), parseInjectedFault("db-unwritable@1")};
    genu::hardware::applyInjectedFaults(faults, twin, worker);
    ASSERT_EQ(twin.faults.size(), 2u); // db-unwritable is the recorder's
    EXPECT_EQ(twin.faults[0].kind, SimFaultKind::ExternalForce);
    EXPECT_DOUBLE_EQ(twin.faults[0].time, 2.0);
    EXPECT_GT(twin.faults[0].wrench.force.norm(), 0.0);
    EXPECT_EQ(twin.faults[1].kind, SimFaultKind::EncoderFreeze);
    EXPECT_FALSE(twin.faults[1].reported);
    ASSERT_EQ(worker.stallCount, 2u);
    EXPECT_DOUBLE_EQ(worker.stalls[0].at, 4.0);
    EXPECT_DOUBLE_EQ(worker.stalls[0].durationSeconds, 0.02);
    EXPECT_DOUBLE_EQ(worker.stalls[1].at, 9.0);
}

TEST(FaultOption, TooManyStallsAreRefused)
{
    genu::hardware::SimRobotSettings twin;
    genu::hardware::WorkerSettings worker;
    std::vector<InjectedFault> faults(worker.stalls.size() + 1, parseInjectedFault("stall-20@1"));
    EXPECT_THROW(genu::hardware::applyInjectedFaults(faults, twin, worker), std::invalid_argument);
}

} // namespace
