// genu-cli hw check (app/cli/hw_check_command.cpp) on a machine without a DAQ card.
#include "tests/support/process_runner.hpp"
#include "tests/support/temporary_directory.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

using genu::test::readTextFile;
using genu::test::runCli;
using genu::test::writeTextFile;

const std::string kShippedPath =
    std::string(GENU_SOURCE_DIR) + "/resources/hardware/upv-pci1720-pci1784.json";

std::string replaceAll(std::string text, const std::string& from, const std::string& to)
{
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

class HwCheck : public ::testing::Test {
protected:
    std::string write(const std::string& name, const std::string& text) const
    {
        return writeTextFile(dir_.file(name), text);
    }

    genu::test::TemporaryDirectory dir_{"genu-hw-check-"};
};

TEST_F(HwCheck, WithoutACardExitsThreeWithOneClearLine)
{
    const std::string missing = dir_.file("comedi-missing");
    std::string text = replaceAll(readTextFile(kShippedPath), "/dev/comedi0", missing);
    text = replaceAll(text, "/dev/comedi1", missing);
    const std::string config = write("daq.json", text);
    const auto result = runCli({"hw", "check", "--config", config, "--seconds", "0.05"});
    EXPECT_EQ(result.exitCode, 3) << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_NE(result.err.find("genu-cli hw check: no usable DAQ card: " + missing +
                  ": cannot open the DAQ device"),
        std::string::npos)
        << result.err;
    // One line: the message and its newline.
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
}

TEST_F(HwCheck, BadConfigurationExitsTwoNamingFileAndKey)
{
    const std::string config = write("daq.json",
        replaceAll(readTextFile(kShippedPath), "\"encoder_sign\": 1", "\"encoder_sign\": 0"));
    const auto result = runCli({"hw", "check", "--config", config});
    EXPECT_EQ(result.exitCode, 2) << result.err;
    // File, line and column of the value, its JSON pointer and the problem.
    EXPECT_NE(result.err.find(config + ":11:"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(": /actuators/0/encoder_sign: expected 1 or -1"), std::string::npos)
        << result.err;
}

TEST_F(HwCheck, BadDurationExitsTwoNamingTheOption)
{
    const auto result = runCli({"hw", "check", "--config", kShippedPath, "--seconds", "-1"});
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("--seconds"), std::string::npos) << result.err;
}

} // namespace

namespace {

TEST_F(HwCheck, SignCheckForceAboveOneVoltExitsTwo)
{
    // 1 V is 28.4628 N on an external drive.
    const auto result = runCli({"hw", "check", "--config", kShippedPath, "--force", "30,0,0,0"});
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("option --force: item 1"), std::string::npos) << result.err;
}

} // namespace
