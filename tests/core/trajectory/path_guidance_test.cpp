#include "core/trajectory/path_guidance.hpp"

#include "tests/support/cf1_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;
using genu::test::cf1;

// Two strokes of 5 cm along x (4.7 s each) with a planned hold between them: a path that turns
// back.
Trajectory strokes()
{
    Trajectory t;
    const Pose a(-0.025, 0.7, 0, 0);
    const Pose b(0.025, 0.7, 0, 0);
    t.appendMove(PathSegment::line(a, b), {}, 0, 0);
    t.appendHold(1.0, 0, 0);
    t.appendMove(PathSegment::line(b, a), {}, 0, 0);
    return t;
}

double peakSpeed(const Trajectory& t)
{
    double peak = 0.0;
    for (double s = 0.0; s <= t.duration(); s += 0.01) {
        const TrajectorySample p = t.sample(s);
        peak =
            std::max(peak, actuatorReference(cf1(), p.pose, p.poseRate).qDot.cwiseAbs().maxCoeff());
    }
    return peak;
}

GuidanceSettings guided(double g, double rampPerSecond = 1.0)
{
    GuidanceSettings s;
    s.enabled = true;
    s.guidance = g;
    s.rampPerSecond = rampPerSecond;
    return s;
}

// The player and the guidance as the supervisor runs them in a guided exercise, with a platform
// that is wherever the test puts it. The guidance engages at once unless the ramp is given.
struct Rig {
    explicit Rig(double g, double rampPerSecond = 1e6) : Rig(guided(g, rampPerSecond)) { }
    explicit Rig(const GuidanceSettings& settings)
        : path(strokes()), player(cf1()), guidance(settings)
    {
        player.load(path);
        player.rampRate(1.0, 0.0);
        guidance.setPathPeakSpeed(peakSpeed(path));
        guidance.advance(player.reference(), player.reference().q, false, 0.0);
    }
    const Reference& step(const ActuatorVector& q, const ActuatorVector& qDot, bool engaged = true)
    {
        if (engaged) {
            player.setRate(guidance.rate(player.reference(), q, qDot, player.rate(), dt),
                guidance.speedLimit(), guidance.settings().accelerationLimit,
                guidance.isokinetic() ? guidance.settings().isokineticSpeed : 0.0);
        }
        const Reference& r = player.step(dt);
        guidance.advance(r, q, engaged, dt);
        return r;
    }
    Trajectory path;
    TrajectoryPlayer player;
    PathGuidance guidance;
    double dt = 0.01;
};

TEST(PathGuidance, AtFullGuidanceThePathKeepsItsTimingAndThePdSeesTheWholeError)
{
    Rig rig(1.0);
    for (int k = 0; k < 300; ++k) {
        const Reference r = rig.player.reference();
        // A patient 3 mm ahead of the path and pushing on: full guidance does not follow.
        const ActuatorVector q = r.q + 0.003 * r.qDirection;
        const Reference& next = rig.step(q, r.qDot * 1.5);
        EXPECT_DOUBLE_EQ(rig.player.rate(), 1.0);
        const ActuatorVector e = q - next.q;
        EXPECT_LT((rig.guidance.shaped(e) - e).norm(), 1e-15);
    }
    EXPECT_NEAR(rig.player.pathTime(), 3.0, 1e-9);
}

TEST(PathGuidance, AtNoGuidanceTheReferenceFollowsAPatientWhoLeadsAndNeverPullsOne)
{
    Rig rig(0.0);
    // The platform moves along the path at a pace of its own: 1.3 times the planned one for 2 s,
    // then stands still.
    double patientTime = 0.0;
    for (int k = 0; k < 400; ++k) {
        const double rate = k < 200 ? 1.3 : 0.0;
        patientTime += rate * rig.dt;
        const TrajectorySample p = rig.path.sample(patientTime);
        const ActuatorReference a = actuatorReference(cf1(), p.pose, p.poseRate * rate);
        const Reference& r = rig.step(a.q, a.qDot);
        if (k == 190) {
            // The reference has caught up with the patient: what the PD pushes against is the lag.
            EXPECT_LT((a.q - r.q).cwiseAbs().maxCoeff(), 0.0002);
        }
        if (k >= 200 + 30) {
            // Stopped: the virtual mass may coast a little past the patient, but nothing pulls
            // (once the stiffness along the path has gone to g's, at kAlongChangePerSecond).
            EXPECT_LT(rig.guidance.shaped(a.q - r.q).norm(), 1e-12) << k;
        }
    }
    EXPECT_NEAR(rig.player.pathTime(), patientTime, 0.15);
    EXPECT_EQ(rig.player.rate(), 0.0); // stopped with the patient
}

