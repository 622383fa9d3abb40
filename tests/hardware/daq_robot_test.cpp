// The DAQ backend (hardware/daq/daq_robot.hpp) through a scripted device: mapping, scaling, signs,
// saturation, DAC quantization, the brake and heartbeat lifecycle and faults on device errors.
#include "hardware/daq/daq_robot.hpp"
#include "tests/hardware/daq_fake_device.hpp"
#include "tests/support/allocation_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using genu::hardware::DaqConfiguration;
using genu::hardware::DaqRobot;
using genu::hardware::RobotFault;
using genu::hardware::RobotIoError;
using genu::hardware::RobotStatus;
using genu::model::ActuatorVector;
using genu::test::FakeDaqDevice;

constexpr double kPeriod = 0.01;
constexpr unsigned kBrakeA = 4;
constexpr unsigned kBrakeB = 5;
constexpr unsigned kHeartbeat = 6;

std::array<genu::model::Drive, 4> cf1Drives()
{
    genu::model::Drive external;
    external.forcePerVolt = 28.4628;
    external.saturationVolts = 5.0;
    external.metresPerCount = 2.0e-5;
    genu::model::Drive central = external;
    central.forcePerVolt = 246.6779;
    central.metresPerCount = 2.3077e-6;
    return {external, external, external, central};
}

// A deliberately scrambled wiring, so that a mix-up of actuator and channel shows.
DaqConfiguration scrambledConfiguration()
{
    DaqConfiguration c;
    c.analogOutput = {"/dev/fake-daq", FakeDaqDevice::kAnalogOutputSubdevice};
    c.counter = {"/dev/fake-daq", FakeDaqDevice::kCounterSubdevice};
    c.digitalOutput = {"/dev/fake-daq", FakeDaqDevice::kDigitalOutputSubdevice};
    const unsigned outputs[4] = {2, 0, 3, 1};
    const unsigned counters[4] = {1, 3, 0, 2};
    const double forceSigns[4] = {1.0, -1.0, 1.0, -1.0};
    const double encoderSigns[4] = {-1.0, 1.0, 1.0, -1.0};
    const double offsets[4] = {0.65, 0.66, 0.67, 0.55};
    for (std::size_t i = 0; i < 4; ++i) {
        c.actuators[i] = {outputs[i], counters[i], forceSigns[i], encoderSigns[i], offsets[i]};
    }
    c.brakeChannels = {kBrakeA, kBrakeB};
    c.brakeReleaseLevel = true;
    c.heartbeatChannel = kHeartbeat;
    return c;
}

// The DAC code of v volts on the fake's -5..5 V, 12-bit range.
std::uint32_t code(double volts)
{
    return static_cast<std::uint32_t>(std::lround((volts + 5.0) / 10.0 * 4095.0));
}

class DaqRobotTest : public ::testing::Test {
protected:
    FakeDaqDevice device_;
    DaqRobot robot_{scrambledConfiguration(), cf1Drives(), device_, device_, device_};
};

TEST_F(DaqRobotTest, ConfigureLeavesZeroVoltsAndEngagedBrakes)
{
    device_.dac.fill(0);
    device_.digital.fill(true);
    robot_.configure(kPeriod);
    EXPECT_TRUE(device_.isOpen());
    for (const unsigned channel : {0u, 1u, 2u, 3u}) {
        EXPECT_EQ(device_.dac[channel], code(0.0)) << channel;
    }
    EXPECT_FALSE(device_.digital[kBrakeA]);
    EXPECT_FALSE(device_.digital[kBrakeB]);
    EXPECT_FALSE(robot_.active());
    EXPECT_EQ(robot_.read().status, RobotStatus::Inactive);
}

TEST_F(DaqRobotTest, ReadMapsCountersToActuatorsWithSignsScaleAndOffset)
{
    // Actuator i reads counter {1, 3, 0, 2}[i].
    device_.counter[1] = 1000;
    device_.counter[3] = 2000;
    device_.counter[0] = 3000;
    device_.counter[2] = 40000;
    robot_.configure(kPeriod);
    const auto reading = robot_.read();
    EXPECT_DOUBLE_EQ(reading.q[0], 0.65 - 1000 * 2.0e-5);
    EXPECT_DOUBLE_EQ(reading.q[1], 0.66 + 2000 * 2.0e-5);
    EXPECT_DOUBLE_EQ(reading.q[2], 0.67 + 3000 * 2.0e-5);
    EXPECT_DOUBLE_EQ(reading.q[3], 0.55 - 40000 * 2.3077e-6);
    EXPECT_EQ(reading.fault, RobotFault::None);
}

