#include "core/trajectory/protocols.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;

struct Peaks {
    double linear = 0.0;
    double angular = 0.0;
};

Peaks peakSpeeds(const Trajectory& t)
{
    Peaks p;
    for (double time = 0.0; time <= t.duration(); time += 0.005) {
        const TrajectorySample s = t.sample(time);
        p.linear = std::max(p.linear, std::hypot(s.poseRate(0), s.poseRate(1)));
        p.angular = std::max({p.angular, std::abs(s.poseRate(2)), std::abs(s.poseRate(3))});
    }
    return p;
}

TEST(ProtocolTemplates, EveryTypeStartsAndEndsAtRestAtTheSamePoseWithinClinicalSpeeds)
{
    const std::vector<ProtocolTemplate> templates = protocolTemplates();
    ASSERT_EQ(templates.size(), 6u);
    for (const ProtocolTemplate& p : templates) {
        const Trajectory& t = p.trajectory;
        ASSERT_FALSE(t.empty()) << p.name;
        EXPECT_LT((t.startPose() - t.endPose()).cwiseAbs().maxCoeff(), 1e-12) << p.name;
        EXPECT_EQ(t.sample(0.0).poseRate.norm(), 0.0) << p.name;
        EXPECT_LT(t.sample(t.duration() - 1e-9).poseRate.norm(), 1e-6) << p.name;
        const Peaks peaks = peakSpeeds(t);
        EXPECT_LE(peaks.linear, kClinicalLinearSpeed) << p.name;
        EXPECT_LE(peaks.angular, kClinicalAngularSpeed) << p.name;
        EXPECT_GT(peaks.linear + peaks.angular, 0.0) << p.name;
    }
}

TEST(FlexionExtension, FollowsTheLowerHalfEllipseWithWarmUpAndRepetitions)
{
    FlexionExtensionParameters p;
    p.common.repetitions = 2;
    const Trajectory t = flexionExtension(p);
    double xMin = 1.0, xMax = -1.0, xWarmUpMax = -1.0;
    int lastRepetition = -1;
    for (double time = 0.0; time <= t.duration(); time += 0.01) {
        const TrajectorySample s = t.sample(time);
        const double c = (s.pose(0) - p.centreX) / p.semiAxisX;
        // On the ellipse, below its centre, theta following x.
        EXPECT_NEAR(c * c + std::pow((s.pose(1) - p.centreZ) / p.semiAxisZ, 2), 1.0, 1e-9);
        EXPECT_LE(s.pose(1), p.centreZ + 1e-12);
        EXPECT_NEAR(s.pose(2), p.thetaCentre + p.thetaFollowing * c, 1e-12);
        if (s.stage == 0) {
            xWarmUpMax = std::max(xWarmUpMax, s.pose(0));
        } else {
            xMin = std::min(xMin, s.pose(0));
            xMax = std::max(xMax, s.pose(0));
            lastRepetition = s.repetition;
        }
    }
    EXPECT_NEAR(xMin, p.centreX - p.semiAxisX, 1e-6);
    EXPECT_NEAR(xMax, p.centreX + p.semiAxisX, 1e-6);
    EXPECT_NEAR(xWarmUpMax,
        p.centreX + p.semiAxisX * std::cos(M_PI * (1.5 + 0.5 * p.common.warmUpAmplitude)), 1e-6);
    EXPECT_EQ(lastRepetition, 1);
}

TEST(FlexionExtension, WithRotationsMovesPsiToo)
{
    const FlexionExtensionParameters p = flexionExtensionWithRotationsDefaults();
    const Trajectory t = flexionExtension(p);
    double psiMax = 0.0;
    for (double time = 0.0; time <= t.duration(); time += 0.01) {
        psiMax = std::max(psiMax, std::abs(t.sample(time).pose(3)));
    }
    EXPECT_NEAR(psiMax, p.psiFollowing, 1e-6);
}

