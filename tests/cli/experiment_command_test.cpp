#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using genu::test::runCli;

TEST(ExperimentCommand, UnknownControllerIsBadInputNamingTheOption)
{
    const auto r = runCli({"experiment", "--scenario", "paper-payload", "--controller", "lqr"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--controller"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(ExperimentCommand, UnknownScenarioIsBadInput)
{
    const auto r = runCli({"experiment", "--scenario", "marathon", "--controller", "pdg"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--scenario"), std::string::npos) << r.err;
}

TEST(ExperimentCommand, EstimatedCountOutOfRangeIsBadInputWithoutTraceFile)
{
    const std::string trace = (std::filesystem::temp_directory_path() / "genu_experiment_bad_ep.csv").string();
    std::filesystem::remove(trace);
    const auto r = runCli({"experiment", "--scenario=paper-payload", "--controller=wls", "--ep=9", "--trace", trace});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--ep"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(trace));
    EXPECT_FALSE(std::filesystem::exists(trace + ".partial"));
}

TEST(ExperimentCommand, MissingControllerIsBadInput)
{
    const auto r = runCli({"experiment", "--scenario", "paper-payload"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--controller"), std::string::npos) << r.err;
}

} // namespace
