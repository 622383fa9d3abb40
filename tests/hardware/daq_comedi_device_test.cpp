// ComediDevice (hardware/daq/comedi_device.hpp) without a card: what a missing device says.
#include "hardware/daq/comedi_device.hpp"
#include "hardware/robot_io.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using genu::hardware::ComediDevice;
using genu::hardware::DaqSubdeviceKind;
using genu::hardware::RobotIoError;

TEST(ComediDevice, MissingDevicePathGivesAClearError)
{
    ComediDevice device("/dev/genu-no-such-comedi");
    try {
        device.open();
        FAIL() << "opened a device that does not exist";
    } catch (const RobotIoError& error) {
        const std::string message = error.what();
        EXPECT_EQ(message.rfind("/dev/genu-no-such-comedi: cannot open the DAQ device: ", 0), 0u)
            << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_FALSE(device.isOpen());
}

TEST(ComediDevice, ClosedDeviceRefusesQueriesAndFailsTickOperations)
{
    ComediDevice device("/dev/genu-no-such-comedi");
    EXPECT_THROW(device.maxdata(DaqSubdeviceKind::AnalogOutput, 0, 0), RobotIoError);
    std::uint32_t raw = 7;
    EXPECT_FALSE(device.counterRead(0, 0, raw));
    EXPECT_EQ(raw, 7u);
    EXPECT_FALSE(device.analogWrite(0, 0, 0, 2048));
    EXPECT_FALSE(device.digitalWrite(0, 0, true));
    device.close();
}

} // namespace