TEST(ProtocolCommon, SpeedAboveTheClinicalDefaultNeedsConfirmation)
{
    KneeRotationParameters p;
    p.common.speed.angular = 5.0 * kDegree;
    EXPECT_THROW(kneeRotation(p), std::invalid_argument);
    p.common.highSpeedConfirmed = true;
    const Trajectory t = kneeRotation(p);
    EXPECT_GT(peakSpeeds(t).angular, 4.9 * kDegree);
    FlexionExtensionParameters f;
    f.common.speed.linear = 0.03;
    EXPECT_THROW(flexionExtension(f), std::invalid_argument);
    f.common.repetitions = 0;
    f.common.highSpeedConfirmed = true;
    EXPECT_THROW(flexionExtension(f), std::invalid_argument);
}

TEST(KneeRotation, MovesOnlyPsiBetweenInternalAndExternalRotation)
{
    const KneeRotationParameters p;
    const Trajectory t = kneeRotation(p);
    double psiMin = 0.0, psiMax = 0.0;
    for (double time = 0.0; time <= t.duration(); time += 0.01) {
        const TrajectorySample s = t.sample(time);
        EXPECT_EQ(s.pose(0), p.x);
        EXPECT_EQ(s.pose(1), p.z);
        EXPECT_EQ(s.pose(2), p.theta);
        psiMin = std::min(psiMin, s.pose(3));
        psiMax = std::max(psiMax, s.pose(3));
    }
    EXPECT_NEAR(psiMin, -p.internalRotation, 1e-12);
    EXPECT_NEAR(psiMax, p.externalRotation, 1e-12);
}

TEST(AnkleRotation, MovesOnlyTheta)
{
    const AnkleRotationParameters p;
    const Trajectory t = ankleRotation(p);
    double thetaMin = p.thetaCentre, thetaMax = p.thetaCentre;
    for (double time = 0.0; time <= t.duration(); time += 0.01) {
        const TrajectorySample s = t.sample(time);
        EXPECT_EQ(s.pose(3), p.psi);
        EXPECT_EQ(s.pose(0), p.x);
        thetaMin = std::min(thetaMin, s.pose(2));
        thetaMax = std::max(thetaMax, s.pose(2));
    }
    EXPECT_NEAR(thetaMin, p.thetaCentre - p.plantarFlexion, 1e-12);
    EXPECT_NEAR(thetaMax, p.thetaCentre + p.dorsalFlexion, 1e-12);
}

TEST(Lachman, TranslatesAnteriorlyBySixMillimetresAtTheTestSpeedAndHolds)
{
    const LachmanParameters p;
    const Trajectory t = lachman(p);
    const Pose start = t.startPose();
    // The knee at 25 deg on the arc: theta = theta0 + flexion.
    EXPECT_NEAR(start(2), p.arc.theta0 + p.flexion, 1e-15);
    const Eigen::Vector2d anterior(std::cos(start(2)), -std::sin(start(2)));
    double furthest = 0.0, speed = 0.0, heldAtFurthest = 0.0;
    for (double time = 0.0; time <= t.duration(); time += 0.001) {
        const TrajectorySample s = t.sample(time);
        const Eigen::Vector2d d(s.pose(0) - start(0), s.pose(1) - start(1));
        EXPECT_NEAR(d.dot(Eigen::Vector2d(anterior(1), -anterior(0))), 0.0, 1e-12); // along a only
        furthest = std::max(furthest, d.dot(anterior));
        speed = std::max(speed, std::hypot(s.poseRate(0), s.poseRate(1)));
        if (s.holding && d.dot(anterior) > 0.0059) {
            heldAtFurthest += 0.001;
        }
    }
    EXPECT_NEAR(furthest, 0.006, 1e-9);
    EXPECT_LE(speed, 0.003);
    EXPECT_GT(speed, 0.0029);
    EXPECT_NEAR(heldAtFurthest, p.common.repetitions * p.holdAtTranslation, 0.01);
}

TEST(Lachman, RejectsParametersOutsideTheTest)
{
    LachmanParameters p;
    p.translation = 0.02;
    EXPECT_THROW(lachman(p), std::invalid_argument);
    p = {};
    p.flexion = 45.0 * kDegree;
    EXPECT_THROW(lachman(p), std::invalid_argument);
    p = {};
    p.translationSpeed = 0.01;
    EXPECT_THROW(lachman(p), std::invalid_argument);
}