TEST(PathGuidance, PartialGuidanceCarriesAPassiveLegAtItsShareOfThePace)
{
    Rig rig(0.4);
    for (int k = 0; k < 300; ++k) {
        const Reference r = rig.player.reference();
        // A passive leg a little behind the reference, where the robot's push carries it.
        rig.step(r.q - 0.0005 * r.qDirection, r.qDot);
    }
    EXPECT_NEAR(rig.player.rate(), 0.4, 1e-3);
}

TEST(PathGuidance, TheReferenceNeverRunsBackwardsNorFasterThanTheSpeedLimit)
{
    Rig rig(0.0);
    double previous = rig.player.pathTime();
    double fastest = 0.0;
    double held = -1.0;
    for (int k = 0; k < 400; ++k) {
        const Reference r = rig.player.reference();
        // Pushing back for 2 s, then racing ahead: 2 cm in front of the reference.
        const ActuatorVector ahead = r.qDirection * (k < 200 ? -0.01 : 0.02);
        const ActuatorVector qDot = k < 200 ? ActuatorVector(ActuatorVector::Zero()) : r.qDot;
        const Reference& next = rig.step(r.q + ahead, qDot);
        EXPECT_GE(rig.player.pathTime(), previous);
        previous = rig.player.pathTime();
        fastest = std::max(fastest, next.qDot.cwiseAbs().maxCoeff());
        if (k == 100) {
            held = rig.player.pathTime();
        }
        if (k == 199) {
            // Pushed back: it came to rest (from the rate it started with) and stayed there.
            EXPECT_EQ(rig.player.pathTime(), held);
            EXPECT_LT(held, 0.2);
        }
    }
    EXPECT_LE(fastest, rig.guidance.speedLimit() * (1.0 + 1e-9));
    EXPECT_GT(fastest, 0.9 * rig.guidance.speedLimit()); // the limit, not something slower
}

TEST(PathGuidance, GuidanceChangesWithoutABumpAndGoesToFullWhenNotEngaged)
{
    Rig rig(1.0, 1.0);
    ASSERT_TRUE(rig.guidance.setGuidance(0.2));
    ASSERT_EQ(rig.guidance.target(), 0.2);
    double previous = rig.guidance.guidance();
    int ticks = 0;
    while (rig.guidance.guidance() > 0.2) {
        const Reference r = rig.player.reference();
        rig.step(r.q, r.qDot);
        EXPECT_LE(previous - rig.guidance.guidance(),
            rig.guidance.settings().rampPerSecond * rig.dt + 1e-12);
        previous = rig.guidance.guidance();
        ASSERT_LT(++ticks, 1000);
    }
    EXPECT_GE(ticks, 79); // 0.8 at 1 per second
    for (int k = 0; k < 100; ++k) {
        const Reference r = rig.player.reference();
        rig.step(r.q, r.qDot, false); // a pause, a stop, a transfer, the weighing
    }
    EXPECT_EQ(rig.guidance.guidance(), 1.0);
    EXPECT_EQ(rig.guidance.target(), 0.2); // the therapist's setting is kept for the next run
    EXPECT_FALSE(rig.guidance.setGuidance(std::nan("")));
    EXPECT_TRUE(rig.guidance.setGuidance(7.0));
    EXPECT_EQ(rig.guidance.target(), 1.0);

    PathGuidance unguided;
    EXPECT_FALSE(unguided.setGuidance(0.5)); // not a guided exercise
}

