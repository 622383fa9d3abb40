#include "core/trajectory/path_validation.hpp"

#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;
using genu::model::RobotDescription;

const RobotDescription& cf1()
{
    static const RobotDescription d = genu::model::defaultRobotDescription();
    return d;
}

TEST(PathValidation, EveryProtocolTemplateWithDefaultsValidatesOnCf1)
{
    // The external drives give 142 N: with the default 90 % share and 25 N of Coulomb friction the
    // pivot shift carries about 2 kg of leg, the other templates 5 kg (next test).
    for (double legMass : {0.0, 2.0}) {
        ValidationOptions options;
        options.legMass = legMass;
        for (const ProtocolTemplate& p : protocolTemplates()) {
            const ValidationResult r = validatePath(cf1(), p.trajectory, options);
            EXPECT_TRUE(r.ok) << p.name << " with " << legMass << " kg: " << r.reason;
            EXPECT_EQ(r.check, ValidationCheck::None);
        }
    }
}

TEST(PathValidation, ExerciseTemplatesCarryAFiveKilogramLeg)
{
    ValidationOptions options;
    options.legMass = 5.0;
    for (const ProtocolTemplate& p : protocolTemplates()) {
        if (p.type != ProtocolType::PivotShift) {
            const ValidationResult r = validatePath(cf1(), p.trajectory, options);
            EXPECT_TRUE(r.ok) << p.name << ": " << r.reason;
        }
    }
}

TEST(PathValidation, PaperExperimentGravityFitsTheDrivesButNotWithCoulombFriction)
{
    // With 25 kg on the platform gravity alone stays within 90 % of the external drives' 142 N; the
    // proposed 25 N of Coulomb friction on top does not fit (q23 or q33 in stage 2): the twin's
    // friction is a calibration parameter, and the paper ran this payload on the real robot.
    ValidationOptions gravityOnly;
    gravityOnly.includeFriction = false;
    const ValidationResult r = validateScenario(cf1(), paperExperiment(), gravityOnly);
    EXPECT_TRUE(r.ok) << r.reason;
    const ValidationResult strict = validateScenario(cf1(), paperExperiment());
    EXPECT_EQ(strict.check, ValidationCheck::ActuatorForce) << strict.reason;
    EXPECT_EQ(strict.stage, 2) << strict.reason;
    EXPECT_NE(strict.reason.find("friction"), std::string::npos);
}

TEST(PathValidation, PivotShiftToFortyDegreesLeavesCf1Workspace)
{
    PivotShiftParameters p;
    p.flexionEnd = 40.0 * kDegree;
    const ValidationResult r = validatePath(cf1(), pivotShift(p));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.stage, 1) << r.reason;
    EXPECT_GT(r.pose(2) - p.arc.theta0, 30.0 * kDegree) << r.reason;
}

void expectRejected(const ValidationResult& r, ValidationCheck check, const std::string& words)
{
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.check, check) << validationCheckName(r.check) << ": " << r.reason;
    EXPECT_NE(r.reason.find(words), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("at t = "), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("stage"), std::string::npos) << r.reason;
}

TEST(PathValidation, RejectsAStrokeBeyondItsEnd)
{
    FlexionExtensionParameters p;
    p.centreZ = 0.86; // the central limb q42 cannot reach z = 0.81..0.86
    const ValidationResult r = validatePath(cf1(), flexionExtension(p));
    expectRejected(r, ValidationCheck::Stroke, "stroke");
    EXPECT_GT(r.value, r.limit);
    EXPECT_EQ(r.index, 3);
}

TEST(PathValidation, RejectsTheSphericalJointCone)
{
    KneeRotationParameters p;
    p.internalRotation = 60.0 * kDegree;
    const ValidationResult r = validatePath(cf1(), kneeRotation(p));
    expectRejected(r, ValidationCheck::SphericalCone, "spherical-joint cone of limb");
    EXPECT_GT(r.value, 38.0 * kDegree);
    EXPECT_NE(r.reason.find("> 38 deg"), std::string::npos) << r.reason;
    EXPECT_LT(r.pose(3), -20.0 * kDegree);
}

