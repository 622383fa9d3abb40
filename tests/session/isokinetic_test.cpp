// Isokinetic exercises on the twin (issue 15, docs/active-exercises.md "Isokinetic"): the template
// "Isokinetic knee test (flexion-extension)" with the twin's pressing patient, who leads faster
// than the set speed of 20 mm/s with a known force along the path. The reference never moves the
// platform's centre faster than the set speed; in each repetition's load range (the reference at
// the set speed for 0.5 s or longer) the platform's true speed is within 10 % of the set speed on
// the mean, and the summary's peak effort is within 15 % of the twin's truth over the same ticks.
// Without the isokinetic speed the same patient runs the leg away and out of the corridor.

#include "app/session/session_runner.hpp"
#include "core/clinical/isokinetic_metrics.hpp"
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

constexpr char kIsokinetic[] = "Isokinetic knee test (flexion-extension)";
constexpr double kSessionSeconds = 150.0;
constexpr double kSpeedShareMax = 0.10;
constexpr double kPeakShareMax = 0.15;

struct IsokineticRun {
    std::string finalState;
    std::string fault;
    double setSpeed = 0.0;         // m/s
    double fastestReference = 0.0; // m/s of the centre while running
    double fastestCentre = 0.0;    // m/s, the twin's true centre while running
    int loadRangeTicks = 0;        // the test's own count (the metrics' rule)
    int withinTenPercent = 0;      // of them, the twin's true speed within 10 % of the set speed
    clinical::IsokineticMetrics truth; // the twin's true speed and force, the summary's rule
    json::Value summary;
};

class Isokinetic : public ::testing::Test {
protected:
    IsokineticRun run(double forceN, const char* protocol = kIsokinetic,
        std::optional<double> guidance = std::nullopt)
    {
        session::SessionRequest request = clinic_.rehearsal(protocol, kSessionSeconds);
        session::ScriptedPatient patient;
        patient.behaviour = PatientBehaviour::Pressing;
        patient.forceN = forceN;
        request.scriptedPatient = patient;
        request.guidancePercent = guidance;
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        const session::SessionPreparation& p = runner.prepare(request);
        runner.start();
        IsokineticRun r;
        r.setSpeed = p.plan.guidance ? p.plan.guidance->isokineticSpeed : 0.0;
        r.truth = clinical::IsokineticMetrics(r.setSpeed);
        double atSpeedFor = 0.0;
        while (!runner.atRest()) {
            runner.advance(1);
            const hardware::ControlLoop& loop = *runner.loop();
            const safety::SupervisorOutput& s = loop.lastSupervision();
            if (s.state != safety::SafetyState::Running || s.reference.stage < 1) {
                atSpeedFor = 0.0;
                continue;
            }
            const trajectory::TrajectoryPlayer& player = loop.supervisor().player();
            const double reference = player.rate() * s.reference.centrePace;
            const model::Pose& rate = runner.twin()->state().poseRate;
            const double centre = std::hypot(rate(0), rate(1));
            r.fastestReference = std::max(r.fastestReference, reference);
            r.fastestCentre = std::max(r.fastestCentre, centre);
            // The truth through the same J, along the same reference, where the estimate is.
            const control::PatientEffort& e = loop.effort();
            const Eigen::Matrix4d j = model::actuatorJacobian(p.robot.geometry, loop.pose());
            Eigen::Vector4d share;
            const bool defined =
                e.alongPathValid && control::pathShare(j, s.reference.poseRate, share);
            const double truth = defined ? runner.twin()->patientForces().dot(share) : 0.0;
            const double dt = runner.periodSeconds();
            r.truth.add(reference, centre, defined, truth, dt,
                p.plan.trajectory.sample(player.pathTime()).repetition, player.pathTime());
            atSpeedFor = reference >= clinical::IsokineticMetrics::kAtSpeedShare * r.setSpeed
                ? atSpeedFor + dt
                : 0.0;
            if (r.setSpeed > 0.0 && defined &&
                atSpeedFor >= clinical::IsokineticMetrics::kSettleSeconds) {
                ++r.loadRangeTicks;
                r.withinTenPercent += std::abs(centre - r.setSpeed) <= 0.1 * r.setSpeed ? 1 : 0;
            }
        }
        r.finalState = safety::safetyStateName(runner.progress().state);
        r.fault = safety::safetyFaultName(runner.loop()->supervisor().fault());
        r.summary = json::parse(runner.finish().summary);
        return r;
    }

