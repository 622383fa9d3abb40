// The twin's patient who leads (hardware/paced_patient.hpp): told that the exercise does not run,
// the patient pushes on for a reaction's time, lets go, and leads afresh once it runs again. The
// leg is held still here, as a hold holds it: what the patient does against it is the point.

#include "hardware/paced_patient.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

namespace {

using namespace genu;
using hardware::PacedPatient;
using model::ActuatorVector;

constexpr double kStep = 0.001; // s, the twin's physics step

struct HeldLeg {
    model::RobotDescription d = model::defaultRobotDescription();
    trajectory::Trajectory path;
    ActuatorVector q = ActuatorVector::Zero();
    double t = 0.0;

    HeldLeg()
    {
        const model::Pose home(0.0, 0.70, 0.0, 0.0);
        path.appendMove(
            trajectory::PathSegment::line(home, model::Pose(0.06, 0.72, 0.05, 0.0)), {}, 0, 0);
        q = model::actuatorLengths(d.geometry, home);
    }

    hardware::PacedPatientSettings settings() const
    {
        hardware::PacedPatientSettings s;
        s.path = &path;
        return s;
    }

    // The largest force the patient applies over `seconds` of the leg held at q (N).
    double push(PacedPatient& patient, double seconds)
    {
        double largest = 0.0;
        for (double until = t + seconds; t < until - 1e-12; t += kStep) {
            largest = std::max(
                largest, patient.step(t, kStep, q, ActuatorVector::Zero()).cwiseAbs().maxCoeff());
        }
        return largest;
    }
};

TEST(PacedPatient, LetsGoOfAHeldLegAReactionAfterBeingToldAndLeadsAgainWhenItRuns)
{
    HeldLeg leg;
    PacedPatient patient(leg.d.geometry, leg.settings());
    EXPECT_GT(leg.push(patient, 1.0), 50.0); // the leg does not follow: the patient persists
    patient.setExerciseRuns(false);
    // Still pushing through the reaction time...
    leg.push(patient, PacedPatient::kReactionSeconds - 0.01);
    EXPECT_GT(patient.force().cwiseAbs().maxCoeff(), 50.0);
    // ...letting go over kRelaxSeconds, and nothing from then on however long the hold.
    leg.push(patient, PacedPatient::kRelaxSeconds + 0.02);
    EXPECT_EQ(patient.force().cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(leg.push(patient, 3.0), 0.0);
    // Told it runs: leads afresh from where the leg is, from rest, not with the old persistence.
    patient.setExerciseRuns(true);
    EXPECT_LT(leg.push(patient, 0.05), 5.0);
    EXPECT_GT(leg.push(patient, 1.0), 50.0);
}

TEST(PacedPatient, AHoldShorterThanTheReactionChangesNothing)
{
    HeldLeg leg;
    PacedPatient patient(leg.d.geometry, leg.settings());
    PacedPatient told(leg.d.geometry, leg.settings());
    HeldLeg other;
    leg.push(patient, 1.0);
    other.push(told, 1.0);
    told.setExerciseRuns(false);
    other.push(told, PacedPatient::kReactionSeconds / 2.0);
    told.setExerciseRuns(true);
    leg.push(patient, PacedPatient::kReactionSeconds / 2.0 + 0.5);
    other.push(told, 0.5);
    EXPECT_NEAR((patient.force() - told.force()).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST(PacedPatient, DoesNotStartLeadingWhileTheExerciseDoesNotRun)
{
    HeldLeg leg;
    PacedPatient patient(leg.d.geometry, leg.settings());
    patient.setExerciseRuns(false);
    EXPECT_EQ(leg.push(patient, 2.0), 0.0);
    EXPECT_FALSE(patient.active());
    patient.setExerciseRuns(true);
    EXPECT_GT(leg.push(patient, 1.0), 50.0);
}

} // namespace
