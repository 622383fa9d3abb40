#pragma once

// The data-acquisition card as the DAQ backend sees it: a few comedilib-like operations on
// (subdevice, channel) addresses, raw device units only. ComediDevice talks to a real card; the
// tests inject a scripted device so that mapping, scaling and the lifecycle run without one.

#include <cstdint>
#include <string>

namespace genu::hardware {

// What a subdevice must be for the role the backend gives it.
enum class DaqSubdeviceKind : std::uint8_t {
    AnalogOutput,  // the drive command (PCI-1720: 12-bit, +/-5 V)
    Counter,       // an encoder counter (PCI-1784)
    DigitalOutput, // brakes and the heartbeat
};

// The voltage span of an analog output range: raw 0 is minVolts, raw maxdata is maxVolts.
struct VoltageRange {
    double minVolts = 0.0;
    double maxVolts = 0.0;
};

class DaqDevice {
public:
    virtual ~DaqDevice() = default;

    // The device file (for example /dev/comedi0); names the device in every error.
    virtual const std::string& path() const noexcept = 0;

    // Opens the device; opening an open device does nothing. Throws RobotIoError naming the path.
    virtual void open() = 0;
    // Safe to call when closed.
    virtual void close() noexcept = 0;
    virtual bool isOpen() const noexcept = 0;

    // The largest raw value of a channel, after checking that the subdevice exists, is of the given
    // kind and has the channel. Throws RobotIoError naming path, subdevice and channel.
    virtual std::uint32_t maxdata(DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) = 0;
    // The voltage span of range number `range` of an analog output channel. Throws RobotIoError.
    virtual VoltageRange analogOutputRange(
        unsigned subdevice, unsigned channel, unsigned range) = 0;
    // Makes a digital channel an output (a no-op on output-only subdevices). Throws RobotIoError.
    virtual void configureDigitalOutput(unsigned subdevice, unsigned channel) = 0;

    // Each returns false when the device or its driver failed.
    // Thread: real-time (no alloc, no lock, no throw).
    virtual bool analogWrite(
        unsigned subdevice, unsigned channel, unsigned range, std::uint32_t raw) noexcept = 0;
    // Thread: real-time (no alloc, no lock, no throw).
    virtual bool counterRead(unsigned subdevice, unsigned channel, std::uint32_t& raw) noexcept = 0;
    // Thread: real-time (no alloc, no lock, no throw).
    virtual bool digitalWrite(unsigned subdevice, unsigned channel, bool high) noexcept = 0;
};

} // namespace genu::hardware