TEST_F(DaqRobotTest, CounterBelowZeroAndWrappingCountOnwards)
{
    device_.counter[1] = device_.counterMaxdata; // one count below zero
    robot_.configure(kPeriod);
    EXPECT_EQ(robot_.counts()[0], -1);
    EXPECT_DOUBLE_EQ(robot_.read().q[0], 0.65 + 2.0e-5);
    // Forward through the wrap: maxdata -> 5 is 6 counts on.
    device_.counter[1] = 5;
    robot_.read();
    EXPECT_EQ(robot_.counts()[0], 5);
    // Then around the whole 24-bit range in steps shorter than half of it.
    for (int k = 0; k < 4; ++k) {
        device_.counter[1] = (device_.counter[1] + 0x500000u) & 0xFFFFFFu;
        robot_.read();
    }
    EXPECT_EQ(robot_.counts()[0], 5 + 4 * 0x500000);
}

TEST_F(DaqRobotTest, WriteMapsForcesToChannelsWithSignsAndForcePerVolt)
{
    robot_.configure(kPeriod);
    robot_.activate();
    // Actuator i drives output {2, 0, 3, 1}[i], force signs {+, -, +, -}.
    robot_.write(ActuatorVector(28.4628, 2 * 28.4628, -3 * 28.4628, 246.6779));
    EXPECT_EQ(device_.dac[2], code(1.0));
    EXPECT_EQ(device_.dac[0], code(-2.0));
    EXPECT_EQ(device_.dac[3], code(-3.0));
    EXPECT_EQ(device_.dac[1], code(-1.0));
}

TEST_F(DaqRobotTest, ForcesBeyondTheDriveRangeSaturateAtFiveVolts)
{
    robot_.configure(kPeriod);
    robot_.activate();
    robot_.write(ActuatorVector(1e6, 1e6, -1e6, std::numeric_limits<double>::quiet_NaN()));
    EXPECT_EQ(device_.dac[2], 4095u);     // +5 V
    EXPECT_EQ(device_.dac[0], 0u);        // -5 V (force sign -1)
    EXPECT_EQ(device_.dac[3], 0u);        // -5 V
    EXPECT_EQ(device_.dac[1], code(0.0)); // NaN: 0 V
    EXPECT_EQ(robot_.dacCode(0, 142.314), 4095u);
    EXPECT_LT(robot_.dacCode(0, 140.0), 4095u);
}

TEST_F(DaqRobotTest, DacCodesQuantizeToTwelveBits)
{
    robot_.configure(kPeriod);
    const double step = 10.0 / 4095.0; // V per code
    // Forces that map to codes 2048 +- 0.4 and +- 0.6 round to the nearest code.
    const double zero = 2048.0 * step - 5.0;
    EXPECT_EQ(robot_.dacCode(0, (zero + 0.4 * step) * 28.4628), 2048u);
    EXPECT_EQ(robot_.dacCode(0, (zero + 0.6 * step) * 28.4628), 2049u);
    EXPECT_EQ(robot_.dacCode(0, (zero - 0.6 * step) * 28.4628), 2047u);
    EXPECT_EQ(robot_.dacCode(0, 0.0), 2048u);
}

TEST_F(DaqRobotTest, WriteIsIgnoredUntilActivated)
{
    robot_.configure(kPeriod);
    robot_.write(ActuatorVector::Constant(50.0));
    for (const unsigned channel : {0u, 1u, 2u, 3u}) {
        EXPECT_EQ(device_.dac[channel], code(0.0));
    }
}

TEST_F(DaqRobotTest, BrakesReleaseOnActivateAndEngageOnDeactivateWithZeroForce)
{
    robot_.configure(kPeriod);
    robot_.activate();
    EXPECT_TRUE(device_.digital[kBrakeA]);
    EXPECT_TRUE(device_.digital[kBrakeB]);
    EXPECT_EQ(robot_.read().status, RobotStatus::Ok);
    robot_.write(ActuatorVector::Constant(50.0));
    EXPECT_NE(device_.dac[2], code(0.0));
    robot_.deactivate();
    EXPECT_FALSE(device_.digital[kBrakeA]);
    EXPECT_FALSE(device_.digital[kBrakeB]);
    for (const unsigned channel : {0u, 1u, 2u, 3u}) {
        EXPECT_EQ(device_.dac[channel], code(0.0));
    }
    EXPECT_EQ(robot_.read().status, RobotStatus::Inactive);
}

