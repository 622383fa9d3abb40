// Data stacking and friction fits of the offline identification (algorithms.md "Offline
// identification", steps 1-2): exact data give the true parameters; the selection rules; bad input.
#include "core/identification/base_parameters.hpp"
#include "core/identification/friction_identification.hpp"
#include "core/identification/identification_data.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/telemetry/sample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace genu;

std::vector<std::string> parameterNames()
{
    std::vector<std::string> names;
    for (const auto n : model::gravityParameterNames()) {
        names.emplace_back(n);
    }
    return names;
}

// The twin's truth: CF1 with a platform 1.5 kg heavier than the CAD data.
model::RobotDescription truth()
{
    model::RobotDescription d = model::defaultRobotDescription();
    d.bodies[static_cast<std::size_t>(model::Body::Platform)].mass += 1.5;
    return d;
}

// A run along one generated trajectory whose forces are exactly what the stacking takes out of
// them: tau = G_true(q) + F_f(q_dot) + m_r q_ddot with q_dot, q_ddot as the stacking estimates
// them.
identification::RecordedRun exactRun(const model::RobotDescription& d,
    const std::vector<model::Pose>& poses, const identification::StackingOptions& o)
{
    identification::RecordedRun run;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        identification::RecordedSample s;
        s.t = 0.01 * static_cast<double>(k);
        s.q = model::actuatorLengths(d.geometry, poses[k]);
        run.push_back(s);
    }
    const auto v = identification::estimateVelocities(run, o.velocityHalfWindow);
    const auto a = identification::estimateAccelerations(run, o.velocityHalfWindow);
    const model::GravityParameters phi = model::gravityParameters(d.bodies);
    for (std::size_t k = 0; k < run.size(); ++k) {
        model::ActuatorVector reflected;
        for (int i = 0; i < 4; ++i) {
            reflected[i] = d.drives[static_cast<std::size_t>(i)].reflectedInertia;
        }
        run[k].tau = model::gravityForces(d.geometry, phi, poses[k]) +
            model::frictionForce(d.friction, v[k], o.frictionLaw) + reflected.cwiseProduct(a[k]);
    }
    return run;
}

TEST(IdentificationData, ExactDataGiveTheTrueBaseAndRelevantParameters)
{
    const model::RobotDescription d = truth();
    identification::StackingOptions o;
    identification::IdentificationTrajectoryOptions trajectories;
    trajectories.repetitions = 1;
    Eigen::MatrixXd w(0, model::kGravityParameterCount);
    Eigen::VectorXd t(0);
    for (const auto& trajectory : identification::identificationTrajectories(trajectories)) {
        const auto data = identification::stackGravityData(d.geometry, d.limits,
            exactRun(d, trajectory.poses, o), d.friction, d.drives, trajectory.poses.front(), o);
        const Eigen::Index r0 = w.rows();
        w.conservativeResize(r0 + data.w.rows(), Eigen::NoChange);
        t.conservativeResize(r0 + data.t.size());
        w.bottomRows(data.w.rows()) = data.w;
        t.tail(data.t.size()) = data.t;
    }
    const auto base = identification::identifyBaseParameters(
        w, identification::robotPriorityOrder(parameterNames()));
    ASSERT_EQ(base.rank, 15);
    const auto fit = identification::estimateLeastSquares(base.baseRegressor, t);
    const Eigen::VectorXd expected =
        identification::baseParameterValues(base, model::gravityParameters(d.bodies));
    for (Eigen::Index j = 0; j < expected.size(); ++j) {
        EXPECT_NEAR(fit.values(j), expected(j), 1e-6 * std::max(std::abs(expected(j)), 1e-3))
            << "base " << j;
    }
    const auto selection =
        identification::selectRelevantParameters(base.baseRegressor, fit.values, 0.95);
    EXPECT_EQ(selection.relevant.front(), 0) << "the moving mass leads";
    EXPECT_NEAR(fit.values(0), 15.6434, 1e-6 * 15.6434)
        << "m12 + m22 + m32 + m42 + m_m of the heavier twin";
}