TEST(PathValidation, RejectsTheCentralUJoint)
{
    RobotDescription d = cf1();
    d.limits.centralUJointMax = 5.0 * kDegree;
    const ValidationResult r = validatePath(d, ankleRotation({}));
    expectRejected(r, ValidationCheck::CentralUJoint, "central U joint");
    EXPECT_GT(std::abs(r.value), 5.0 * kDegree);
    EXPECT_EQ(r.limit, 5.0 * kDegree);
}

// Row 1800 of the lab's singular run trr15_vs1 is near (0.0166, 0.7076, 8.62 deg, 18.15 deg); a
// knee rotation at that x, z, theta sweeps psi through it.
KneeRotationParameters throughSingularity()
{
    KneeRotationParameters p;
    p.x = 0.0166;
    p.z = 0.7076;
    p.theta = 0.150447;
    p.externalRotation = 19.0 * kDegree;
    return p;
}

TEST(PathValidation, RejectsTheDeterminantMarginNearATypeTwoSingularity)
{
    // On CF1 the OTS margin closes first; without it the determinant margin catches the same path.
    RobotDescription d = cf1();
    d.limits.otsAngleMin = 1e-9;
    const ValidationResult r = validatePath(d, kneeRotation(throughSingularity()));
    expectRejected(r, ValidationCheck::Determinant, "|det J|");
    EXPECT_LT(r.value, 0.015);
    EXPECT_GT(r.pose(3), 10.0 * kDegree);
}

TEST(PathValidation, RejectsTheOtsAngleMargin)
{
    RobotDescription d = cf1();
    d.limits.determinantMin = 1e-9;
    const ValidationResult r = validatePath(d, kneeRotation(throughSingularity()));
    expectRejected(r, ValidationCheck::OtsAngle, "OTS angle of q33 and q42");
    EXPECT_LT(r.value, 2.0 * kDegree);
    EXPECT_EQ(r.index, 5);
}

TEST(PathValidation, RejectsActuatorSpeedsAboveTheLimit)
{
    FlexionExtensionParameters p;
    p.common.speed.linear = 0.5;
    p.common.speed.angular = 1.0;
    p.common.highSpeedConfirmed = true;
    const ValidationResult r = validatePath(cf1(), flexionExtension(p));
    expectRejected(r, ValidationCheck::ActuatorSpeed, "speed");
    EXPECT_GT(r.value, 0.1);
    EXPECT_EQ(r.limit, 0.1);
    EXPECT_NE(r.reason.find("mm/s"), std::string::npos) << r.reason;
}

TEST(PathValidation, RejectsExpectedForcesAboveTheDriveSaturationForAHeavyLeg)
{
    ValidationOptions options;
    options.legMass = 60.0;
    const ValidationResult r = validatePath(cf1(), flexionExtension({}), options);
    expectRejected(r, ValidationCheck::ActuatorForce, "expected force");
    EXPECT_GT(r.value, r.limit);
    EXPECT_NE(r.reason.find("60 kg"), std::string::npos) << r.reason;
    // The same leg is fine when the platform carries no load: the check really uses the leg mass.
    ValidationOptions light;
    light.legMass = 2.0;
    EXPECT_TRUE(validatePath(cf1(), flexionExtension({}), light).ok);
}

TEST(PathValidation, ScenarioPayloadsEnterTheExpectedForces)
{
    PaperExperimentParameters p;
    p.firstPayload = 120.0;
    const Scenario s = paperExperiment(p);
    ValidationOptions gravityOnly;
    gravityOnly.includeFriction = false;
    const ValidationResult r = validateScenario(cf1(), s, gravityOnly);
    expectRejected(r, ValidationCheck::ActuatorForce, "expected force");
    EXPECT_GE(r.time, 100.0); // only once the payload is on
    EXPECT_LT(r.time, 220.0);
    EXPECT_EQ(r.stage, 2);
}

TEST(PathValidation, RejectsBadOptions)
{
    ValidationOptions options;
    options.samplePeriod = 0.0;
    EXPECT_THROW(validatePath(cf1(), ankleRotation({}), options), std::invalid_argument);
    options = {};
    options.legMass = -1.0;
    EXPECT_THROW(validatePath(cf1(), ankleRotation({}), options), std::invalid_argument);
}

} // namespace
