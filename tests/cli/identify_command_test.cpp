#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace {

using genu::test::runCli;

class IdentifyCommand : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = std::filesystem::path(::testing::TempDir()) /
            ("genu_identify_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) const
    {
        const std::string path = (dir_ / name).string();
        std::ofstream(path) << text;
        return path;
    }

    // 40 rows of a, b, c, d, e with c null, d = a + 2 b, e = -0.5 a; T = W (1, 2, 3, 4, 5) (so that
    // the base values are a + d - 0.5 e = 1 + 4 - 2.5 and b + 2 d = 10), plus small noise.
    void writeRegressor()
    {
        std::mt19937 rng(3);
        std::normal_distribution<double> n(0.0, 1.0);
        std::string w = "# a synthetic regressor: c null, d = a + 2 b, e = -0.5 a\n";
        std::string t = "T\n";
        for (int r = 0; r < 40; ++r) {
            const double a = n(rng), b = n(rng);
            const double d = a + 2.0 * b, e = -0.5 * a;
            char line[256];
            std::snprintf(line, sizeof line, "%.17g,%.17g,0,%.17g,%.17g\n", a, b, d, e);
            w += line;
            std::snprintf(line, sizeof line, "%.17g\n",
                1.0 * a + 2.0 * b + 4.0 * d + 5.0 * e + 1e-3 * n(rng));
            t += line;
        }
        regressor_ = write("w.csv", w);
        rhs_ = write("t.csv", t);
    }

    std::filesystem::path dir_;
    std::string regressor_;
    std::string rhs_;
};

TEST_F(IdentifyCommand, ReportsNullColumnsRankAndBaseExpressions)
{
    writeRegressor();
    const auto r = runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"n_parameters\":5"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"null_parameters\":[\"c\"]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"n_nonnull\":4"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"rank\":2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"expression\":\"a + d - 0.500 e\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"expression\":\"b + 2.000 d\""), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"value\""), std::string::npos) << "no value without --rhs";
    EXPECT_EQ(r.out.find("\"relevant\""), std::string::npos);
}

TEST_F(IdentifyCommand, PriorityOptionChoosesTheLeadingColumns)
{
    writeRegressor();
    const auto r = runCli(
        {"identify", "--regressor", regressor_, "--names=a,b,c,d,e", "--priority", "e,d,a,b,c"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"leading\":\"e\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"leading\":\"d\""), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"leading\":\"a\""), std::string::npos) << r.out;
}

TEST_F(IdentifyCommand, RightHandSideGivesValuesRelevantSetAndResidual)
{
    writeRegressor();
    const auto r =
        runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--rhs", rhs_});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* field : {"\"value\":", "\"standard_deviation\":", "\"influence\":[",
             "\"relevant\":[", "\"cond_relevant\":", "\"residual_rms\":"}) {
        EXPECT_NE(r.out.find(field), std::string::npos) << field << " in " << r.out;
    }
    // The base values: a + d - 0.5 e = 2.5, b + 2 d = 10 (noise 1e-3).
    const auto valueAfter = [&](const std::string& expression) {
        const auto at = r.out.find("\"expression\":\"" + expression + "\"");
        EXPECT_NE(at, std::string::npos) << r.out;
        const auto v = r.out.find("\"value\":", at);
        return std::stod(r.out.substr(v + 8));
    };
    EXPECT_NEAR(valueAfter("a + d - 0.500 e"), 2.5, 1e-2);
    EXPECT_NEAR(valueAfter("b + 2.000 d"), 10.0, 1e-2);
}

TEST_F(IdentifyCommand, NamesComeFromTheHeaderWhenNotGiven)
{
    const std::string path = write("h.csv", "p,q\n1,0\n0,1\n1,1\n");
    const auto r = runCli({"identify", "--regressor", path});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"expression\":\"p\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"expression\":\"q\""), std::string::npos) << r.out;
}