    static void expectIsokinetic(const IsokineticRun& r, const std::string& what)
    {
        ASSERT_EQ(r.finalState, "stopped") << what << ": " << r.fault;
        ASSERT_GT(r.setSpeed, 0.0);
        EXPECT_LE(r.fastestReference, 1.001 * r.setSpeed) << what;
        const json::Value* k = r.summary.find("isokinetic");
        ASSERT_TRUE(k != nullptr && k->isObject()) << what << ": no load range";
        EXPECT_DOUBLE_EQ(k->find("set_speed_mm_s")->asNumber(), r.setSpeed * 1e3);
        const json::Value::Array& reps = k->find("repetitions")->asArray();
        int measured = 0;
        for (const json::Value& rep : reps) {
            const int index = static_cast<int>(rep.find("index")->asNumber());
            const clinical::IsokineticRepetition& truth =
                r.truth.repetitions()[static_cast<std::size_t>(index)];
            // A repetition the session's end cut short has too little load range to say much.
            if (rep.find("load_range_ticks")->asNumber() < 300 || truth.ticks < 300) {
                continue;
            }
            ++measured;
            const std::string where = what + ", repetition " + std::to_string(index);
            EXPECT_NEAR(rep.find("mean_speed_mm_s")->asNumber(), r.setSpeed * 1e3,
                kSpeedShareMax * r.setSpeed * 1e3)
                << where << " (encoders)";
            EXPECT_NEAR(truth.meanSpeed(), r.setSpeed, kSpeedShareMax * r.setSpeed)
                << where << " (the twin's true centre)";
            EXPECT_NEAR(rep.find("peak_n")->asNumber(), truth.peakN, kPeakShareMax * truth.peakN)
                << where;
            std::cout << where << ": " << rep.find("load_range_ticks")->asNumber()
                      << " load-range ticks at " << truth.meanSpeed() * 1e3 << " mm/s (true), peak "
                      << rep.find("peak_n")->asNumber() << " N against the truth's " << truth.peakN
                      << " N\n";
        }
        EXPECT_GE(measured, 3) << what;
        const double share =
            static_cast<double>(r.withinTenPercent) / std::max(r.loadRangeTicks, 1);
        std::cout << what << ": " << r.loadRangeTicks << " load-range ticks, " << share * 100.0
                  << " % of them within 10 % of the set speed; fastest reference "
                  << r.fastestReference * 1e3 << " mm/s\n";
        // Per tick the leg's speed varies around the set speed as the press's share of the
        // actuators changes along the path (docs/active-exercises.md): most ticks, not all.
        EXPECT_GE(share, 0.75) << what;
    }

    test::TestClinic clinic_;
};

TEST_F(Isokinetic, APatientPressing20NIsHeldAtTheSetSpeedAndTheEffortIsMeasured)
{
    expectIsokinetic(run(20.0), "pressing 20 N");
}

TEST_F(Isokinetic, APatientPressing40NIsHeldAtTheSetSpeedAndTheEffortIsMeasured)
{
    expectIsokinetic(run(40.0), "pressing 40 N");
}

TEST_F(Isokinetic, WithoutTheSetSpeedTheSamePatientRunsTheLegAwayIntoTheCorridorTrip)
{
    const IsokineticRun r = run(30.0, "Active-assisted flexion-extension (guided)", 0.0);
    EXPECT_EQ(r.finalState, "fault");
    EXPECT_EQ(r.fault, "corridor");
    EXPECT_GT(r.fastestCentre, 0.05); // m/s: over twice the isokinetic template's set speed
    EXPECT_TRUE(r.summary.find("isokinetic") == nullptr);
}

} // namespace
