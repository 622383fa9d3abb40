#include "hardware/replay_robot.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

using genu::hardware::readEncoderRecording;
using genu::hardware::ReplayRobot;
using genu::hardware::RobotIoError;
using genu::hardware::RobotStatus;
using genu::model::ActuatorVector;

std::vector<ActuatorVector> rampRows(int n)
{
    std::vector<ActuatorVector> rows;
    for (int k = 0; k < n; ++k) {
        rows.push_back(ActuatorVector(0.1 + 0.001 * k, 0.2, 0.3, 0.4 - 0.001 * k));
    }
    return rows;
}

// A file in the temporary directory, removed with the object.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& text)
        : path_(::testing::TempDir() + "genu_replay_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt")
    {
        std::ofstream(path_) << text;
    }
    ~TemporaryFile() { std::remove(path_.c_str()); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

TEST(ReplayRobot, PlaysTheRowsInOrderAtTheRecordedPeriod)
{
    ReplayRobot robot(rampRows(5), 0.01);
    robot.configure(0.01);
    EXPECT_EQ(robot.read().status, RobotStatus::Inactive);
    robot.configure(0.01);
    robot.activate();
    for (int k = 0; k < 5; ++k) {
        const auto reading = robot.read();
        EXPECT_EQ(reading.status, RobotStatus::Ok);
        EXPECT_DOUBLE_EQ(reading.q[0], 0.1 + 0.001 * k);
        EXPECT_DOUBLE_EQ(reading.q[3], 0.4 - 0.001 * k);
    }
    const auto after = robot.read();
    EXPECT_EQ(after.status, RobotStatus::EndOfData);
    EXPECT_DOUBLE_EQ(after.q[0], 0.104);
}

TEST(ReplayRobot, HoldsEachRowWhenTheControlPeriodIsShorter)
{
    ReplayRobot robot(rampRows(4), 0.01);
    robot.configure(0.001);
    robot.activate();
    for (int k = 0; k < 40; ++k) {
        const auto reading = robot.read();
        ASSERT_EQ(reading.status, RobotStatus::Ok) << k;
        EXPECT_DOUBLE_EQ(reading.q[0], 0.1 + 0.001 * (k / 10)) << k;
    }
    EXPECT_EQ(robot.read().status, RobotStatus::EndOfData);
}

TEST(ReplayRobot, SkipsRowsWhenTheControlPeriodIsLonger)
{
    ReplayRobot robot(rampRows(10), 0.01);
    robot.configure(0.03);
    robot.activate();
    EXPECT_DOUBLE_EQ(robot.read().q[0], 0.100);
    EXPECT_DOUBLE_EQ(robot.read().q[0], 0.103);
    EXPECT_DOUBLE_EQ(robot.read().q[0], 0.106);
    EXPECT_DOUBLE_EQ(robot.read().q[0], 0.109);
    EXPECT_EQ(robot.read().status, RobotStatus::EndOfData);
}

TEST(ReplayRobot, RecordsCommandsUpToItsLogCapacityAndMovesNothing)
{
    ReplayRobot robot(rampRows(3), 0.01, 2);
    robot.configure(0.01);
    robot.write(ActuatorVector::Constant(9.0)); // inactive: ignored
    robot.activate();
    robot.write(ActuatorVector::Constant(1.0));
    robot.write(ActuatorVector::Constant(2.0));
    robot.write(ActuatorVector::Constant(3.0));
    EXPECT_EQ(robot.writes(), 3u);
    ASSERT_EQ(robot.forceLog().size(), 2u);
    EXPECT_DOUBLE_EQ(robot.forceLog()[1][0], 2.0);
    EXPECT_DOUBLE_EQ(robot.lastForce()[0], 3.0);
    EXPECT_DOUBLE_EQ(robot.read().q[0], 0.1);
    robot.setHeartbeat(true);
    robot.setHeartbeat(false);
    robot.setHeartbeat(false);
    EXPECT_EQ(robot.heartbeatToggles(), 2u);
    robot.onError();
    EXPECT_EQ(robot.errors(), 1u);
    EXPECT_DOUBLE_EQ(robot.lastForce()[0], 0.0);
    robot.deactivate();
    EXPECT_FALSE(robot.active());
}

TEST(ReplayRobot, RefusesAnEmptyRecordingOrABadPeriod)
{
    ReplayRobot empty({}, 0.01);
    EXPECT_THROW(empty.configure(0.01), RobotIoError);
    ReplayRobot robot(rampRows(2), 0.0);
    EXPECT_THROW(robot.configure(0.01), RobotIoError);
    ReplayRobot unconfigured(rampRows(2), 0.01);
    EXPECT_THROW(unconfigured.activate(), RobotIoError);
}

TEST(EncoderRecording, ReadsRowsSkippingBlankAndCommentLines)
{
    TemporaryFile file("# q13 q23 q33 q42\n0.1 0.2 0.3 0.4\n\n  0.11\t0.21 0.31 0.41  \r\n");
    const auto rows = readEncoderRecording(file.path());
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[1][0], 0.11);
    EXPECT_DOUBLE_EQ(rows[1][3], 0.41);
}

TEST(EncoderRecording, NamesFileLineAndColumnOfBadInput)
{
    TemporaryFile shortRow("0.1 0.2 0.3 0.4\n0.1 0.2 0.3\n");
    try {
        readEncoderRecording(shortRow.path());
        FAIL() << "no error for a short row";
    } catch (const RobotIoError& error) {
        EXPECT_EQ(std::string(error.what()),
            shortRow.path() + ":2:12: expected 4 values (q13 q23 q33 q42, m), found 3");
    }
    TemporaryFile notNumber("0.1 0.2 x 0.4\n");
    try {
        readEncoderRecording(notNumber.path());
        FAIL() << "no error for a word";
    } catch (const RobotIoError& error) {
        EXPECT_EQ(std::string(error.what()), notNumber.path() + ":1:9: not a finite number");
    }
    TemporaryFile tooMany("0.1 0.2 0.3 0.4 0.5\n");
    EXPECT_THROW(readEncoderRecording(tooMany.path()), RobotIoError);
    EXPECT_THROW(
        readEncoderRecording(::testing::TempDir() + "genu_no_such_recording.txt"), RobotIoError);
}

} // namespace