TEST_F(IdentifyCommand, WrongNameCountIsBadInputNamingTheFile)
{
    writeRegressor();
    const auto r = runCli({"identify", "--regressor", regressor_, "--names", "a,b,c"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(regressor_ + ":2:"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST_F(IdentifyCommand, NonFiniteValueIsBadInputWithLineAndColumn)
{
    const std::string path = write("nan.csv", "1,2\n3,nan\n5,6\n");
    const auto r = runCli({"identify", "--regressor", path, "--names", "a,b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(path + ":2:2:"), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, RaggedRowIsBadInputWithLine)
{
    const std::string path = write("ragged.csv", "1,2\n3,4,5\n");
    const auto r = runCli({"identify", "--regressor", path, "--names", "a,b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(path + ":2:"), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, TooFewRowsIsBadInput)
{
    const std::string path = write("short.csv", "1,2,3\n4,5,6\n");
    const auto r = runCli({"identify", "--regressor", path, "--names", "a,b,c"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("too few rows"), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, AllZeroRegressorIsBadInput)
{
    const std::string path = write("zero.csv", "0,0\n0,0\n0,0\n");
    const auto r = runCli({"identify", "--regressor", path, "--names", "a,b"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("singular data"), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, RightHandSideOfWrongLengthIsBadInput)
{
    writeRegressor();
    const std::string t = write("short_t.csv", "1\n2\n");
    const auto r =
        runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--rhs", t});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(t), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, BadOptionsAreBadInput)
{
    writeRegressor();
    EXPECT_EQ(
        runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--threshold", "0"})
            .exitCode,
        2);
    EXPECT_EQ(runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,a"}).exitCode, 2);
    EXPECT_EQ(
        runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--priority", "a,b"})
            .exitCode,
        2);
    EXPECT_EQ(runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--priority",
                         "robot"})
                  .exitCode,
        2);
    EXPECT_EQ(runCli({"identify", "--regressor", (dir_ / "missing.csv").string(), "--names", "a"})
                  .exitCode,
        2);
    EXPECT_EQ(runCli({"identify", "--names", "a"}).exitCode, 2) << "--names needs --regressor";
    EXPECT_EQ(
        runCli({"identify", "--regressor", regressor_, "--names", "a,b,c,d,e", "--noise", "1"})
            .exitCode,
        2);
}

TEST_F(IdentifyCommand, RobotFormReportsTheCf1BaseAndRelevantSets)
{
    const auto r = runCli({"identify", "--exact"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"n_parameters\":36"), std::string::npos);
    EXPECT_NE(r.out.find("\"null_parameters\":[\"m11\",\"m21\",\"m31\",\"m41\",\"my41\",\"mz42\"]"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"n_nonnull\":30"), std::string::npos);
    EXPECT_NE(r.out.find("\"rank\":15"), std::string::npos);
    EXPECT_NE(r.out.find("\"expression\":\"mx_m - 0.300 m12 + 0.193 m22\""), std::string::npos)
        << r.out;
    const auto relevant = r.out.find("\"relevant\":[");
    ASSERT_NE(relevant, std::string::npos);
    std::size_t count = 0;
    for (auto at = r.out.find("\"leading\"", relevant); at != std::string::npos;
         at = r.out.find("\"leading\"", at + 1)) {
        ++count;
    }
    EXPECT_EQ(count, 7u) << "7 relevant parameters at 95 % on the CAD data";
}

TEST_F(IdentifyCommand, WriteRobotGivesADescriptionWithTheIdentifiedRelevantSet)
{
    const std::string robot = (dir_ / "identified.json").string();
    const auto r = runCli({"identify", "--noise", "0.5", "--write-robot", robot});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(robot);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\"relevant_parameters\""), std::string::npos);
    EXPECT_NE(text.find("\"value\""), std::string::npos) << "identified values are written";
    // The written file is a description the product reads back.
    const auto again = runCli({"identify", "--robot", robot});
    EXPECT_EQ(again.exitCode, 0) << again.err;
}

TEST_F(IdentifyCommand, TwinRunReportsTheFrictionIdentifiedOnTheTwin)
{
    const auto r = runCli({"identify"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* field : {"\"friction\":[", "\"coulomb\":", "\"coulomb_sd\":",
             "\"viscous_sd\":", "\"twin_coulomb\":", "\"cond_full\":", "\"cond_base\":",
             "\"influence\":[", "\"cond_relevant\":", "\"residual_rms\":", "\"samples_used\":"}) {
        EXPECT_NE(r.out.find(field), std::string::npos) << field;
    }
    // Each actuator's Coulomb friction within 5 % of the twin's.
    for (std::size_t at = r.out.find("\"coulomb\":"); at != std::string::npos;
         at = r.out.find("\"coulomb\":", at + 1)) {
        const double identified = std::stod(r.out.substr(at + 10));
        const auto twin = r.out.find("\"twin_coulomb\":", at);
        ASSERT_NE(twin, std::string::npos);
        const double truth = std::stod(r.out.substr(twin + 15));
        EXPECT_NEAR(identified, truth, 0.05 * truth);
    }
}

TEST_F(IdentifyCommand, ExactFormUsesTheDescriptionsGravity)
{
    const auto r = runCli({"identify", "--exact"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"rank\":15"), std::string::npos);
    EXPECT_EQ(r.out.find("\"friction\""), std::string::npos);
}

TEST_F(IdentifyCommand, RecordedDataWithBadValuesNameTheFileLineAndColumn)
{
    const std::string nan =
        write("nan.csv", "0,0.7,0.7,0.7,0.7,1,2,3,4\n0.01,0.7,nan,0.7,0.7,1,2,3,4\n");
    auto r = runCli({"identify", "--data", nan});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(nan + ":2:3"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    const std::string shape = write("shape.csv", "0,0.7,0.7,0.7,0.7,1,2,3\n");
    r = runCli({"identify", "--data", shape});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(shape + ":1: 8 columns"), std::string::npos) << r.err;
    const std::string time =
        write("time.csv", "0,0.7,0.7,0.7,0.7,1,2,3,4\n0,0.7,0.7,0.7,0.7,1,2,3,4\n");
    r = runCli({"identify", "--data", time});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(time + ":2:1: time does not increase"), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, RecordedDataTooShortOrStandingStillAreBadInput)
{
    // The home pose held still: no actuator moves, so no row is usable.
    std::string still;
    for (int k = 0; k < 200; ++k) {
        still += std::to_string(0.01 * k) +
            ",0.707107,0.745754,0.755178,0.715891,21.8,33.9,-49.4,139.2\n";
    }
    const std::string path = write("still.csv", still);
    auto r = runCli({"identify", "--data", path});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("too few rows"), std::string::npos) << r.err;
    const std::string holds = write("holds.csv",
        "0,0.707107,0.745754,0.755178,0.715891,1,2,3,4,4\n"
        "0.01,0.708,0.746,0.756,0.716,1,2,3,4,4\n");
    r = runCli({"identify", "--data", holds});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find(holds), std::string::npos) << r.err;
}

TEST_F(IdentifyCommand, IdentifiedRobotRunsThePaperExperimentWithRls)
{
    const std::string robot = (dir_ / "identified.json").string();
    const auto identified = runCli({"identify", "--write-robot", robot});
    ASSERT_EQ(identified.exitCode, 0) << identified.err;
    const auto r = runCli({"experiment", "--scenario", "paper-payload", "--controller", "rls",
        "--robot", robot, "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"controller\":\"rls\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"stages\":["), std::string::npos) << r.out;
}

TEST_F(IdentifyCommand, RobotFormRejectsBadOptions)
{
    EXPECT_EQ(runCli({"identify", "--trajectories", (dir_ / "none").string()}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--noise=-1"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--exact", "--sample-period", "0"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--sample-period", "0.5"}).exitCode, 2)
        << "sample period only with --exact";
    EXPECT_EQ(runCli({"identify", "--data", "x.csv", "--exact"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--repetitions", "0"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--downsample", "0"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--min-speed=-1"}).exitCode, 2);
    EXPECT_EQ(runCli({"identify", "--rhs", "t.csv"}).exitCode, 2);
    const std::string robot = (dir_ / "out.json").string();
    EXPECT_EQ(runCli({"identify", "--threshold", "101", "--write-robot", robot}).exitCode, 2);
    EXPECT_FALSE(std::filesystem::exists(robot)) << "no output file after bad input";
}

} // namespace