identification::RecordedRun rampRun(std::size_t n, double speed)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    const model::ActuatorVector q0 = model::actuatorLengths(d.geometry, d.homePose);
    identification::RecordedRun run;
    for (std::size_t k = 0; k < n; ++k) {
        identification::RecordedSample s;
        s.t = 0.01 * static_cast<double>(k);
        s.q = q0 + model::ActuatorVector::Constant(speed * s.t);
        s.tau = model::ActuatorVector::Constant(10.0);
        run.push_back(s);
    }
    return run;
}

TEST(IdentificationData, VelocityAndAccelerationAreExactOnPolynomials)
{
    identification::RecordedRun run = rampRun(50, 0.01);
    for (auto& s : run) {
        s.q[1] += 0.5 * 0.2 * s.t * s.t;
    }
    const auto v = identification::estimateVelocities(run, 5);
    const auto a = identification::estimateAccelerations(run, 5);
    for (std::size_t k = 0; k < run.size(); ++k) {
        EXPECT_NEAR(v[k][0], 0.01, 1e-12);
        EXPECT_NEAR(a[k][0], 0.0, 1e-9);
        EXPECT_NEAR(a[k][1], 0.2, 1e-8);
        if (k >= 5 && k + 5 < run.size()) {
            EXPECT_NEAR(v[k][1], 0.01 + 0.2 * run[k].t, 1e-10)
                << "a centred window is exact for a parabola";
        }
    }
}

TEST(IdentificationData, SelectionLeavesOutHoldsFaultsSlowActuatorsAndDownsamples)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    identification::RecordedRun run = rampRun(100, 0.01);
    run[10].flags = telemetry::kFlagHold;
    run[20].flags = telemetry::kFlagFault;
    run[30].flags = telemetry::kFlagSaturated;
    identification::StackingOptions o;
    o.downsample = 1;
    const auto all = identification::stackGravityData(
        d.geometry, d.limits, run, d.friction, d.drives, d.homePose, o);
    EXPECT_EQ(all.samplesUsed, 97u);
    EXPECT_EQ(all.w.rows(), 4 * 97);
    o.downsample = 3;
    EXPECT_EQ(identification::stackGravityData(
                  d.geometry, d.limits, run, d.friction, d.drives, d.homePose, o)
                  .samplesUsed,
        33u);
    o.downsample = 1;
    o.minSpeed = 0.02;
    EXPECT_EQ(identification::stackGravityData(
                  d.geometry, d.limits, run, d.friction, d.drives, d.homePose, o)
                  .w.rows(),
        0)
        << "every actuator moves at 10 mm/s, below the threshold";
    o.minSpeed = 0.003;
    o.mode = identification::StackingMode::Static;
    EXPECT_EQ(identification::stackGravityData(
                  d.geometry, d.limits, run, d.friction, d.drives, d.homePose, o)
                  .samplesUsed,
        1u)
        << "the last sample of the one hold";
    // Accelerating samples (the moving links' inertia is not in the model) are left out.
    identification::RecordedRun accelerating = rampRun(100, 0.01);
    for (auto& s : accelerating) {
        s.q[0] += 0.5 * 0.1 * s.t * s.t;
    }
    o.mode = identification::StackingMode::Moving;
    const auto fast = identification::stackGravityData(
        d.geometry, d.limits, accelerating, d.friction, d.drives, d.homePose, o);
    EXPECT_EQ(fast.samplesUsed, 0u);
    EXPECT_EQ(fast.samplesAccelerating, 100u);
    // T = tau - F_f: the sign law at 10 mm/s.
    const double expected = 10.0 - (d.friction[0].coulomb + d.friction[0].viscous * 0.01);
    EXPECT_NEAR(all.t(0), expected, 1e-9);
}

