// Resisted exercises on the twin (issue 15, docs/active-exercises.md "Resistance"): the template
// "Resisted flexion-extension" (20 N along the path, 0 % guidance) with the twin's patient who
// leads at 20 mm/s. Where the leg moves, the patient's true force along the path is the guided
// template's (the same patient at 0 %) plus the set resistance within 25 %, and the effort
// estimate reads it; a patient who stops is pulled back to the reference and held there, never
// further back than the reference trailed; one who pushes back ends in a controlled hold.

#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/safety/safety_text.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/sim_robot.hpp"
#include "tests/session/test_clinic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>

namespace {

using namespace genu;
using session::PatientBehaviour;

constexpr char kResisted[] = "Resisted flexion-extension";
constexpr char kGuided[] = "Active-assisted flexion-extension (guided)";
constexpr double kResistanceN = 20.0;     // the template's
constexpr double kMovingSpeedMin = 0.015; // m/s of the centre: the steady part of a stroke
constexpr double kSessionSeconds = 150.0;

struct ResistedRun {
    std::string finalState;
    std::string fault;
    int movingTicks = 0;
    double truthSum = 0.0;       // N, the patient's true force along the path over them
    double estimateSum = 0.0;    // N, the effort estimate's
    double furthestBehind = 0.0; // m along the path, the leg behind the reference while running
    double largestTrail = 0.0;   // m, how far the reference trailed the leg
    double meanTruth() const { return movingTicks > 0 ? truthSum / movingTicks : 0.0; }
    double meanEstimate() const { return movingTicks > 0 ? estimateSum / movingTicks : 0.0; }
};

class Resisted : public ::testing::Test {
protected:
    ResistedRun run(const char* protocol, PatientBehaviour behaviour,
        std::optional<double> guidance = std::nullopt)
    {
        session::SessionRequest request = clinic_.rehearsal(protocol, kSessionSeconds);
        session::ScriptedPatient patient;
        patient.behaviour = behaviour;
        patient.paceMmS = 20.0;
        request.scriptedPatient = patient;
        request.guidancePercent = guidance;
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        const session::SessionPreparation& p = runner.prepare(request);
        runner.start();
        ResistedRun r;
        while (!runner.atRest()) {
            runner.advance(1);
            const hardware::ControlLoop& loop = *runner.loop();
            const safety::SupervisorOutput& s = loop.lastSupervision();
            if (s.state != safety::SafetyState::Running || s.reference.stage < 1) {
                continue;
            }
            const trajectory::PathGuidance& g = loop.supervisor().guidance();
            r.furthestBehind = std::max(r.furthestBehind, -g.ahead(loop.trackingError()));
            r.largestTrail = std::max(r.largestTrail, g.trail());
            const model::Pose& rate = runner.twin()->state().poseRate;
            const control::PatientEffort& e = loop.effort();
            const Eigen::Matrix4d j = model::actuatorJacobian(p.robot.geometry, loop.pose());
            Eigen::Vector4d share;
            if (std::hypot(rate(0), rate(1)) < kMovingSpeedMin || s.reference.plannedHold ||
                !e.alongPathValid || !control::pathShare(j, s.reference.poseRate, share)) {
                continue;
            }
            r.truthSum += runner.twin()->patientForces().dot(share);
            r.estimateSum += e.alongPath;
            ++r.movingTicks;
        }
        r.finalState = safety::safetyStateName(runner.progress().state);
        r.fault = safety::safetyFaultName(runner.loop()->supervisor().fault());
        (void)runner.finish();
        return r;
    }

    test::TestClinic clinic_;
};

TEST_F(Resisted, ThePatientMovesTheLegAgainstTheSetResistanceAndTheEstimateReadsIt)
{
    const ResistedRun free = run(kGuided, PatientBehaviour::Leading, 0.0);
    const ResistedRun resisted = run(kResisted, PatientBehaviour::Leading);
    ASSERT_EQ(free.finalState, "stopped") << free.fault;
    ASSERT_EQ(resisted.finalState, "stopped") << resisted.fault;
    ASSERT_GT(free.movingTicks, 2000);
    ASSERT_GT(resisted.movingTicks, 2000);
    const double added = resisted.meanTruth() - free.meanTruth();
    std::cout << "moving ticks " << free.movingTicks << " / " << resisted.movingTicks
              << "; the patient's force along the path " << free.meanTruth() << " N free, "
              << resisted.meanTruth() << " N resisted (+" << added << " N for " << kResistanceN
              << " N set); the estimate " << resisted.meanEstimate() << " N; trailing at most "
              << resisted.largestTrail * 1e3 << " mm\n";
    EXPECT_NEAR(added, kResistanceN, 0.25 * kResistanceN);
    EXPECT_NEAR(resisted.meanEstimate(), resisted.meanTruth(), 0.15 * resisted.meanTruth());
    EXPECT_GT(resisted.largestTrail, 0.0);
    EXPECT_LE(resisted.largestTrail, trajectory::GuidanceSettings{}.maxTrail + 1e-12);
    EXPECT_EQ(free.largestTrail, 0.0); // not resisted: the reference follows the leg itself
}

TEST_F(Resisted, APatientWhoStopsIsPulledBackToTheReferenceAndOneWhoPushesBackIsHeld)
{
    const ResistedRun stopping = run(kResisted, PatientBehaviour::Stopping);
    EXPECT_EQ(stopping.finalState, "stopped") << stopping.fault;
    // Pulled back to the reference, not past it by more than the PD's overshoot.
    EXPECT_LE(stopping.furthestBehind, 0.002);
    const ResistedRun back = run(kResisted, PatientBehaviour::PushingBack);
    EXPECT_EQ(back.finalState, "fault");
    EXPECT_EQ(back.fault, "tracking-error"); // a controlled hold, the drives on
}

} // namespace
