// The patient's effort without a force sensor against the twin's scripted truth (issue 15,
// docs/active-exercises.md): an active flexion-extension on the fast clock, the leg weighed while
// the patient relaxes, then a scripted patient pushing, helping, resisting, relaxed or in a spasm,
// on the calibrated twin and on a twin 20-30 % off the belief (the belief identified on it). The
// force along the path (where it is defined) is within 15 % of the peak effort or 5 N (the larger)
// RMS, its 95 % band covers the truth in at least 90 % of the ticks, a relaxed patient reads as
// no effort, and a spasm ends in a controlled hold.

#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/safety/safety_text.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/sim_robot.hpp"
#include "tests/session/mismatched_twin.hpp"
#include "tests/session/test_clinic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace {

using namespace genu;
using session::PatientBehaviour;

constexpr double kSessionSeconds = 120.0;
constexpr double kRelativeRmsMax = 0.15;
constexpr double kAbsoluteRmsMaxN = 5.0;
constexpr double kCoverageMin = 0.9;
constexpr std::uint64_t kMismatchSeed = 11;

struct EffortRun {
    int ticks = 0;    // running ticks of the exercise with a force along the path
    double rms = 0.0; // N, estimate - truth
    double peakTrue = 0.0;
    double coverage = 0.0;
    std::string finalState;
    std::string fault;
    std::optional<double> summaryPeakResistingN; // the summary's effort.peak_resisting_n
};

class PatientEffort : public ::testing::Test {
protected:
    EffortRun run(PatientBehaviour behaviour, double forceN,
        const std::optional<model::RobotDescription>& believed = std::nullopt,
        const std::optional<model::RobotDescription>& twin = std::nullopt)
    {
        session::SessionRequest request;
        request.patientMrn = clinic_.patient(70.0);
        request.protocolName = "Active flexion-extension";
        request.clock = session::ClockMode::Fast;
        request.rehearsal = true;
        request.durationS = kSessionSeconds;
        request.scriptedPatient = {behaviour, forceN};
        request.believedRobot = believed;
        request.twinRobot = twin;
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        const session::SessionPreparation& p = runner.prepare(request);
        runner.start();
        EffortRun r;
        double squares = 0.0;
        int covered = 0;
        while (!runner.atRest()) {
            runner.advance(1);
            const hardware::ControlLoop& loop = *runner.loop();
            const control::PatientEffort& e = loop.effort();
            const safety::SupervisorOutput& s = loop.lastSupervision();
            if (s.state != safety::SafetyState::Running || s.reference.stage < 1 ||
                !e.alongPathValid) {
                continue;
            }
            // The truth through the same J, along the same reference.
            const Eigen::Matrix4d j = model::actuatorJacobian(p.robot.geometry, loop.pose());
            Eigen::Vector4d share;
            if (!control::pathShare(j, s.reference.poseRate, share)) {
                ADD_FAILURE() << "a force along the path where the centre does not move";
                continue;
            }
            const double truth = runner.twin()->patientForces().dot(share);
            const double error = e.alongPath - truth;
            squares += error * error;
            covered += std::abs(error) <= 1.96 * e.alongPathSigma ? 1 : 0;
            r.peakTrue = std::max(r.peakTrue, std::abs(truth));
            ++r.ticks;
        }
        r.finalState = safety::safetyStateName(runner.progress().state);
        r.fault = safety::safetyFaultName(runner.loop()->supervisor().fault());
        if (r.ticks > 0) {
            r.rms = std::sqrt(squares / r.ticks);
            r.coverage = static_cast<double>(covered) / r.ticks;
        }
        const json::Value summary = json::parse(runner.finish().summary);
        if (const json::Value* effort = summary.find("effort");
            effort != nullptr && effort->isObject()) {
            r.summaryPeakResistingN = effort->find("peak_resisting_n")->asNumber();
        }
        return r;
    }

    static void expectWithinTarget(const EffortRun& r, const std::string& what)
    {
        ASSERT_GT(r.ticks, 1000) << what << ": too little of the exercise ran";
        const double allowed = std::max(kRelativeRmsMax * r.peakTrue, kAbsoluteRmsMaxN);
        EXPECT_LE(r.rms, allowed) << what << ": peak " << r.peakTrue << " N";
        EXPECT_GE(r.coverage, kCoverageMin) << what;
        std::cout << what << ": " << r.ticks << " ticks, RMS error " << r.rms << " N, peak "
                  << r.peakTrue << " N, band covers " << 100.0 * r.coverage << " %, "
                  << r.finalState << "\n";
    }

    test::TestClinic clinic_;
};

TEST_F(PatientEffort, OnTheCalibratedTwinEveryBehaviourIsMeasuredWithinTheTarget)
{
    const EffortRun relaxed = run(PatientBehaviour::Relaxed, 0.0);
    expectWithinTarget(relaxed, "relaxed");
    EXPECT_EQ(relaxed.peakTrue, 0.0);
    expectWithinTarget(run(PatientBehaviour::Helping, 25.0), "helping 25 N");
    const EffortRun resisting = run(PatientBehaviour::Resisting, 30.0);
    expectWithinTarget(resisting, "resisting 30 N");
    EXPECT_GT(resisting.peakTrue, 25.0); // the script did push
    // The summary reports it as a dynamometer would: the largest force against the motion.
    ASSERT_TRUE(resisting.summaryPeakResistingN);
    EXPECT_NEAR(*resisting.summaryPeakResistingN, 30.0, kAbsoluteRmsMaxN);
    expectWithinTarget(run(PatientBehaviour::Pushing, 30.0), "pushing 30 N along the tibia");
}

TEST_F(PatientEffort, OnATwinTwentyToThirtyPercentOffTheBeliefToo)
{
    const model::RobotDescription twin = test::mismatchedTwin(kMismatchSeed);
    const model::RobotDescription believed =
        test::identifiedOn(twin, clinic_.file("twin.json"), clinic_.file("identified.json"));
    expectWithinTarget(run(PatientBehaviour::Relaxed, 0.0, believed, twin), "mismatch, relaxed");
    expectWithinTarget(
        run(PatientBehaviour::Helping, 25.0, believed, twin), "mismatch, helping 25 N");
    expectWithinTarget(
        run(PatientBehaviour::Resisting, 30.0, believed, twin), "mismatch, resisting 30 N");
}

TEST_F(PatientEffort, ASpasmEndsInAControlledHold)
{
    const EffortRun spasm = run(PatientBehaviour::Spasm, 60.0);
    EXPECT_EQ(spasm.finalState, "fault");
    EXPECT_EQ(spasm.fault, "tracking-error"); // held where it was, the drives on
}

} // namespace
