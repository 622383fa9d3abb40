#include "core/trajectory/protocol_plan.hpp"

#include "core/json/json_value.hpp"

#include "tests/support/shipped_protocols.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace genu::trajectory;
using genu::model::Pose;
namespace json = genu::json;

using genu::test::shippedProtocols;
using Template = genu::test::ShippedProtocol;

double number(const json::Value& object, const char* key) { return object.find(key)->asNumber(); }

Pose centrePose(const json::Value& parameters)
{
    const json::Value& c = *parameters.find("centre_pose");
    return Pose(number(c, "x_m"), number(c, "z_m"), number(c, "theta_rad"), number(c, "psi_rad"));
}

int exerciseRepetitions(const Trajectory& t)
{
    int count = 0;
    for (const Segment& s : t.segments()) {
        if (s.stage == 1) {
            count = std::max(count, s.repetition + 1);
        }
    }
    return count;
}

std::string errorPath(const std::string& exercise, const std::string& mode,
    const std::string& estimator, const std::string& parameters)
{
    try {
        planProtocol(exercise, mode, estimator, parameters);
    } catch (const ProtocolPlanError& e) {
        return e.path();
    }
    return "(no error)";
}

const std::string kFlexion =
    R"({"linear_speed_m_s": 0.02, "angular_speed_rad_s": 0.02, "repetitions": 2,
  "centre_pose": {"x_m": 0.0, "z_m": 0.7, "theta_rad": 0.05, "psi_rad": 0.0},
  "amplitude": {"x_m": 0.08, "z_m": 0.03}, "hold_at_ends_s": 1.0})";

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(ProtocolPlan, EveryShippedTemplatePlansFromRestAtItsStartWithItsRepetitionsAndEstimator)
{
    const std::vector<Template> templates = shippedProtocols();
    ASSERT_EQ(templates.size(), 10u);
    int active = 0;
    int guided = 0;
    int isokinetics = 0;
    for (const Template& t : templates) {
        SCOPED_TRACE(t.file);
        const ProtocolPlan plan = planProtocol(t.version);
        EXPECT_EQ(plan.type, protocolTypeFromExercise(t.version.exercise));
        EXPECT_STREQ(exerciseName(plan.type), t.version.exercise.c_str());
        ASSERT_FALSE(plan.trajectory.empty());
        EXPECT_LT(
            (plan.trajectory.startPose() - plan.trajectory.endPose()).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_EQ(plan.trajectory.sample(0.0).poseRate.norm(), 0.0);
        // Exercises start at centre_pose; the clinical tests' knee arc passes through it.
        EXPECT_LT(
            (plan.trajectory.startPose() - centrePose(t.parameters)).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_EQ(exerciseRepetitions(plan.trajectory),
            static_cast<int>(number(t.parameters, "repetitions")));
        // The automatic choice by mode: WLS for passive exercises, RLS for active ones.
        const bool isActive = t.version.mode == "active";
        active += isActive ? 1 : 0;
        EXPECT_EQ(plan.mode, isActive ? ExerciseMode::Active : ExerciseMode::Passive);
        EXPECT_EQ(plan.estimator.requested, t.version.estimator);
        if (t.version.estimator == "auto") {
            EXPECT_EQ(plan.estimator.kind,
                isActive ? PlannedEstimator::RecursiveLeastSquares
                         : PlannedEstimator::WindowLeastSquares);
            EXPECT_EQ(plan.estimator.reason,
                isActive ? "active exercise: recursive least squares weighs the leg while the "
                           "patient relaxes; the rest is the patient's effort"
                         : "passive exercise: window least squares");
        } else {
            EXPECT_EQ(plan.estimator.kind,
                PlannedEstimator::WindowLeastSquares); // the clinical tests ask for WLS
        }
        const json::Value& wls = *t.parameters.find("estimator_parameters")->find("wls");
        const json::Value& rls = *t.parameters.find("estimator_parameters")->find("rls");
        EXPECT_EQ(plan.estimator.wls.windowSize, static_cast<int>(number(wls, "S")));
        EXPECT_EQ(plan.estimator.wls.errorThreshold, number(wls, "et"));
        EXPECT_EQ(plan.estimator.wls.convergenceThreshold, number(wls, "ct"));
        EXPECT_EQ(plan.estimator.wls.conditionThreshold, number(wls, "nt"));
        EXPECT_EQ(plan.estimator.wls.velocityThreshold, number(wls, "qpt"));
        EXPECT_EQ(plan.estimator.rls.forgettingFactor, number(rls, "lambda"));
        EXPECT_EQ(plan.estimator.rls.varianceThreshold, number(rls, "vt"));
        EXPECT_EQ(plan.estimator.rls.noiseVariance, number(rls, "v"));
        EXPECT_EQ(plan.estimator.rls.initialVariance, number(rls, "sigma0"));
        // Guided exactly when it says a guidance, at what it says.
        const json::Value* guidance = t.parameters.find("guidance_percent");
        ASSERT_EQ(plan.guidance.has_value(), guidance != nullptr);
        if (guidance != nullptr) {
            ++guided;
            EXPECT_DOUBLE_EQ(plan.guidance->guidance * 100.0, guidance->asNumber());
            const json::Value* isokinetic = t.parameters.find("isokinetic_speed_m_s");
            EXPECT_DOUBLE_EQ(
                plan.guidance->isokineticSpeed, isokinetic ? isokinetic->asNumber() : 0.0);
            isokinetics += isokinetic ? 1 : 0;
            const json::Value* resistance = t.parameters.find("resistance_n");
            EXPECT_DOUBLE_EQ(plan.guidance->resistanceN, resistance ? resistance->asNumber() : 0.0);
        }
    }
    // The active flexion-extension, tracked, guided, isokinetic and resisted.
    EXPECT_EQ(active, 4);
    EXPECT_EQ(guided, 3);
    EXPECT_EQ(isokinetics, 1);
}

TEST(ProtocolPlan, TemplateAmplitudesReachTheTrajectory)
{
    for (const Template& t : shippedProtocols()) {
        SCOPED_TRACE(t.file);
        const ProtocolPlan plan = planProtocol(t.version);
        const Pose start = centrePose(t.parameters);
        Pose low = start, high = start;
        for (double time = 0.0; time <= plan.trajectory.duration(); time += 0.01) {
            const Pose x = plan.trajectory.sample(time).pose;
            low = low.cwiseMin(x);
            high = high.cwiseMax(x);
        }
        const json::Value* amplitude = t.parameters.find("amplitude");
        if (t.version.exercise == "ankle-rotation") {
            EXPECT_NEAR(high(2) - start(2), number(*amplitude, "theta_rad"), 1e-9);
            EXPECT_NEAR(start(2) - low(2), number(*amplitude, "theta_rad"), 1e-9);
        } else if (t.version.exercise == "tibial-rotation") {
            EXPECT_NEAR(high(3) - start(3), number(*amplitude, "psi_rad"), 1e-9);
            EXPECT_NEAR(start(3) - low(3), number(*amplitude, "psi_rad"), 1e-9);
        } else if (t.version.exercise.rfind("flexion-extension", 0) == 0) {
            EXPECT_NEAR(high(0) - start(0), number(*amplitude, "x_m"), 1e-9);
            EXPECT_NEAR(start(0) - low(0), number(*amplitude, "x_m"), 1e-9);
            EXPECT_NEAR(high(1) - start(1), number(*amplitude, "z_m"), 1e-9);
        } else if (t.version.exercise == "pivot-shift") {
            EXPECT_NEAR(low(3), number(t.parameters, "internal_rotation_psi_rad"), 1e-9);
            // theta follows the knee flexion along the arc.
            EXPECT_NEAR(high(2) - start(2), number(t.parameters, "knee_flexion_end_rad"), 1e-9);
        } else if (t.version.exercise == "lachman") {
            const double travel = std::hypot(high(0) - low(0), high(1) - low(1));
            EXPECT_NEAR(travel, number(t.parameters, "translation_m"), 1e-6);
        }
    }
}

TEST(ProtocolPlan, AutoChoosesRecursiveLeastSquaresForAnActiveExercise)
{
    const ProtocolPlan plan = planProtocol("flexion-extension", "active", "auto", kFlexion);
    EXPECT_EQ(plan.mode, ExerciseMode::Active);
    EXPECT_EQ(plan.estimator.kind, PlannedEstimator::RecursiveLeastSquares);
    EXPECT_NE(plan.estimator.reason.find("active exercise"), std::string::npos);
    EXPECT_EQ(
        std::get<FlexionExtensionParameters>(plan.parameters).common.mode, ExerciseMode::Active);
}

TEST(ProtocolPlan, AnOperatorOverrideReplacesTheProtocolsEstimator)
{
    const ProtocolPlan plan = planProtocol("flexion-extension", "passive", "auto", kFlexion, "rls");
    EXPECT_EQ(plan.estimator.kind, PlannedEstimator::RecursiveLeastSquares);
    EXPECT_EQ(plan.estimator.requested, "rls");
    EXPECT_EQ(plan.estimator.reason, "the operator chose recursive least squares");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "ekf", kFlexion), "estimator");
}