TEST(PathGuidance, ThePdSeesTheShareOfTheErrorAcrossThePathAndAllOfItAlong)
{
    Rig rig(0.0);
    ASSERT_TRUE(rig.guidance.setGuidance(0.25));
    for (int k = 0; k < 200; ++k) {
        const Reference r = rig.player.reference();
        rig.step(r.q + 0.005 * r.qDirection, r.qDot); // leading, well ahead
    }
    ASSERT_DOUBLE_EQ(rig.guidance.guidance(), 0.25);
    const Reference& r = rig.player.reference();
    const ActuatorVector u = r.qDirection;
    ActuatorVector across = ActuatorVector(1.0, -2.0, 0.5, 0.3);
    across -= across.dot(u) * u;
    const ActuatorVector e = 0.004 * u + 0.001 * across;
    EXPECT_LT((rig.guidance.along(e) - 0.004 * u).norm(), 1e-12);
    EXPECT_NEAR(rig.guidance.across(e), 0.001 * across.norm(), 1e-12);
    EXPECT_LT((rig.guidance.shaped(e) - (0.004 * u + 0.25 * 0.001 * across)).norm(), 1e-12);
}

TEST(PathGuidance, ThePlannedHoldKeepsTheProtocolsTimeAndTheStrokesLine)
{
    Rig rig(0.0);
    // A patient who leads the first stroke to its end, then rests.
    double patientTime = 0.0;
    bool sawHold = false;
    for (int k = 0; k < 2000 && rig.player.pathTime() < rig.path.duration(); ++k) {
        const Reference& now = rig.player.reference();
        const bool inHold = now.plannedHold;
        if (inHold && !sawHold) {
            sawHold = true;
            patientTime = rig.player.pathTime();
        }
        if (!sawHold) {
            patientTime += 1.2 * rig.dt;
        }
        const TrajectorySample p = rig.path.sample(patientTime);
        const ActuatorReference a = actuatorReference(cf1(), p.pose, Pose::Zero());
        const double before = rig.player.pathTime();
        rig.step(a.q, ActuatorVector::Zero());
        if (inHold) {
            EXPECT_GT(rig.player.pathTime() - before, 0.0); // the hold's time runs
        }
        // Whether on the stroke, in the hold or turning back, the stroke's line is the direction.
        EXPECT_TRUE(rig.guidance.hasDirection());
    }
    EXPECT_TRUE(sawHold);
    // After the hold the patient rests: the reference went through the hold and stopped soon after
    // the return stroke began.
    EXPECT_LT(rig.player.rate(), 0.05);
}

GuidanceSettings isokinetic(double speed, double rampPerSecond = 1e6)
{
    GuidanceSettings s = guided(0.0, rampPerSecond);
    s.isokineticSpeed = speed;
    return s;
}

TEST(PathGuidance, AnIsokineticReferenceNeverMovesTheCentreFasterThanTheSetSpeed)
{
    // The strokes' centre peaks at 1.875 times its mean (minimum jerk): 5 cm in 4.7 s.
    constexpr double kSet = 0.012; // m/s, below the stroke's peak of about 20 mm/s
    Rig rig(isokinetic(kSet));
    ASSERT_TRUE(rig.guidance.isokinetic());
    // A patient who leads at 1.4 times the planned pace, always a little ahead of the reference.
    double fastest = 0.0;
    int atTheSetSpeed = 0;
    for (int k = 0; k < 400 && !rig.player.reference().plannedHold; ++k) {
        const Reference r = rig.player.reference();
        const Reference& next =
            rig.step(r.q + 0.003 * r.qDirection, r.qDot * 1.4 + 0.01 * r.qDirection);
        const double speed = rig.player.rate() * next.centrePace;
        fastest = std::max(fastest, speed);
        atTheSetSpeed += speed > 0.98 * kSet ? 1 : 0;
    }
    EXPECT_LE(fastest, 1.02 * kSet);
    EXPECT_GT(atTheSetSpeed, 100); // held at it, not below
    // Not isokinetic, the same patient takes the reference faster.
    Rig free(0.0);
    double freeFastest = 0.0;
    for (int k = 0; k < 400 && !free.player.reference().plannedHold; ++k) {
        const Reference r = free.player.reference();
        const Reference& next =
            free.step(r.q + 0.003 * r.qDirection, r.qDot * 1.4 + 0.01 * r.qDirection);
        freeFastest = std::max(freeFastest, free.player.rate() * next.centrePace);
    }
    EXPECT_GT(freeFastest, 1.3 * kSet);
}

