// Guided active exercises on the twin (issue 15, docs/active-exercises.md "Guidance"): at 0 % a
// patient who leads along the path at 20 mm/s does it against no more than 1.5 times the force
// the friction model alone predicts, on the calibrated twin and on one 20-30 % off the belief; at
// 100 % the exercise tracks as the unguided template does; the therapist's change of guidance
// during the session does not bump the commanded force; a patient who stops halfway is held
// where it stopped, one who pushes back is held in a controlled hold, and neither leaves the path.

#include "app/session/session_runner.hpp"
#include "core/json/json_value.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/model/inverse_kinematics.hpp"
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

constexpr double kPaceMmS = 20.0;
constexpr double kForceRatioMax = 1.5;
constexpr double kMovingSpeedMin = 0.015; // m/s of the centre: the steady part of a stroke
constexpr std::uint64_t kMismatchSeed = 11;

struct GuidedRun {
    int movingTicks = 0;
    double patientWork = 0.0;  // J, the scripted patient's on the platform while it moves
    double frictionWork = 0.0; // J, the friction model's (the belief's) over the same motion
    double meanSpeed = 0.0;    // m/s of the centre over those ticks
    std::string finalState;
    std::string fault;
    bool drivesEnabled = true;
    double largestForceStep = 0.0; // N, the commanded force's largest change in one tick
    double stepsFrom = 1e300;      // s: from here on (while running) also into largestStepSince
    double largestStepSince = 0.0; // N
    double worstAcross = 0.0;      // m, the furthest the leg was across the path
    double pathTimeAtEnd = 0.0;
    json::Value summary;
};

class GuidedExercise : public ::testing::Test {
protected:
    session::SessionRequest request(PatientBehaviour behaviour, std::optional<double> guidance)
    {
        session::SessionRequest r;
        r.patientMrn = clinic_.patient(70.0);
        r.protocolName = "Active flexion-extension";
        r.clock = session::ClockMode::Fast;
        r.rehearsal = true;
        r.durationS = 120.0;
        session::ScriptedPatient patient;
        patient.behaviour = behaviour;
        patient.paceMmS = kPaceMmS;
        r.scriptedPatient = patient;
        r.guidancePercent = guidance;
        return r;
    }

    // Runs to rest; `during` is called after every tick with the runner and the run so far.
    template <typename During> GuidedRun run(const session::SessionRequest& request, During during)
    {
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        const session::SessionPreparation& p = runner.prepare(request);
        runner.start();
        GuidedRun r;
        double speeds = 0.0;
        model::ActuatorVector lastTau = model::ActuatorVector::Zero();
        bool haveTau = false;
        while (!runner.atRest()) {
            runner.advance(1);
            during(runner, r);
            const hardware::ControlLoop& loop = *runner.loop();
            const safety::SupervisorOutput& s = loop.lastSupervision();
            if (haveTau && s.state == safety::SafetyState::Running) {
                const double step = (s.tau - lastTau).cwiseAbs().maxCoeff();
                if (runner.progress().t >= r.stepsFrom) {
                    r.largestStepSince = std::max(r.largestStepSince, step);
                }
                r.largestForceStep = std::max(r.largestForceStep, step);
            }
            lastTau = s.tau;
            haveTau = true;
            const trajectory::PathGuidance& g = loop.supervisor().guidance();
            if (s.state == safety::SafetyState::Running) {
                r.worstAcross = std::max(r.worstAcross, g.across(loop.trackingError()));
            }
            if (s.state != safety::SafetyState::Running || g.guidance() > 0.0 ||
                s.reference.plannedHold) {
                continue;
            }
            const hardware::SimRobot& twin = *runner.twin();
            const model::Pose& rate = twin.state().poseRate;
            const double speed = std::hypot(rate(0), rate(1));
            if (speed < kMovingSpeedMin) {
                continue;
            }
            const model::ActuatorVector qDot =
                model::actuatorJacobian(twin.settings().truth.geometry, twin.state().pose) * rate;
            const double dt = runner.periodSeconds();
            r.patientWork += twin.patientForces().dot(qDot) * dt;
            r.frictionWork += loop.controller().friction(qDot).dot(qDot) * dt;
            speeds += speed;
            ++r.movingTicks;
        }
        r.finalState = safety::safetyStateName(runner.progress().state);
        r.fault = safety::safetyFaultName(runner.loop()->supervisor().fault());
        r.drivesEnabled = runner.loop()->lastSupervision().drivesEnabled;
        r.pathTimeAtEnd = runner.loop()->supervisor().player().pathTime();
        if (r.movingTicks > 0) {
            r.meanSpeed = speeds / r.movingTicks;
        }
        r.summary = json::parse(runner.finish().summary);
        (void)p;
        return r;
    }
    GuidedRun run(const session::SessionRequest& request)
    {
        return run(request, [](session::SessionRunner&, GuidedRun&) {});
    }

