#include "tests/support/process_runner.hpp"
#include "tests/support/temporary_directory.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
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
    const std::string trace =
        (std::filesystem::temp_directory_path() / "genu_experiment_bad_ep.csv").string();
    std::filesystem::remove(trace);
    const auto r = runCli(
        {"experiment", "--scenario=paper-payload", "--controller=wls", "--ep=9", "--trace", trace});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--ep"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(trace));
    EXPECT_FALSE(std::filesystem::exists(trace + ".partial"));
}

TEST(ExperimentCommand, ABadFaultIsBadInputNamingTheOptionAndWhatIsWrong)
{
    const auto r = runCli(
        {"experiment", "--scenario=paper-payload", "--controller=wls", "--fault", "kick@150"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--fault"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown fault 'kick'"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

// An encoder jump at the loaded peak (25 kg on since 100 s): the trace shows the supervisor's state
// going to the fault hold, and the twin's truth beside what the controller measured and commanded.
TEST(ExperimentCommand, AnInjectedFaultShowsInTheTraceWithTheTwinsTruth)
{
    const genu::test::TemporaryDirectory dir("genu-experiment-fault-");
    const std::string trace = dir.file("trace.csv");
    const auto r = runCli({"experiment", "--scenario=paper-payload", "--controller=rls", "--fault",
        "encoder-jump@150", "--trace", trace});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream in(genu::test::readTextFile(trace));
    std::string header;
    std::getline(in, header);
    for (const char* column :
        {",state,", ",q_true13,", ",q_true42,", ",tau_applied13,", ",tau_applied42,"}) {
        EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
    }
    bool running = false, faultAfter = false;
    for (std::string line; std::getline(in, line);) {
        const double t = std::stod(line);
        running =
            running || (t > 140.0 && t < 150.0 && line.find(",running,") != std::string::npos);
        faultAfter =
            faultAfter || (t >= 150.0 && t < 151.0 && line.find(",fault,") != std::string::npos);
    }
    EXPECT_TRUE(running);
    EXPECT_TRUE(faultAfter) << "the encoder jump at 150 s latched no fault hold within a second";
}

TEST(ExperimentCommand, MissingControllerIsBadInput)
{
    const auto r = runCli({"experiment", "--scenario", "paper-payload"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--controller"), std::string::npos) << r.err;
}

} // namespace