TEST(PathGuidance, AnIsokineticHoldStiffensWithoutABumpAsTheGuidanceInForceLeavesFull)
{
    GuidanceSettings settings = isokinetic(0.012, 1.0);
    settings.isokineticStiffness = 4.0;
    Rig rig(settings);
    const Reference r = rig.player.reference();
    ActuatorVector across = ActuatorVector(1.0, -2.0, 0.5, 0.3);
    across -= across.dot(r.qDirection) * r.qDirection;
    // Ahead and across the path, and behind it: the leg is held in every direction alike.
    const ActuatorVector e = 0.002 * r.qDirection + 0.001 * across;
    EXPECT_LT((rig.guidance.shaped(e) - e).norm(), 1e-15); // not engaged yet: the tracking PD
    ActuatorVector last = rig.guidance.shaped(e);
    for (int k = 0; k < 150; ++k) {
        rig.step(rig.player.reference().q, ActuatorVector::Zero());
        const ActuatorVector now = rig.guidance.shaped(e);
        // 3 (the extra stiffness) times the guidance's ramp of 1/s, per tick of 10 ms.
        EXPECT_LE((now - last).norm(), 3.0 * 1.0 * rig.dt * e.norm() * (1.0 + 1e-9)) << k;
        last = now;
    }
    ASSERT_DOUBLE_EQ(rig.guidance.guidance(), 0.0);
    EXPECT_LT((rig.guidance.shaped(e) - 4.0 * e).norm(), 1e-15);
    EXPECT_LT((rig.guidance.shaped(-e) + 4.0 * e).norm(), 1e-15);
}

TEST(PathGuidance, AResistedReferenceTrailsTheLegByTheLeadAtWhichThePdPushesBackTheForce)
{
    GuidanceSettings settings = guided(0.0, 1.0);
    settings.resistanceN = 10.0;
    Rig rig(settings);
    const ActuatorVector kp(5800.0, 5800.0, 5800.0, 65000.0); // the paper's gains
    rig.guidance.setStiffness(kp);
    ASSERT_TRUE(rig.guidance.resisted());
    double lastTrail = 0.0;
    double largestStep = 0.0;
    for (int k = 0; k < 250 && !rig.player.reference().plannedHold; ++k) {
        const Reference r = rig.player.reference();
        // A patient who leads at the planned pace, ahead of the reference by what it trails.
        rig.step(r.q + rig.guidance.trail() * r.qDirection, r.qDot);
        largestStep = std::max(largestStep, std::abs(rig.guidance.trail() - lastTrail));
        lastTrail = rig.guidance.trail();
    }
    // Grown with 1 - g in force at no more than its rate, to the lead where the PD's force along
    // the path at the centre is the set one (or the cap).
    EXPECT_LE(largestStep, settings.trailRatePerSecond * rig.dt * (1.0 + 1e-9));
    EXPECT_GT(rig.guidance.trail(), 0.0);
    EXPECT_LE(rig.guidance.trail(), settings.maxTrail);
    if (rig.guidance.trail() < settings.maxTrail) {
        EXPECT_NEAR(rig.guidance.trailForce(), settings.resistanceN, 0.05 * settings.resistanceN);
    }
    // Not resisted, nothing trails.
    Rig free(0.0);
    free.guidance.setStiffness(kp);
    for (int k = 0; k < 100; ++k) {
        const Reference r = free.player.reference();
        free.step(r.q, r.qDot);
    }
    EXPECT_EQ(free.guidance.trail(), 0.0);
}

TEST(PathGuidance, SettingsOutOfRangeAreRejected)
{
    GuidanceSettings resisted = guided(0.0);
    resisted.resistanceN = -1.0;
    EXPECT_FALSE(validGuidanceSettings(resisted));
    EXPECT_TRUE(validGuidanceSettings(isokinetic(0.02)));
    GuidanceSettings iso = isokinetic(-0.01);
    EXPECT_FALSE(validGuidanceSettings(iso));
    iso = isokinetic(0.02);
    iso.isokineticStiffness = 0.5;
    EXPECT_FALSE(validGuidanceSettings(iso));
    EXPECT_TRUE(validGuidanceSettings(guided(0.3)));
    GuidanceSettings s = guided(1.2);
    EXPECT_FALSE(validGuidanceSettings(s));
    s = guided(0.3);
    s.speedLimit = 0.5;
    EXPECT_FALSE(validGuidanceSettings(s));
    s = guided(0.3);
    s.corridorHalfWidth = 0.0;
    EXPECT_FALSE(validGuidanceSettings(s));
    s = guided(0.3);
    s.followSeconds = std::nan("");
    EXPECT_FALSE(validGuidanceSettings(s));
}

} // namespace