    static void expectTransparent(const GuidedRun& r, const std::string& what)
    {
        ASSERT_GT(r.movingTicks, 2000) << what << ": the patient hardly moved the leg ("
                                       << r.finalState << ", " << r.fault << ")";
        // The session's time runs out before the path's end.
        EXPECT_EQ(r.finalState, "stopped") << what << ": " << r.fault;
        EXPECT_NEAR(r.meanSpeed, kPaceMmS * 1e-3, 0.15 * kPaceMmS * 1e-3) << what;
        const double ratio = r.patientWork / r.frictionWork;
        EXPECT_LE(ratio, kForceRatioMax) << what;
        EXPECT_GT(ratio, 0.5) << what << ": the patient's work should be mostly friction's";
        std::cout << what << ": " << r.movingTicks << " ticks at " << r.meanSpeed * 1e3
                  << " mm/s, the patient's work " << r.patientWork << " J against the friction "
                  << "model's " << r.frictionWork << " J: " << ratio << " x, furthest across "
                  << r.worstAcross * 1e3 << " mm\n";
    }

    test::TestClinic clinic_;
};

TEST_F(GuidedExercise, AtNoGuidanceThePatientMovesTheLegAgainstLittleMoreThanFriction)
{
    expectTransparent(run(request(PatientBehaviour::Leading, 0.0)), "calibrated twin, 0 %");
}

TEST_F(GuidedExercise, AtNoGuidanceOnATwinTwentyToThirtyPercentOffTheBeliefToo)
{
    const model::RobotDescription twin = test::mismatchedTwin(kMismatchSeed);
    session::SessionRequest r = request(PatientBehaviour::Leading, 0.0);
    r.twinRobot = twin;
    r.believedRobot =
        test::identifiedOn(twin, clinic_.file("twin.json"), clinic_.file("identified.json"));
    expectTransparent(run(r), "mismatched twin, 0 %");
}

TEST_F(GuidedExercise, AtFullGuidanceTheExerciseTracksAsTheUnguidedTemplate)
{
    const GuidedRun guided = run(request(PatientBehaviour::Relaxed, 100.0));
    const GuidedRun tracked = run(request(PatientBehaviour::Relaxed, std::nullopt));
    ASSERT_EQ(guided.finalState, "stopped") << guided.fault;
    ASSERT_EQ(tracked.finalState, "stopped") << tracked.fault;
    const json::Value& a = *guided.summary.find("overall")->find("mae_mm");
    const json::Value& b = *tracked.summary.find("overall")->find("mae_mm");
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(a.asArray()[i].asNumber(), b.asArray()[i].asNumber(), 1e-9) << i;
    }
}

TEST_F(GuidedExercise, TheTherapistChangesGuidanceDuringTheSessionWithoutABump)
{
    // A relaxed patient: carried at 100 %, left where the path is at 0 % (the reference stops
    // with the leg), carried at 60 % of the pace again. Around each change (its ramp and 1 s more)
    // the commanded force changes no faster in a tick than anywhere in the unchanged exercise.
    const GuidedRun steady = run(request(PatientBehaviour::Relaxed, 100.0));
    for (const auto& [from, to] : {std::pair{100.0, 0.0}, std::pair{0.0, 60.0}}) {
        constexpr double kChangeAt = 40.0; // s, in the exercise
        const session::SessionRequest r = request(PatientBehaviour::Relaxed, from);
        bool changed = false;
        const GuidedRun window = run(r, [&](session::SessionRunner& runner, GuidedRun& out) {
            if (!changed && runner.progress().t >= kChangeAt) {
                runner.setGuidance(to);
                changed = true;
                out.stepsFrom = runner.progress().t;
            }
            if (changed && runner.progress().t > out.stepsFrom + 2.0) {
                out.stepsFrom = 1e300;
            }
        });
        ASSERT_TRUE(changed);
        EXPECT_EQ(window.finalState, "stopped") << window.fault;
        EXPECT_LE(window.largestStepSince, steady.largestForceStep)
            << from << " % to " << to << " %";
        std::cout << from << " % to " << to << " %: the largest force step in a tick around the "
                  << "change " << window.largestStepSince << " N, in the unchanged exercise "
                  << steady.largestForceStep << " N\n";
    }
}

TEST_F(GuidedExercise, APatientWhoStopsHalfwayIsHeldThereAndOneWhoPushesBackIsHeld)
{
    const GuidedRun stopping = run(request(PatientBehaviour::Stopping, 0.0));
    // The reference waited with the patient: the session ran out its time still on the path.
    EXPECT_EQ(stopping.finalState, "stopped") << stopping.fault;
    EXPECT_LT(stopping.worstAcross, 0.005);
    const GuidedRun back = run(request(PatientBehaviour::PushingBack, 0.0));
    // The path never runs backwards: a patient going back leaves the reference behind and is held
    // in a controlled hold (the drives on), or the session's time runs out first.
    if (back.finalState == "fault") {
        EXPECT_TRUE(back.drivesEnabled) << back.fault;
        EXPECT_TRUE(back.fault == "tracking-error" || back.fault == "corridor") << back.fault;
    } else {
        EXPECT_EQ(back.finalState, "stopped");
    }
    std::cout << "stopping: " << stopping.finalState << ", furthest across "
              << stopping.worstAcross * 1e3 << " mm; pushing back: " << back.finalState << " ("
              << back.fault << ")\n";
}

} // namespace
