#include "core/json/json_value.hpp"
#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using genu::test::runCli;

genu::json::Value parseOutput(const genu::test::ProcessResult& r)
{
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return genu::json::parse(r.out);
}

std::vector<double> numbers(const genu::json::Value& v)
{
    std::vector<double> out;
    for (const genu::json::Value& item : v.asArray()) {
        out.push_back(item.asNumber());
    }
    return out;
}

const genu::json::Value& field(const genu::json::Value& document, const char* name)
{
    const genu::json::Value* v = document.find(name);
    if (v == nullptr) {
        ADD_FAILURE() << "missing field " << name;
        static const genu::json::Value null;
        return null;
    }
    return *v;
}

TEST(ModelCommand, PoseGivesEveryFieldOfCliMd)
{
    const genu::json::Value d = parseOutput(runCli({"model", "--pose", "0,0.70,0,0"}));
    const std::vector<double> qind = numbers(field(d, "qind"));
    const double expected[4] = {0.707107, 0.745754, 0.755178, 0.715891};
    ASSERT_EQ(qind.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(qind[i], expected[i], 1e-6);
    }
    EXPECT_EQ(field(field(d, "pose"), "zm").asNumber(), 0.70);
    EXPECT_EQ(numbers(field(d, "q")).size(), 15u);
    ASSERT_EQ(field(d, "jacobian").asArray().size(), 4u);
    EXPECT_EQ(numbers(field(d, "jacobian").asArray()[0]).size(), 4u);
    EXPECT_GT(field(d, "det_jacobian").asNumber(), 0.015);
    EXPECT_EQ(numbers(field(d, "ots_angles_deg")).size(), 6u);
    EXPECT_FALSE(field(d, "singular").asBoolean());
    EXPECT_TRUE(field(d, "within_limits").asBoolean());
    EXPECT_TRUE(field(d, "limit_violations").asArray().empty());
    ASSERT_EQ(field(d, "parameter_names").asArray().size(), 36u);
    EXPECT_EQ(field(d, "parameter_names").asArray()[0].asString(), "m11");
    ASSERT_EQ(field(d, "gravity_regressor").asArray().size(), 4u);
    EXPECT_EQ(numbers(field(d, "gravity_regressor").asArray()[3]).size(), 36u);
    EXPECT_EQ(numbers(field(d, "gravity")).size(), 4u);
    EXPECT_GT(field(d, "potential_energy").asNumber(), 0.0);
}

TEST(ModelCommand, QindRoundTripsThroughForwardKinematicsAtFullPrecision)
{
    const genu::json::Value fromPose = parseOutput(runCli({"model", "--pose=-0.1,0.72,0.1,-0.15"}));
    const std::vector<double> qind = numbers(field(fromPose, "qind"));
    std::string list;
    char text[32];
    for (const double v : qind) {
        std::snprintf(text, sizeof text, "%.17g", v);
        list += (list.empty() ? "" : ",") + std::string(text);
    }
    const genu::json::Value fromQind = parseOutput(runCli({"model", "--qind", list}));
    const genu::json::Value& pose = field(fromQind, "pose");
    EXPECT_NEAR(field(pose, "xm").asNumber(), -0.1, 1e-10);
    EXPECT_NEAR(field(pose, "zm").asNumber(), 0.72, 1e-10);
    EXPECT_NEAR(field(pose, "theta").asNumber(), 0.1, 1e-10);
    EXPECT_NEAR(field(pose, "psi").asNumber(), -0.15, 1e-10);
}

TEST(ModelCommand, QindOfLabTrr1FirstRowGivesItsPose)
{
    const genu::json::Value d =
        parseOutput(runCli({"model", "--qind", "0.646425,0.652297,0.655796,0.620230"}));
    const genu::json::Value& pose = field(d, "pose");
    EXPECT_NEAR(field(pose, "xm").asNumber(), 0.029390, 2e-5);
    EXPECT_NEAR(field(pose, "zm").asNumber(), 0.608390, 2e-5);
    EXPECT_NEAR(field(pose, "theta").asNumber(), 0.082380, 2e-5);
    EXPECT_NEAR(field(pose, "psi").asNumber(), 0.025656, 2e-5);
}

TEST(ModelCommand, ReportsLimitViolationsAsReadableLines)
{
    // z = 0.95 stretches every limb beyond its stroke.
    const genu::json::Value d = parseOutput(runCli({"model", "--pose", "0,0.95,0,0"}));
    EXPECT_FALSE(field(d, "within_limits").asBoolean());
    const auto& violations = field(d, "limit_violations").asArray();
    ASSERT_FALSE(violations.empty());
    EXPECT_EQ(violations[0].asString().rfind("q13 stroke: ", 0), 0u) << violations[0].asString();
    EXPECT_NE(violations[0].asString().find(" > 0.9337 m"), std::string::npos)
        << violations[0].asString();
}

TEST(ModelCommand, BadInputExitsTwoWithOneLineNamingTheOption)
{
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const Case cases[] = {
        {{"model"}, "--qind or --pose"},
        {{"model", "--pose", "0,0.7,0,0", "--qind", "0.7,0.7,0.7,0.7"}, "not both"},
        {{"model", "--pose", "0,abc,0,0"}, "--pose"},
        {{"model", "--pose", "0,0.7,0"}, "--pose"},
        {{"model", "--pose", "0,0.7,0,nan"}, "--pose"},
        {{"model", "--qind", "0.7,-0.7,0.7,0.7"}, "--qind"},
        {{"model", "--pose", "0,0.7,0,0", "--speed", "3"}, "unknown option --speed"},
        {{"model", "--pose", "0,0.7,0,0", "--robot", "/no/such/robot.json"}, "/no/such/robot.json"},
    };
    for (const Case& c : cases) {
        const genu::test::ProcessResult r = runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args.back();
        EXPECT_TRUE(r.out.empty()) << c.args.back();
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    }
}

TEST(ModelCommand, UnreachableActuatorLengthsExitThree)
{
    const genu::test::ProcessResult r = runCli({"model", "--qind", "1.9,0.3,1.9,0.6"});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("forward kinematics"), std::string::npos) << r.err;
}

TEST(ModelCommand, RobotFileGivesTheSameModelAsTheBuiltInDescription)
{
    const std::string file =
        std::string(GENU_SOURCE_DIR) + "/resources/robots/upv-3ups-rpu-cf1.json";
    const genu::test::ProcessResult builtIn = runCli({"model", "--pose", "0.02,0.7,0.05,0.02"});
    const genu::test::ProcessResult fromFile =
        runCli({"model", "--pose", "0.02,0.7,0.05,0.02", "--robot", file});
    EXPECT_EQ(fromFile.exitCode, 0) << fromFile.err;
    EXPECT_EQ(fromFile.out, builtIn.out);
}

TEST(ModelCommand, HelpListsOptions)
{
    const genu::test::ProcessResult r = runCli({"model", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("--qind"), std::string::npos);
    EXPECT_NE(r.out.find("--pose"), std::string::npos);
    EXPECT_NE(r.out.find("--robot"), std::string::npos);
}

} // namespace
