// genu-cli --robot FILE (app/cli/robot_option.hpp), exercised through `genu-cli model`.
#include "tests/support/process_runner.hpp"
#include "tests/support/temporary_directory.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace {

using genu::test::readTextFile;
using genu::test::runCli;
using genu::test::writeTextFile;

const std::string kCf1Path =
    std::string(GENU_SOURCE_DIR) + "/resources/robots/upv-3ups-rpu-cf1.json";

class RobotOption : public ::testing::Test {
protected:
    // The CF1 file with its one occurrence of from replaced by to, written to the temporary folder.
    std::string writeMutated(
        const std::string& name, const std::string& from, const std::string& to) const
    {
        std::string text = readTextFile(kCf1Path);
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) {
            text.replace(at, from.size(), to);
        }
        return writeTextFile(dir_.file(name), text);
    }

    genu::test::TemporaryDirectory dir_{"genu-robot-option-"};
};

TEST_F(RobotOption, FileOfTheBuiltinRobotGivesTheDefaultOutput)
{
    const auto builtin = runCli({"model", "--pose", "0,0.7,0,0"});
    const auto fromFile = runCli({"model", "--pose", "0,0.7,0,0", "--robot", kCf1Path});
    ASSERT_EQ(builtin.exitCode, 0) << builtin.err;
    ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
    EXPECT_EQ(fromFile.out, builtin.out);
}

TEST_F(RobotOption, AnotherConfigurationChangesTheModel)
{
    // The central joint on the base axis (d4 = 0), as in the lab's configurations CF0 and CF3.
    const std::string path =
        writeMutated("d4.json", "\"central_offset_m\": 0.15", "\"central_offset_m\": 0.0");
    const auto cf1 = runCli({"model", "--pose", "0,0.7,0,0"});
    const auto cf0 = runCli({"model", "--pose", "0,0.7,0,0", "--robot=" + path});
    ASSERT_EQ(cf0.exitCode, 0) << cf0.err;
    EXPECT_NE(cf0.out, cf1.out);
}

TEST_F(RobotOption, BadDescriptionExitsTwoNamingFileAndKeyPath)
{
    const std::string path = writeMutated("bad.json", "\"mass_kg\": 1.73524", "\"mass_kg\": -1");
    const auto r = runCli({"model", "--pose", "0,0.7,0,0", "--robot", path});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    // File, line and column of the value, the problem, and its key path.
    EXPECT_NE(
        r.err.find(path + ":24:24: negative mass -1 (at /bodies/42/mass_kg)"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

TEST_F(RobotOption, InvalidJsonExitsTwoNamingLineAndColumn)
{
    const std::string path = writeMutated("nan.json", "\"mass_kg\": 1.73524", "\"mass_kg\": NaN");
    const auto r = runCli({"model", "--pose", "0,0.7,0,0", "--robot", path});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    const std::string text = readTextFile(path);
    const std::size_t at = text.find("NaN");
    const std::size_t line = 1 +
        static_cast<std::size_t>(
            std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    const std::size_t column = at - text.rfind('\n', at);
    const std::string where =
        path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    EXPECT_NE(r.err.find(where + "invalid literal 'NaN'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/bodies/42/mass_kg"), std::string::npos) << r.err;
}

TEST_F(RobotOption, MissingFileExitsTwo)
{
    const std::string path = dir_.file("absent.json");
    const auto r = runCli({"model", "--pose", "0,0.7,0,0", "--robot", path});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(path + ": cannot open"), std::string::npos) << r.err;
    const auto directory = runCli({"model", "--pose", "0,0.7,0,0", "--robot", dir_.path()});
    EXPECT_EQ(directory.exitCode, 2);
    EXPECT_NE(directory.err.find("is a directory"), std::string::npos) << directory.err;
}

} // namespace
