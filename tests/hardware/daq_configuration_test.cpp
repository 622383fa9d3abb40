// The DAQ configuration file (hardware/daq/daq_configuration.hpp): the shipped file, and errors
// that name the file and the key path.
#include "hardware/daq/daq_configuration.hpp"
#include "hardware/robot_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <iterator>
#include <string>

namespace {

using genu::hardware::parseDaqConfiguration;
using genu::hardware::readDaqConfiguration;
using genu::hardware::RobotIoError;

const std::string kShippedPath =
    std::string(GENU_SOURCE_DIR) + "/resources/hardware/upv-pci1720-pci1784.json";

std::string shippedText()
{
    std::ifstream in(kShippedPath, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The shipped text with its first occurrence of from replaced by to.
std::string mutated(const std::string& from, const std::string& to)
{
    std::string text = shippedText();
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) {
        text.replace(at, from.size(), to);
    }
    return text;
}

std::string errorOf(const std::string& text)
{
    try {
        parseDaqConfiguration(text, "daq.json");
    } catch (const RobotIoError& error) {
        return error.what();
    }
    return "no error";
}

// "daq.json:LINE:COLUMN: <what>": the file, where the value is in it, its JSON pointer and the
// problem, worded as every Genu JSON file's reader words it (core/json/json_reader.hpp).
::testing::AssertionResult locatedError(const std::string& error, const std::string& what)
{
    static const std::regex located(R"(^daq\.json:[0-9]+:[0-9]+: (.*)$)");
    std::smatch m;
    if (!std::regex_match(error, m, located)) {
        return ::testing::AssertionFailure() << "not located by line and column: " << error;
    }
    if (m[1] != what) {
        return ::testing::AssertionFailure() << "'" << m[1] << "' instead of '" << what << "'";
    }
    return ::testing::AssertionSuccess();
}

TEST(DaqConfiguration, ShippedFileReadsWithFourActuatorsBrakesAndHeartbeat)
{
    const auto c = readDaqConfiguration(kShippedPath);
    EXPECT_EQ(c.analogOutput.device, "/dev/comedi0");
    EXPECT_EQ(c.counter.device, "/dev/comedi1");
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(c.actuators[i].analogOutputChannel, i);
        EXPECT_EQ(c.actuators[i].counterChannel, i);
        EXPECT_EQ(c.actuators[i].forceSign, 1.0);
    }
    EXPECT_DOUBLE_EQ(c.actuators[3].homeOffsetMetres, 0.549);
    EXPECT_EQ(c.brakeChannels.size(), 4u);
    EXPECT_TRUE(c.brakeReleaseLevel);
    EXPECT_EQ(c.heartbeatChannel, 4u);
}

TEST(DaqConfiguration, MissingKeyIsNamedByItsPath)
{
    EXPECT_TRUE(locatedError(
        errorOf(mutated("\"heartbeat_channel\": 4,", "")), "/heartbeat_channel: missing key"));
    EXPECT_TRUE(locatedError(errorOf(mutated("\"counter_channel\": 0, ", "")),
        "/actuators/0/counter_channel: missing key"));
}

TEST(DaqConfiguration, BadSignIsNamedByItsPath)
{
    EXPECT_TRUE(locatedError(errorOf(mutated("\"encoder_sign\": 1", "\"encoder_sign\": 2")),
        "/actuators/0/encoder_sign: expected 1 or -1"));
}

TEST(DaqConfiguration, BadChannelNumberIsNamedByItsPath)
{
    EXPECT_TRUE(locatedError(errorOf(mutated("\"subdevice\": 2", "\"subdevice\": -2")),
        "/subdevices/digital_output/subdevice: must be in [0, 65535], found -2"));
    EXPECT_TRUE(
        locatedError(errorOf(mutated("\"channels\": [0, 1, 2, 3]", "\"channels\": [0, 1.5]")),
            "/brakes/channels/1: expected an integer, found 1.5"));
}

TEST(DaqConfiguration, SharedChannelsAreRejected)
{
    EXPECT_TRUE(locatedError(
        errorOf(mutated("\"analog_output_channel\": 1", "\"analog_output_channel\": 0")),
        "/actuators/1/analog_output_channel: channel used by another actuator"));
    EXPECT_TRUE(
        locatedError(errorOf(mutated("\"heartbeat_channel\": 4", "\"heartbeat_channel\": 3")),
            "/heartbeat_channel: channel also used by a brake"));
}

TEST(DaqConfiguration, ActuatorsOutOfOrderAreRejected)
{
    EXPECT_TRUE(locatedError(errorOf(mutated("\"name\": \"q13\"", "\"name\": \"q23\"")),
        "/actuators/0/name: expected \"q13\" (the order is q13, q23, q33, q42)"));
}

TEST(DaqConfiguration, WrongFormatIsRejected)
{
    EXPECT_TRUE(locatedError(errorOf(mutated("genu-daq-configuration", "genu-robot-description")),
        "/format: expected \"genu-daq-configuration\""));
}

TEST(DaqConfiguration, ARefusedValueIsLocatedWhereItStandsInTheFile)
{
    const std::string text = mutated("\"heartbeat_channel\": 4", "\"heartbeat_channel\": 3");
    const std::size_t at = text.find("\"heartbeat_channel\": 3") + 21; // the 3
    const auto line =
        1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    const auto column = static_cast<long>(at - text.rfind('\n', at));
    EXPECT_EQ(errorOf(text),
        "daq.json:" + std::to_string(line) + ":" + std::to_string(column) +
            ": /heartbeat_channel: channel also used by a brake");
}

TEST(DaqConfiguration, InvalidJsonNamesLineAndColumn)
{
    const std::string error = errorOf("{\n  \"format\": ,\n}");
    EXPECT_EQ(error.rfind("daq.json:2:13: ", 0), 0u) << error;
}

TEST(DaqConfiguration, MissingFileIsNamed)
{
    EXPECT_THROW(
        {
            try {
                readDaqConfiguration("/nonexistent/daq.json");
            } catch (const RobotIoError& error) {
                EXPECT_EQ(std::string(error.what()),
                    "/nonexistent/daq.json: cannot open the DAQ configuration");
                throw;
            }
        },
        RobotIoError);
}

} // namespace