// The supervisor's standstill in a hold: the brakes go on while the drives stay enabled and keep
// their hold force, the outputs are written only when the wish changes, and a failed write is a
// device error (zero force, brakes on).
TEST_F(DaqRobotTest, BrakesHoldAStandstillWhileTheDrivesKeepTheirForce)
{
    robot_.configure(kPeriod);
    robot_.activate();
    robot_.setBrakes(true);
    EXPECT_FALSE(device_.digital[kBrakeA]);
    EXPECT_FALSE(device_.digital[kBrakeB]);
    robot_.write(ActuatorVector::Constant(50.0));
    EXPECT_NE(device_.dac[2], code(0.0)) << "the drives hold under the brakes";
    EXPECT_EQ(robot_.read().status, RobotStatus::Ok);
    const int toggles = device_.digitalToggles[kBrakeA];
    for (int k = 0; k < 10; ++k) {
        robot_.setBrakes(true);
    }
    EXPECT_EQ(device_.digitalToggles[kBrakeA], toggles);
    robot_.setBrakes(false);
    EXPECT_TRUE(device_.digital[kBrakeA]);
    EXPECT_TRUE(device_.digital[kBrakeB]);

    device_.failDigitalWrite = true;
    robot_.setBrakes(true);
    EXPECT_EQ(robot_.fault(), RobotFault::DeviceError);
    EXPECT_EQ(robot_.read().status, RobotStatus::Faulted);
    for (const unsigned channel : {0u, 1u, 2u, 3u}) {
        EXPECT_EQ(device_.dac[channel], code(0.0));
    }
}

TEST_F(DaqRobotTest, ActivateReleasesBrakesASessionLeftOn)
{
    robot_.configure(kPeriod);
    robot_.activate();
    robot_.setBrakes(true);
    robot_.deactivate();
    robot_.activate();
    EXPECT_TRUE(device_.digital[kBrakeA]);
    robot_.setBrakes(true); // a new wish, written again
    EXPECT_FALSE(device_.digital[kBrakeA]);
}

TEST_F(DaqRobotTest, ActiveLowBrakesUseTheOtherLevel)
{
    DaqConfiguration c = scrambledConfiguration();
    c.brakeReleaseLevel = false;
    DaqRobot robot(c, cf1Drives(), device_, device_, device_);
    robot.configure(kPeriod);
    EXPECT_TRUE(device_.digital[kBrakeA]);
    robot.activate();
    EXPECT_FALSE(device_.digital[kBrakeA]);
}

TEST_F(DaqRobotTest, HeartbeatFollowsEveryTick)
{
    robot_.configure(kPeriod);
    robot_.activate();
    const int before = device_.digitalToggles[kHeartbeat];
    for (int tick = 0; tick < 10; ++tick) {
        robot_.setHeartbeat(tick % 2 == 0);
        EXPECT_EQ(device_.digital[kHeartbeat], tick % 2 == 0);
    }
    EXPECT_EQ(device_.digitalToggles[kHeartbeat] - before, 10);
}

TEST_F(DaqRobotTest, CounterFailureLatchesDeviceErrorAndGoesToTheSafeState)
{
    robot_.configure(kPeriod);
    robot_.activate();
    robot_.write(ActuatorVector::Constant(50.0));
    device_.failCounterRead = true;
    const auto reading = robot_.read();
    EXPECT_EQ(reading.status, RobotStatus::Faulted);
    EXPECT_EQ(reading.fault, RobotFault::DeviceError);
    EXPECT_EQ(robot_.fault(), RobotFault::DeviceError);
    EXPECT_FALSE(device_.digital[kBrakeA]);
    EXPECT_EQ(device_.dac[2], code(0.0));
    // Latched: healthy reads and writes do not bring it back.
    device_.failCounterRead = false;
    EXPECT_EQ(robot_.read().status, RobotStatus::Faulted);
    robot_.write(ActuatorVector::Constant(50.0));
    EXPECT_EQ(device_.dac[2], code(0.0));
    EXPECT_THROW(robot_.activate(), RobotIoError);
    // configure() clears it.
    robot_.configure(kPeriod);
    EXPECT_EQ(robot_.fault(), RobotFault::None);
}

