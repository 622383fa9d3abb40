// The offline identification on the digital twin (algorithms.md "Offline identification"): the
// generated friction protocol recovers the twin's friction; the TRR trajectories run on the twin
// give the base and relevant parameters of the twin's inertial data.
#include "hardware/identification_runs.hpp"

#include "core/identification/base_parameters.hpp"
#include "core/identification/identification_data.hpp"
#include "core/identification/identification_trajectories.hpp"
#include "core/identification/relevant_parameters.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/telemetry/sample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace genu;

TEST(FrictionIdentification, RecoversTheTwinsFrictionWithinFivePercent)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    const hardware::FrictionProtocol protocol = hardware::frictionProtocol(d);
    hardware::SimRobotSettings twin;
    twin.truth = d;
    twin.integrator = hardware::SimIntegrator::Heun;
    const identification::RecordedRun run =
        hardware::runOnTwin(twin, d, protocol.path, hardware::identificationGains(d));
    const auto fits = identification::identifyFriction(d.geometry,
        model::gravityParameters(d.bodies), run, protocol.segments, protocol.path.pose.front());
    for (std::size_t i = 0; i < fits.size(); ++i) {
        EXPECT_GT(fits[i].samples, 1000u);
        EXPECT_LT(fits[i].coulombStandardDeviation, 0.01 * d.friction[i].coulomb);
        EXPECT_NEAR(fits[i].coulomb, d.friction[i].coulomb, 0.05 * d.friction[i].coulomb)
            << "actuator " << i + 1;
        EXPECT_NEAR(fits[i].viscous, d.friction[i].viscous, 0.05 * d.friction[i].viscous)
            << "actuator " << i + 1;
    }
}

std::vector<std::string> parameterNames()
{
    std::vector<std::string> names;
    for (const auto n : model::gravityParameterNames()) {
        names.emplace_back(n);
    }
    return names;
}

// The nine generated trajectories run on the twin, stacked.
identification::StackedData trrOnTwin(const hardware::SimRobotSettings& twin,
    const model::RobotDescription& believed, const std::array<model::Friction, 4>& friction,
    model::FrictionLaw law, double noiseFraction, std::uint64_t seed)
{
    identification::IdentificationTrajectoryOptions o;
    o.repetitions = 1;
    identification::StackedData all;
    identification::StackingOptions stacking;
    stacking.frictionLaw = law;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (const auto& trajectory : identification::identificationTrajectories(o)) {
        const hardware::ReferencePath path =
            hardware::poseReference(believed.geometry, trajectory.poses, 0.01);
        identification::RecordedRun run =
            hardware::runOnTwin(twin, believed, path, hardware::identificationGains(believed));
        if (noiseFraction > 0.0) {
            model::ActuatorVector rms = model::ActuatorVector::Zero();
            for (const auto& s : run) {
                rms += s.tau.cwiseAbs2();
            }
            rms = (rms / static_cast<double>(run.size())).cwiseSqrt();
            for (auto& s : run) {
                for (int i = 0; i < 4; ++i) {
                    s.tau[i] += noiseFraction * rms[i] * normal(rng);
                }
            }
        }
        const identification::StackedData d = identification::stackGravityData(believed.geometry,
            believed.limits, run, friction, believed.drives, path.pose.front(), stacking);
        const Eigen::Index r0 = all.w.rows();
        all.w.conservativeResize(r0 + d.w.rows(), model::kGravityParameterCount);
        all.t.conservativeResize(r0 + d.t.size());
        all.w.bottomRows(d.w.rows()) = d.w;
        all.t.tail(d.t.size()) = d.t;
        all.rowSample.insert(all.rowSample.end(), d.rowSample.begin(), d.rowSample.end());
        all.rowActuator.insert(all.rowActuator.end(), d.rowActuator.begin(), d.rowActuator.end());
        all.samplesWithoutPose += d.samplesWithoutPose;
        all.samples += d.samples;
        all.samplesUsed += d.samplesUsed;
    }
    return all;
}