TEST(PivotShift, FlexesAlongTheKneeArcWithInternalRotationAndAnteriorOffset)
{
    const PivotShiftParameters p;
    const Trajectory t = pivotShift(p);
    double phiMax = -1.0, rate = 0.0;
    for (double time = 0.0; time <= t.duration(); time += 0.005) {
        const TrajectorySample s = t.sample(time);
        rate = std::max(rate, std::abs(s.poseRate(2)));
        if (s.stage != 1) {
            continue;
        }
        EXPECT_NEAR(s.pose(3), -p.internalRotation, 1e-12);
        const double phi = s.pose(2) - p.arc.theta0;
        phiMax = std::max(phiMax, phi);
        // P - d a = K + L (sin phi, -cos phi).
        const double ax = std::cos(s.pose(2)) * std::cos(s.pose(3)),
                     az = -std::sin(s.pose(2)) * std::cos(s.pose(3));
        EXPECT_NEAR(s.pose(0) - p.anteriorOffset * ax,
            p.arc.kneeX + p.arc.shankLength * std::sin(phi), 1e-12);
        EXPECT_NEAR(s.pose(1) - p.anteriorOffset * az,
            p.arc.kneeZ - p.arc.shankLength * std::cos(phi), 1e-12);
    }
    EXPECT_NEAR(phiMax, p.flexionEnd, 1e-9);
    EXPECT_LE(rate, 2.0 * kDegree);
    PivotShiftParameters fast;
    fast.common.speed.angular = 3.0 * kDegree;
    fast.common.highSpeedConfirmed = true;
    EXPECT_THROW(pivotShift(fast), std::invalid_argument);
    PivotShiftParameters offset;
    offset.anteriorOffset = 0.008;
    EXPECT_THROW(pivotShift(offset), std::invalid_argument);
}

TEST(PaperExperiment, RunsFiveStagesWithHoldsAndTheScheduledPayloads)
{
    const PaperExperimentParameters p;
    const Scenario s = paperExperiment(p);
    EXPECT_NEAR(s.trajectory.duration(), 580.0, 1e-9);
    const double holds[4] = {100.0, 220.0, 340.0, 460.0};
    for (int k = 0; k < 4; ++k) {
        for (double dt : {0.01, 10.0, 19.99}) {
            const TrajectorySample hold = s.trajectory.sample(holds[k] + dt);
            EXPECT_TRUE(hold.holding);
            EXPECT_EQ(hold.stage, k + 2);
            EXPECT_LT((hold.pose - p.centre).norm(), 1e-12); // horizontal: theta = psi = 0
            EXPECT_EQ(hold.poseRate.norm(), 0.0);
        }
        const TrajectorySample moving = s.trajectory.sample(holds[k] + 50.0);
        EXPECT_FALSE(moving.holding);
        EXPECT_EQ(moving.stage, k + 2);
    }
    EXPECT_EQ(s.trajectory.sample(50.0).stage, 1);
    EXPECT_EQ(s.payloadAt(99.9).mass, 0.0);
    EXPECT_EQ(s.payloadAt(100.0).mass, 25.0);
    EXPECT_EQ(s.payloadAt(219.9).mass, 25.0);
    EXPECT_EQ(s.payloadAt(220.0).mass, 0.0);
    EXPECT_EQ(s.payloadAt(340.0).mass, 15.0);
    EXPECT_EQ(s.payloadAt(460.0).mass, 0.0);
    EXPECT_EQ(s.payloadAt(579.0).mass, 0.0);
    // Sinusoidal motion around the centre: x spans its amplitude in every stage.
    double xMax = 0.0;
    for (double time = 120.0; time < 220.0; time += 0.01) {
        xMax = std::max(xMax, s.trajectory.sample(time).pose(0) - p.centre(0));
    }
    EXPECT_NEAR(xMax, p.amplitude(0), 1e-4);
}

} // namespace