TEST_F(DaqRobotTest, AnalogWriteFailureLatchesDeviceErrorAndEngagesBrakes)
{
    robot_.configure(kPeriod);
    robot_.activate();
    device_.failAnalogWrite = true;
    robot_.write(ActuatorVector::Constant(10.0));
    EXPECT_EQ(robot_.fault(), RobotFault::DeviceError);
    EXPECT_FALSE(robot_.active());
    EXPECT_FALSE(device_.digital[kBrakeA]);
    EXPECT_EQ(robot_.read().status, RobotStatus::Faulted);
}

TEST_F(DaqRobotTest, HeartbeatFailureLatchesDeviceError)
{
    robot_.configure(kPeriod);
    robot_.activate();
    device_.failDigitalWrite = true;
    robot_.setHeartbeat(true);
    EXPECT_EQ(robot_.fault(), RobotFault::DeviceError);
    EXPECT_FALSE(robot_.active());
}

TEST_F(DaqRobotTest, OnErrorCommandsZeroForceAndEngagesBrakes)
{
    robot_.configure(kPeriod);
    robot_.activate();
    robot_.write(ActuatorVector::Constant(50.0));
    robot_.onError();
    EXPECT_FALSE(robot_.active());
    EXPECT_FALSE(device_.digital[kBrakeA]);
    for (const unsigned channel : {0u, 1u, 2u, 3u}) {
        EXPECT_EQ(device_.dac[channel], code(0.0));
    }
}

TEST_F(DaqRobotTest, MissingDeviceFailsConfigure)
{
    device_.failOpen = true;
    EXPECT_THROW(robot_.configure(kPeriod), RobotIoError);
    EXPECT_THROW(robot_.activate(), RobotIoError);
}

TEST_F(DaqRobotTest, ChannelTheDeviceLacksFailsConfigureNamingIt)
{
    DaqConfiguration c = scrambledConfiguration();
    c.actuators[3].counterChannel = 9;
    DaqRobot robot(c, cf1Drives(), device_, device_, device_);
    try {
        robot.configure(kPeriod);
        FAIL() << "configure() accepted counter channel 9";
    } catch (const RobotIoError& error) {
        EXPECT_NE(std::string(error.what()).find("no channel 9"), std::string::npos)
            << error.what();
    }
}

TEST_F(DaqRobotTest, RangeNarrowerThanTheDriveSaturationFailsConfigure)
{
    device_.range = {0.0, 10.0};
    try {
        robot_.configure(kPeriod);
        FAIL() << "configure() accepted a 0..10 V range";
    } catch (const RobotIoError& error) {
        EXPECT_NE(std::string(error.what()).find("does not cover"), std::string::npos)
            << error.what();
    }
}

TEST_F(DaqRobotTest, TickPathDoesNotAllocate)
{
    robot_.configure(kPeriod);
    robot_.activate();
    const ActuatorVector tau(10.0, -20.0, 30.0, 400.0);
    genu::test::AllocationGuard guard;
    for (int tick = 0; tick < 100; ++tick) {
        device_.counter[0] += 3;
        const auto reading = robot_.read();
        robot_.write(tau + reading.q);
        robot_.setHeartbeat(tick % 2 == 0);
        robot_.setBrakes(tick % 20 >= 10);
    }
    robot_.onError();
    EXPECT_EQ(guard.allocations(), 0u);
}

} // namespace

namespace {

TEST_F(DaqRobotTest, SignCheckWritesOnlyWhileTheBrakesAreEngaged)
{
    robot_.configure(kPeriod);
    EXPECT_TRUE(robot_.writeWithBrakesEngaged(ActuatorVector(28.4628, 0.0, 0.0, 0.0)));
    EXPECT_EQ(device_.dac[2], code(1.0));
    EXPECT_FALSE(device_.digital[kBrakeA]);
    robot_.activate();
    EXPECT_FALSE(robot_.writeWithBrakesEngaged(ActuatorVector(2 * 28.4628, 0.0, 0.0, 0.0)));
    EXPECT_EQ(device_.dac[2], code(0.0)); // activate() wrote zero force, nothing since
    robot_.deactivate();
    device_.failAnalogWrite = true;
    EXPECT_FALSE(robot_.writeWithBrakesEngaged(ActuatorVector::Zero()));
    EXPECT_EQ(robot_.fault(), RobotFault::DeviceError);
}

} // namespace