TEST(IdentificationData, BadRunsAreRejectedNamingTheSample)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    identification::RecordedRun run = rampRun(20, 0.01);
    run[4].tau[2] = std::numeric_limits<double>::quiet_NaN();
    try {
        (void)identification::stackGravityData(
            d.geometry, d.limits, run, d.friction, d.drives, d.homePose);
        FAIL() << "NaN accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("sample 5"), std::string::npos) << e.what();
    }
    run = rampRun(20, 0.01);
    run[7].t = run[6].t;
    EXPECT_THROW((void)identification::estimateVelocities(run, 3), std::invalid_argument);
    identification::StackingOptions o;
    o.downsample = 0;
    EXPECT_THROW((void)identification::stackGravityData(
                     d.geometry, d.limits, rampRun(20, 0.01), d.friction, d.drives, d.homePose, o),
        std::invalid_argument);
}

TEST(FrictionFit, RecoversCoulombAndViscousExactlyFromNoiseFreeRuns)
{
    std::vector<double> v, f;
    for (const double speed : {0.005, 0.01, 0.02, -0.005, -0.01, -0.02}) {
        for (int k = 0; k < 10; ++k) {
            v.push_back(speed);
            f.push_back(25.0 * (speed > 0 ? 1.0 : -1.0) + 100.0 * speed + 0.7);
        }
    }
    const identification::FrictionFit fit = identification::fitFriction(v, f);
    EXPECT_NEAR(fit.coulomb, 25.0, 1e-9);
    EXPECT_NEAR(fit.viscous, 100.0, 1e-7);
    EXPECT_NEAR(fit.offset, 0.7, 1e-9);
    EXPECT_LT(fit.coulombStandardDeviation, 1e-9);
    EXPECT_EQ(fit.samples, 60u);
}

TEST(FrictionFit, TakesTheGravityModelsErrorAlongTheStrokeOutOfTheViscousTerm)
{
    // The gravity model is off by a smooth function of the length (as on a twin whose masses are
    // off the CAD data), and the runs do not cover the stroke alike: the slow ones go out over its
    // lower half and come back over its upper half, the fast ones cover all of it. An offset alone
    // leaves that error to the Coulomb and viscous terms; whatever part of the stroke each run
    // covers, the cubic in the length takes it out.
    std::vector<double> v, f, q;
    const auto gravityError = [](double length) { return 6.0 * std::sin(8.0 * length) + 2.0; };
    for (const double speed : {0.005, 0.01, 0.02, -0.005, -0.01, -0.02}) {
        const bool slow = std::abs(speed) < 0.015;
        const double reach = slow ? 0.1 : 0.2;
        const double from = slow && speed < 0.0 ? 0.8 : 0.7;
        for (int k = 0; k <= 40; ++k) {
            const double length = from + reach * k / 40.0;
            v.push_back(speed);
            q.push_back(length);
            f.push_back(25.0 * (speed > 0 ? 1.0 : -1.0) + 100.0 * speed + gravityError(length));
        }
    }
    const identification::FrictionFit offsetOnly = identification::fitFriction(v, f);
    const identification::FrictionFit alongTheStroke = identification::fitFriction(v, f, q);
    EXPECT_GT(std::abs(offsetOnly.viscous - 100.0), 10.0); // the error this fit takes out
    EXPECT_NEAR(alongTheStroke.viscous, 100.0, 2.0);
    EXPECT_NEAR(alongTheStroke.coulomb, 25.0, 0.05);
    EXPECT_THROW((void)identification::fitFriction(v, f, {0.7}), std::invalid_argument);
}

TEST(FrictionFit, NeedsBothDirectionsTwoSpeedsAndFiniteData)
{
    EXPECT_THROW(
        (void)identification::fitFriction({0.01, 0.02}, {26.0, 27.0}), std::invalid_argument);
    EXPECT_THROW(
        (void)identification::fitFriction({0.01, 0.01, -0.01, -0.01}, {26.0, 26.0, -26.0, -26.0}),
        std::invalid_argument);
    EXPECT_THROW((void)identification::fitFriction({0.01, -0.01, std::nan("")}, {1.0, 2.0, 3.0}),
        std::invalid_argument);
    EXPECT_THROW((void)identification::fitFriction({0.01}, {1.0, 2.0}), std::invalid_argument);
}

} // namespace
