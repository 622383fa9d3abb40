// The stall policy in a recorded session (issue 13, docs/safety.md "The stall policy"): stalls of
// 20, 60 and 200 ms while running (the worker does not run; the twin's physics goes on with the
// last command), and one longer than the drives' watchdog. Below the session's tolerable
// interruption a stall is an event and the exercise goes on; above it, a controlled hold with the
// drives on; only beyond the watchdog does the watchdog trip. Each stall is counted by its length
// in the deadline misses and named with its length in the session's events.

#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "tests/session/test_clinic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace genu;

constexpr double kLegKg = 4.5;
constexpr double kStallAt = 12.0;   // s: running, on the path
constexpr double kAfterStall = 3.0; // s of session after it
constexpr double kPeriod = 0.01;    // s: the sessions' 100 Hz
constexpr const char* kProtocol = "Flexion-extension with hip flexion";

struct StallRun {
    json::Value summary;
    std::vector<std::string> events;
    double tolerable = 0.0;
    std::vector<std::string> faults;
    long long missed = 0;

    bool logged(const std::string& part) const
    {
        return std::any_of(events.begin(), events.end(),
            [&](const std::string& e) { return e.find(part) != std::string::npos; });
    }
};

class StallPolicy : public ::testing::Test {
protected:
    StallRun run(const std::vector<std::string>& faults)
    {
        session::SessionRequest request;
        request.patientMrn = clinic_.patientForLeg(kLegKg);
        request.protocolName = kProtocol;
        request.estimator = "wls";
        request.clock = session::ClockMode::Fast;
        request.legMassKg = kLegKg;
        request.durationS = kStallAt + kAfterStall;
        for (const std::string& f : faults) {
            request.faults.push_back(hardware::parseInjectedFault(f));
        }
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        runner.prepare(request);
        runner.start();
        runner.run();
        const session::SessionOutcome outcome = runner.finish();
        StallRun r;
        r.summary = json::parse(outcome.summary);
        const json::Value& alarms = test::member(r.summary, "alarms");
        r.tolerable = test::member(alarms, "tolerable_interruption_s").asNumber();
        r.missed = static_cast<long long>(test::member(alarms, "deadline_misses").asNumber());
        for (const json::Value& f : test::member(r.summary, "faults").asArray()) {
            r.faults.push_back(test::member(f, "fault").asString());
        }
        EXPECT_TRUE(outcome.sessionId.has_value());
        for (const clinical::SessionEvent& e :
            clinic_.db().sessions().events(clinic_.therapist(), *outcome.sessionId)) {
            r.events.push_back(e.text);
        }
        return r;
    }

    test::TestClinic clinic_;
};

TEST_F(
    StallPolicy, ShortStallsAreEventsLongerOnesAControlledHoldAndOnlyBeyondTheWatchdogTheDrivesStop)
{
    const StallRun quiet = run({});
    EXPECT_TRUE(quiet.faults.empty());
    // The protocol's tolerable interruption lies between the shortest and the longest stall below
    // (2 mm of unguided drift at the path's peak actuator speed, at most half the watchdog).
    ASSERT_GT(quiet.tolerable, 0.02);
    ASSERT_LT(quiet.tolerable, 0.2);
    const double watchdog = 0.25; // the built-in robot's watchdog_timeout_s

    for (const int ms : {20, 60, 200}) {
        const StallRun r = run({"stall-" + std::to_string(ms) + "@" + std::to_string(kStallAt)});
        const double stall = ms * 1e-3;
        const std::string what =
            std::to_string(ms) + " ms against " + std::to_string(quiet.tolerable) + " s";
        // Counted by its length: a stall of T misses T / period deadlines.
        EXPECT_GE(r.missed - quiet.missed, std::lround(stall / kPeriod) - 1) << what;
        EXPECT_TRUE(r.logged("did not run for " + std::to_string(ms) + " ms")) << what;
        ASSERT_LT(stall, watchdog);
        if (stall < quiet.tolerable) {
            EXPECT_TRUE(r.faults.empty()) << what;
            EXPECT_EQ(test::member(r.summary, "final_state").asString(),
                test::member(quiet.summary, "final_state").asString())
                << what;
        } else {
            ASSERT_EQ(r.faults.size(), 1u) << what;
            EXPECT_EQ(r.faults[0], "stall") << what; // a controlled hold, not the watchdog
            EXPECT_EQ(test::member(r.summary, "final_state").asString(), "fault") << what;
            EXPECT_EQ(test::member(r.summary, "fault").asString(), "stall") << what;
        }
    }
    // Beyond the watchdog the drives' own watchdog cuts them (the twin emulates it).
    const StallRun beyond = run({"stall-400@" + std::to_string(kStallAt)});
    EXPECT_NE(std::find(beyond.faults.begin(), beyond.faults.end(), "command-timeout"),
        beyond.faults.end())
        << "the watchdog did not trip after a 400 ms stall";
}

} // namespace
