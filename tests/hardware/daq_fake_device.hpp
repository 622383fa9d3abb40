#pragma once

// A scripted DaqDevice for the DAQ backend's tests: a PCI-1720-like analog output subdevice (12
// bits, -5 to 5 V), a counter subdevice and a digital output subdevice, whose last written values
// the tests read back, whose counters they set, and whose operations they can make fail.

#include "hardware/daq/daq_device.hpp"
#include "hardware/robot_io.hpp"

#include <array>
#include <cstdint>
#include <string>

namespace genu::test {

class FakeDaqDevice final : public hardware::DaqDevice {
public:
    static constexpr unsigned kAnalogOutputSubdevice = 0;
    static constexpr unsigned kCounterSubdevice = 1;
    static constexpr unsigned kDigitalOutputSubdevice = 2;
    static constexpr unsigned kChannels = 8;

    const std::string& path() const noexcept override { return path_; }
    void open() override
    {
        if (failOpen) {
            throw hardware::RobotIoError(path_ + ": cannot open the DAQ device: No such device");
        }
        open_ = true;
    }
    void close() noexcept override { open_ = false; }
    bool isOpen() const noexcept override { return open_; }

    std::uint32_t maxdata(
        hardware::DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) override
    {
        check(kind, subdevice, channel);
        return kind == hardware::DaqSubdeviceKind::AnalogOutput ? dacMaxdata
            : kind == hardware::DaqSubdeviceKind::Counter       ? counterMaxdata
                                                                : 1u;
    }
    hardware::VoltageRange analogOutputRange(
        unsigned subdevice, unsigned channel, unsigned) override
    {
        check(hardware::DaqSubdeviceKind::AnalogOutput, subdevice, channel);
        return range;
    }
    void configureDigitalOutput(unsigned subdevice, unsigned channel) override
    {
        check(hardware::DaqSubdeviceKind::DigitalOutput, subdevice, channel);
    }

    bool analogWrite(
        unsigned subdevice, unsigned channel, unsigned, std::uint32_t raw) noexcept override
    {
        if (failAnalogWrite || subdevice != kAnalogOutputSubdevice || channel >= kChannels) {
            return false;
        }
        dac[channel] = raw;
        ++analogWrites;
        return true;
    }
    bool counterRead(unsigned subdevice, unsigned channel, std::uint32_t& raw) noexcept override
    {
        if (failCounterRead || subdevice != kCounterSubdevice || channel >= kChannels) {
            return false;
        }
        raw = counter[channel];
        return true;
    }
    bool digitalWrite(unsigned subdevice, unsigned channel, bool high) noexcept override
    {
        if (failDigitalWrite || subdevice != kDigitalOutputSubdevice || channel >= kChannels) {
            return false;
        }
        if (digital[channel] != high) {
            ++digitalToggles[channel];
        }
        digital[channel] = high;
        return true;
    }

    std::uint32_t dacMaxdata = 4095;
    std::uint32_t counterMaxdata =
        0xFFFFFFu; // a 24-bit counter, so that wrapping is cheap to reach
    hardware::VoltageRange range{-5.0, 5.0};
    std::array<std::uint32_t, kChannels> dac{};
    std::array<std::uint32_t, kChannels> counter{};
    std::array<bool, kChannels> digital{};
    std::array<int, kChannels> digitalToggles{};
    int analogWrites = 0;
    bool failOpen = false;
    bool failAnalogWrite = false;
    bool failCounterRead = false;
    bool failDigitalWrite = false;

private:
    void check(hardware::DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) const
    {
        const unsigned expected = kind == hardware::DaqSubdeviceKind::AnalogOutput
            ? kAnalogOutputSubdevice
            : kind == hardware::DaqSubdeviceKind::Counter ? kCounterSubdevice
                                                          : kDigitalOutputSubdevice;
        if (subdevice != expected) {
            throw hardware::RobotIoError(
                path_ + ": subdevice " + std::to_string(subdevice) + ": wrong kind");
        }
        if (channel >= kChannels) {
            throw hardware::RobotIoError(path_ + ": subdevice " + std::to_string(subdevice) +
                ": no channel " + std::to_string(channel));
        }
    }

    std::string path_ = "/dev/fake-daq";
    bool open_ = false;
};

} // namespace genu::test