TEST(IdentificationRuns, HoldReferenceRestsAtEveryPoseAndMovesBetweenThem)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    const std::vector<model::Pose> poses{model::Pose(0.0, 0.70, 0.1, 0.0),
        model::Pose(0.02, 0.71, 0.1, 0.0), model::Pose(0.02, 0.71, 0.15, 0.05)};
    const hardware::ReferencePath path =
        hardware::holdReference(d.geometry, poses, 0.01, 0.02, 1.0);
    std::size_t holds = 0, runs = 0;
    for (std::size_t k = 0; k < path.q.size(); ++k) {
        if ((path.flags[k] & telemetry::kFlagHold) != 0u) {
            ++holds;
            EXPECT_EQ(path.qDot[k], model::ActuatorVector::Zero());
        }
        const bool holdStarts = k > 0 && (path.flags[k] & telemetry::kFlagHold) != 0u &&
            (path.flags[k - 1] & telemetry::kFlagHold) == 0u;
        runs += holdStarts ? 1 : 0;
    }
    EXPECT_EQ(holds, 300u) << "three holds of 1 s at 100 Hz";
    EXPECT_EQ(runs, 2u);
    EXPECT_LT((path.pose.back() - poses.back()).norm(), 1e-12);
    EXPECT_THROW(
        (void)hardware::holdReference(d.geometry, {}, 0.01, 0.02, 1.0), std::invalid_argument);
}

TEST(IdentificationRuns, FrictionProtocolCoversEveryActuatorBothWaysAndRejectsBadOptions)
{
    const model::RobotDescription d = model::defaultRobotDescription();
    const hardware::FrictionProtocol protocol = hardware::frictionProtocol(d);
    ASSERT_EQ(protocol.segments.size(), 4u * 4u * 2u);
    for (std::size_t s = 0; s < protocol.segments.size(); ++s) {
        EXPECT_EQ(protocol.segments[s].actuator, static_cast<int>(s / 8));
        EXPECT_EQ(protocol.segments[s].speed > 0.0, s % 2 == 0);
    }
    // Inside a segment, only its actuator moves, at the segment's speed.
    for (std::size_t k = 0; k < protocol.path.q.size(); ++k) {
        const int s = protocol.path.segment[k];
        if (s >= 0) {
            const auto& segment = protocol.segments[static_cast<std::size_t>(s)];
            EXPECT_NEAR(protocol.path.qDot[k][segment.actuator], segment.speed, 1e-12);
            EXPECT_NEAR(protocol.path.qDot[k].cwiseAbs().sum(), std::abs(segment.speed), 1e-12);
        }
    }
    hardware::FrictionProtocolOptions o;
    o.speeds = {0.01};
    EXPECT_THROW((void)hardware::frictionProtocol(d, o), std::invalid_argument);
    o.speeds = {0.01, 0.5};
    EXPECT_THROW((void)hardware::frictionProtocol(d, o), std::invalid_argument)
        << "too fast for the stroke";
    o = {};
    o.amplitude = 0.2;
    EXPECT_THROW((void)hardware::frictionProtocol(d, o), std::invalid_argument)
        << "leaves the stroke or the workspace";
}

struct Identified {
    identification::BaseParameterSet base;
    Eigen::VectorXd baseValues; // least squares on W_base
    Eigen::VectorXd baseTruth;  // the twin's Phi_G through the base expressions
    identification::RelevantSelection selection;
    Eigen::VectorXd relevantValues; // least squares on W_rel
    Eigen::VectorXd relevantTruth;  // the same reduced model fitted to the twin's exact G
};

Identified identify(const identification::StackedData& data, const model::RobotDescription& truth)
{
    Identified r;
    r.base = identification::identifyBaseParameters(
        data.w, identification::robotPriorityOrder(parameterNames()));
    r.baseValues = identification::estimateLeastSquares(r.base.baseRegressor, data.t).values;
    r.baseTruth =
        identification::baseParameterValues(r.base, model::gravityParameters(truth.bodies));
    r.selection =
        identification::selectRelevantParameters(r.base.baseRegressor, r.baseValues, 0.95);
    Eigen::MatrixXd wRel(data.w.rows(), static_cast<Eigen::Index>(r.selection.relevant.size()));
    for (std::size_t k = 0; k < r.selection.relevant.size(); ++k) {
        wRel.col(static_cast<Eigen::Index>(k)) = r.base.baseRegressor.col(r.selection.relevant[k]);
    }
    r.relevantValues = identification::estimateLeastSquares(wRel, data.t).values;
    const Eigen::VectorXd exactG = r.base.baseRegressor * r.baseTruth;
    r.relevantTruth = identification::estimateLeastSquares(wRel, exactG).values;
    return r;
}

