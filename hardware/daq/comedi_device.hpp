#pragma once

// A DaqDevice over comedilib (Debian's libcomedi-dev): one /dev/comediN file. The synchronous
// instructions (comedi_data_write, comedi_data_read, comedi_dio_write) neither allocate nor log, so
// the real-time path only sees their return codes; errors at open and configure become exceptions
// that carry comedi_strerror().

#include "hardware/daq/daq_device.hpp"

#include <string>

// comedilib's opaque device handle, declared here so that users of this header need no comedilib.h.
struct comedi_t_struct;

namespace genu::hardware {

class ComediDevice final : public DaqDevice {
public:
    explicit ComediDevice(std::string path);
    ~ComediDevice() override;
    ComediDevice(const ComediDevice&) = delete;
    ComediDevice& operator=(const ComediDevice&) = delete;

    const std::string& path() const noexcept override { return path_; }
    void open() override;
    void close() noexcept override;
    bool isOpen() const noexcept override { return device_ != nullptr; }

    std::uint32_t maxdata(DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) override;
    VoltageRange analogOutputRange(unsigned subdevice, unsigned channel, unsigned range) override;
    void configureDigitalOutput(unsigned subdevice, unsigned channel) override;

    // Thread: real-time (no alloc, no lock, no throw).
    bool analogWrite(
        unsigned subdevice, unsigned channel, unsigned range, std::uint32_t raw) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    bool counterRead(unsigned subdevice, unsigned channel, std::uint32_t& raw) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    bool digitalWrite(unsigned subdevice, unsigned channel, bool high) noexcept override;

private:
    // Throws RobotIoError unless the device is open and subdevice has the kind and the channel.
    void checkChannel(DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) const;

    std::string path_;
    comedi_t_struct* device_ = nullptr;
};

} // namespace genu::hardware
