#include "tests/support/process_runner.hpp"

#include <gtest/gtest.h>

namespace {

using genu::test::ProcessOptions;
using genu::test::runCli;
using genu::test::runProcess;

TEST(ProcessRunner, CapturesStdoutStderrAndExitCodeOfGenuCli)
{
    const auto help = runCli({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("usage: genu-cli"), std::string::npos);
    const auto unknown = runCli({"no-such-command"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.out.empty());
    EXPECT_NE(unknown.err.find("unknown command 'no-such-command'"), std::string::npos);
}

TEST(ProcessRunner, PassesArgumentsVerbatimAndFeedsStdin)
{
    ProcessOptions options;
    options.standardInput = std::string(200000, 'a') + "\n";
    const auto cat = runProcess("/bin/cat", {}, options);
    EXPECT_EQ(cat.exitCode, 0);
    EXPECT_EQ(cat.out, options.standardInput);
    const auto echo = runProcess("/bin/echo", {"a b", "*", "$HOME"});
    EXPECT_EQ(echo.out, "a b * $HOME\n");
}

TEST(ProcessRunner, SetsEnvironmentAndReportsMissingProgram)
{
    ProcessOptions options;
    options.environment = {{"GENU_RUNNER_CHECK", "42"}};
    const auto env = runProcess("/usr/bin/env", {}, options);
    EXPECT_NE(env.out.find("GENU_RUNNER_CHECK=42\n"), std::string::npos);
    const auto missing = runProcess("/no/such/program", {});
    EXPECT_EQ(missing.exitCode, 127);
}

TEST(ProcessRunner, KillsAChildPastItsTimeout)
{
    ProcessOptions options;
    options.timeoutSeconds = 0.2;
    const auto slow = runProcess("/bin/sleep", {"5"}, options);
    EXPECT_TRUE(slow.timedOut);
    EXPECT_EQ(slow.exitCode, 128 + 9);
}

} // namespace