TEST(ProtocolPlan, AbsentEstimatorParametersAreThePapers)
{
    const ProtocolPlan plan = planProtocol("flexion-extension", "passive", "wls", kFlexion);
    const WindowLeastSquaresSettings wls;
    const RecursiveLeastSquaresSettings rls;
    EXPECT_EQ(plan.estimator.wls.windowSize, 400);
    EXPECT_EQ(plan.estimator.wls.conditionThreshold, wls.conditionThreshold);
    EXPECT_EQ(plan.estimator.rls.forgettingFactor, 0.999);
    EXPECT_EQ(plan.estimator.rls.initialVariance, rls.initialVariance);
    const FlexionExtensionParameters& f = std::get<FlexionExtensionParameters>(plan.parameters);
    EXPECT_EQ(f.common.repetitions, 2);
    EXPECT_EQ(f.common.holdAtEnds, 1.0);
    EXPECT_DOUBLE_EQ(f.centreZ, 0.73);
    EXPECT_EQ(f.semiAxisX, 0.08);
}

TEST(ProtocolPlan, ErrorsNameTheMissingOrOutOfRangeMember)
{
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("x_m": 0.08, )", "")),
        "/parameters/amplitude/x_m");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("x_m": 0.08)", R"("x_m": -0.08)")),
        "/parameters/amplitude/x_m");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("z_m": 0.7, )", "")),
        "/parameters/centre_pose/z_m");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("repetitions": 2)", R"("repetitions": 1.5)")),
        "/parameters/repetitions");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("linear_speed_m_s": 0.02)", R"("linear_speed_m_s": 0.05)")),
        "/parameters/linear_speed_m_s");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)", R"("hold_at_ends_s": "long")")),
        "/parameters/hold_at_ends_s");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                      R"("estimator_parameters": {"rls": {"lambda": 1.5}})")),
        "/parameters/estimator_parameters/rls/lambda");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                      R"("estimator_parameters": {"wls": {"S": 2}})")),
        "/parameters/estimator_parameters/wls/S");
    // The isokinetic speed: only in a guided exercise, and within 5..50 mm/s.
    EXPECT_EQ(errorPath("flexion-extension", "active", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                      R"("hold_at_ends_s": 1.0, "isokinetic_speed_m_s": 0.02)")),
        "/parameters/isokinetic_speed_m_s");
    EXPECT_EQ(
        errorPath("flexion-extension", "active", "auto",
            replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                R"("hold_at_ends_s": 1.0, "guidance_percent": 0, "isokinetic_speed_m_s": 0.2)")),
        "/parameters/isokinetic_speed_m_s");
    EXPECT_DOUBLE_EQ(
        planProtocol("flexion-extension", "active", "auto",
            replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                R"("hold_at_ends_s": 1.0, "guidance_percent": 0, "isokinetic_speed_m_s": 0.02)"))
            .guidance->isokineticSpeed,
        0.02);
    // The resistance: only in a guided exercise, and within 1..50 N.
    EXPECT_EQ(errorPath("flexion-extension", "active", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                      R"("hold_at_ends_s": 1.0, "resistance_n": 20)")),
        "/parameters/resistance_n");
    EXPECT_EQ(errorPath("flexion-extension", "active", "auto",
                  replaced(kFlexion, R"("hold_at_ends_s": 1.0)",
                      R"("hold_at_ends_s": 1.0, "guidance_percent": 0, "resistance_n": 80)")),
        "/parameters/resistance_n");
    EXPECT_EQ(errorPath("rowing", "passive", "auto", kFlexion), "exercise");
    EXPECT_EQ(errorPath("flexion-extension", "sleepy", "auto", kFlexion), "mode");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto", "[1, 2]"), "parameters");
    EXPECT_EQ(errorPath("flexion-extension", "passive", "auto", "{\"a\": "), "parameters");
}