// The twin with the built-in description and a heavier platform (the paper's identified moving
// mass is 1.5 kg above CAD), so that the data say something the controller's model does not.
model::RobotDescription heavierTwin()
{
    model::RobotDescription truth = model::defaultRobotDescription();
    truth.bodies[static_cast<std::size_t>(model::Body::Platform)].mass += 1.5;
    return truth;
}

TEST(TwinIdentification, IdealInstrumentsAndKnownFrictionGiveTheTwinsParameters)
{
    const model::RobotDescription believed = model::defaultRobotDescription();
    hardware::SimRobotSettings twin;
    twin.truth = heavierTwin();
    for (model::Drive& drive : twin.truth.drives) {
        drive.metresPerCount = 1e-10;
        drive.dacBits = 32;
    }
    twin.integrator = hardware::SimIntegrator::Heun;
    const identification::StackedData data =
        trrOnTwin(twin, believed, twin.truth.friction, model::FrictionLaw::Smooth, 0.0, 1);
    const Identified r = identify(data, twin.truth);
    EXPECT_EQ(r.base.rank, 15);
    // What is left is the moving links' own inertia, which the paper's static model neglects: about
    // 0.2 % of the moving mass on the TRR profiles, up to 3 % on the small relevant first moments.
    EXPECT_NEAR(r.baseValues(0), r.baseTruth(0), 5e-3 * r.baseTruth(0));
    ASSERT_GE(r.selection.relevant.size(), 6u);
    for (Eigen::Index k = 0; k < r.relevantValues.size(); ++k) {
        EXPECT_NEAR(r.relevantValues(k), r.relevantTruth(k), 0.05 * std::abs(r.relevantTruth(k)))
            << "relevant " << k;
    }
}

TEST(TwinIdentification, EncodersDacAndFivePercentForceNoiseStayWithinFivePercent)
{
    const model::RobotDescription believed = model::defaultRobotDescription();
    hardware::SimRobotSettings twin;
    twin.truth = heavierTwin();
    twin.integrator = hardware::SimIntegrator::Heun;
    // Friction as the protocol identifies it, subtracted with the identification's sign law.
    const hardware::FrictionProtocol protocol = hardware::frictionProtocol(believed);
    const auto run =
        hardware::runOnTwin(twin, believed, protocol.path, hardware::identificationGains(believed));
    const auto fits = identification::identifyFriction(believed.geometry,
        model::gravityParameters(believed.bodies), run, protocol.segments,
        protocol.path.pose.front());
    std::array<model::Friction, 4> friction = believed.friction;
    for (std::size_t i = 0; i < 4; ++i) {
        friction[i].coulomb = fits[i].coulomb;
        friction[i].viscous = fits[i].viscous;
    }
    const identification::StackedData data =
        trrOnTwin(twin, believed, friction, model::FrictionLaw::Sign, 0.05, 7);
    const Identified r = identify(data, twin.truth);
    EXPECT_EQ(r.base.rank, 15);
    EXPECT_NEAR(r.baseValues(0), r.baseTruth(0), 0.05 * r.baseTruth(0));
    ASSERT_GE(r.selection.relevant.size(), 6u);
    EXPECT_NEAR(r.relevantValues(0), r.relevantTruth(0), 0.05 * r.relevantTruth(0))
        << "the moving mass";
    // The reduced model the controller uses reproduces the twin's gravity within 5 %; its small
    // first moments carry standard deviations of 0.1-0.3 kg m on these data and are not each within
    // 5 %.
    Eigen::MatrixXd wRel(data.w.rows(), static_cast<Eigen::Index>(r.selection.relevant.size()));
    for (std::size_t k = 0; k < r.selection.relevant.size(); ++k) {
        wRel.col(static_cast<Eigen::Index>(k)) = r.base.baseRegressor.col(r.selection.relevant[k]);
    }
    const Eigen::VectorXd g = r.base.baseRegressor * r.baseTruth;
    EXPECT_LT((wRel * r.relevantValues - g).norm(), 0.05 * g.norm());
}

} // namespace
