#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/temporary_directory.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using genu::test::parseNumericCsv;
using genu::test::runCli;
using genu::test::writeTextFile;
namespace fs = std::filesystem;

const std::string kHeader =
    "q13,q23,q33,q42,xm,zm,theta,psi,det_jacobian,ots12,ots13,ots14,ots23,ots24,ots34";

class KinematicsCommand : public ::testing::Test {
protected:
    std::string write(const std::string& name, const std::string& text) const
    {
        return writeTextFile(dir_.file(name), text);
    }
    std::string path(const std::string& name) const { return dir_.file(name); }

    genu::test::TemporaryDirectory dir_{"genu-kinematics-"};
};

std::string full(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

const std::vector<genu::model::Pose> kPoses{{0.0, 0.70, 0.0, 0.0},
    {0.029390, 0.608390, 0.082380, 0.025656}, {-0.1, 0.72, 0.1, -0.15}, {0.05, 0.75, -0.05, 0.2}};

TEST_F(KinematicsCommand, PoseInputGivesInverseKinematicsAndIndices)
{
    std::string text = "xm zm theta psi\n# comment line\n";
    for (const auto& x : kPoses) {
        text += full(x[0]) + " " + full(x[1]) + " " + full(x[2]) + " " + full(x[3]) + "\n";
    }
    const auto r = runCli({"kinematics", "--from", "pose", "--input", write("poses.txt", text)});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string header;
    const auto rows = parseNumericCsv(r.out, header);
    EXPECT_EQ(header, kHeader);
    ASSERT_EQ(rows.size(), kPoses.size());
    const genu::model::Geometry g = genu::model::defaultRobotDescription().geometry;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 15u);
        const genu::model::ActuatorVector q = genu::model::actuatorLengths(g, kPoses[i]);
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(rows[i][static_cast<std::size_t>(k)], q[k]) << "full precision, row " << i;
            EXPECT_EQ(rows[i][static_cast<std::size_t>(4 + k)], kPoses[i][k]);
        }
        EXPECT_GT(rows[i][8], 0.0);
        for (std::size_t k = 9; k < 15; ++k) {
            EXPECT_GE(rows[i][k], 0.0);
            EXPECT_LE(rows[i][k], 90.0);
        }
    }
}

TEST_F(KinematicsCommand, QindInputRecoversPosesRowAfterRowIntoOutputFile)
{
    const genu::model::Geometry g = genu::model::defaultRobotDescription().geometry;
    std::string text;
    for (const auto& x : kPoses) {
        const genu::model::ActuatorVector q = genu::model::actuatorLengths(g, x);
        text += full(q[0]) + "," + full(q[1]) + "," + full(q[2]) + "," + full(q[3]) + "\n";
    }
    const std::string output = path("out.csv");
    const auto r = runCli(
        {"kinematics", "--from=qind", "--input", write("qind.csv", text), "--output", output});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const std::string written = genu::test::readTextFile(output);
    std::string header;
    const auto rows = parseNumericCsv(written, header);
    EXPECT_EQ(header, kHeader);
    ASSERT_EQ(rows.size(), kPoses.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(rows[i][static_cast<std::size_t>(4 + k)], kPoses[i][k], 1e-10)
                << "row " << i;
        }
    }
}

TEST_F(KinematicsCommand, NonConvergentRowIsNaNNamedOnStderrAndExitsThree)
{
    const std::string text = "0.646425,0.652297,0.655796,0.620230\n1.9,0.3,1.9,0.6\n0.646425,0."
                             "652297,0.655796,0.620230\n";
    const std::string input = write("bad-row.csv", text);
    const std::string output = path("out.csv");
    const auto r = runCli({"kinematics", "--from", "qind", "--input", input, "--output", output});
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find(input + ":2: forward kinematics failed"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(input + ":1:"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(input + ":3:"), std::string::npos) << r.err;
    const std::string written = genu::test::readTextFile(output);
    std::string header;
    const auto rows = parseNumericCsv(written, header);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_TRUE(std::isnan(rows[1][4]));
    EXPECT_TRUE(std::isnan(rows[1][8]));
    EXPECT_EQ(rows[1][0], 1.9); // the input stays readable
    EXPECT_NEAR(rows[0][4], 0.029390, 2e-5);
    EXPECT_NEAR(rows[2][4], rows[0][4], 1e-12); // warm start survives the failed row
}

TEST_F(KinematicsCommand, BadInputExitsTwoNamingFileLineColumnWithoutOutputFile)
{
    struct Case {
        std::string name, text, where;
    };
    const Case cases[] = {
        {"columns.csv", "0.7,0.7,0.7,0.7\n0.7,0.7,0.7\n", ":2:4: expected 4 columns, found 3"},
        {"extra.csv", "0.7 0.7 0.7 0.7 0.1\n", ":1:5: expected 4 columns, found 5"},
        {"text.csv", "0.7,0.7,0.7,0.7\n# note\n0.7,x,0.7,0.7\n",
            ":3:2: 'x' is not a finite number"},
        {"infinite.csv", "0.7,0.7,inf,0.7\n", ":1:3:"},
    };
    for (const Case& c : cases) {
        const std::string input = write(c.name, c.text);
        const std::string output = path("never.csv");
        const auto r =
            runCli({"kinematics", "--from", "qind", "--input", input, "--output", output});
        EXPECT_EQ(r.exitCode, 2) << c.name;
        EXPECT_NE(r.err.find(input + c.where), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
        EXPECT_FALSE(fs::exists(output)) << c.name;
        EXPECT_FALSE(fs::exists(output + ".partial")) << c.name;
    }
}

TEST_F(KinematicsCommand, BadOptionsExitTwo)
{
    const std::string input = write("ok.csv", "0,0.7,0,0\n");
    const auto missingFile =
        runCli({"kinematics", "--from", "pose", "--input", path("absent.csv")});
    EXPECT_EQ(missingFile.exitCode, 2);
    EXPECT_NE(missingFile.err.find("absent.csv"), std::string::npos);
    const auto badFrom = runCli({"kinematics", "--from", "cart", "--input", input});
    EXPECT_EQ(badFrom.exitCode, 2);
    EXPECT_NE(badFrom.err.find("--from"), std::string::npos);
    const auto noFrom = runCli({"kinematics", "--input", input});
    EXPECT_EQ(noFrom.exitCode, 2);
    EXPECT_NE(noFrom.err.find("--from"), std::string::npos);
    const auto noInput = runCli({"kinematics", "--from", "pose"});
    EXPECT_EQ(noInput.exitCode, 2);
    EXPECT_NE(noInput.err.find("--input"), std::string::npos);
    const auto unknown = runCli({"kinematics", "--from", "pose", "--input", input, "--rows", "3"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("unknown option --rows"), std::string::npos);
}

} // namespace