TEST(ProtocolPlan, HighSpeedsNeedTheConfirmation)
{
    const std::string fast = replaced(kFlexion, R"("linear_speed_m_s": 0.02)",
        R"("linear_speed_m_s": 0.03, "high_speed_confirmed": true)");
    const ProtocolPlan plan = planProtocol("flexion-extension", "passive", "auto", fast);
    EXPECT_EQ(std::get<FlexionExtensionParameters>(plan.parameters).common.speed.linear, 0.03);
    // A clinic threshold below the clinical default binds too.
    const std::string strict = replaced(kFlexion, R"("linear_speed_m_s": 0.02)",
        R"("linear_speed_m_s": 0.02, "max_linear_speed_without_confirmation_m_s": 0.01)");
    EXPECT_EQ(
        errorPath("flexion-extension", "passive", "auto", strict), "/parameters/linear_speed_m_s");
}

TEST(ProtocolPlan, ClinicalTestRangesAreCheckedByMember)
{
    const std::vector<Template> templates = shippedProtocols();
    for (const Template& t : templates) {
        if (t.version.exercise == "lachman") {
            std::string p = t.version.parameters;
            EXPECT_EQ(errorPath("lachman", "passive", "wls",
                          replaced(p, R"("knee_flexion_rad":0.4363323129985824)",
                              R"("knee_flexion_rad":0.7)")),
                "/parameters/knee_flexion_rad");
            EXPECT_EQ(errorPath("lachman", "passive", "wls",
                          replaced(p, R"("translation_m":0.006)", R"("translation_m":0.02)")),
                "/parameters/translation_m");
            EXPECT_EQ(errorPath("lachman", "passive", "wls",
                          replaced(p, R"("linear_speed_m_s":0.003)", R"("linear_speed_m_s":0.01)")),
                "/parameters/linear_speed_m_s");
        }
        if (t.version.exercise == "pivot-shift") {
            std::string p = t.version.parameters;
            EXPECT_EQ(
                errorPath("pivot-shift", "passive", "wls",
                    replaced(p, R"("anterior_offset_m":0.004)", R"("anterior_offset_m":0.009)")),
                "/parameters/anterior_offset_m");
            EXPECT_EQ(errorPath("pivot-shift", "passive", "wls",
                          replaced(p, R"("internal_rotation_psi_rad":-0.17453292519943295)",
                              R"("internal_rotation_psi_rad":0.1)")),
                "/parameters/internal_rotation_psi_rad");
            EXPECT_EQ(errorPath("pivot-shift", "passive", "wls",
                          replaced(p, R"("psi_rad":0)", R"("psi_rad":0.1)")),
                "/parameters/centre_pose/psi_rad");
        }
    }
}

} // namespace
