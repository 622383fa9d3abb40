#include "hardware/daq/comedi_device.hpp"

#include "hardware/robot_io.hpp"

#include <comedilib.h>

#include <utility>

namespace genu::hardware {

namespace {

std::string lastComediError() { return comedi_strerror(comedi_errno()); }

const char* kindName(DaqSubdeviceKind kind) noexcept
{
    switch (kind) {
    case DaqSubdeviceKind::AnalogOutput:
        return "an analog output";
    case DaqSubdeviceKind::Counter:
        return "a counter";
    case DaqSubdeviceKind::DigitalOutput:
        return "a digital output";
    }
    return "an unknown kind of";
}

bool hasKind(DaqSubdeviceKind kind, int type) noexcept
{
    switch (kind) {
    case DaqSubdeviceKind::AnalogOutput:
        return type == COMEDI_SUBD_AO;
    case DaqSubdeviceKind::Counter:
        return type == COMEDI_SUBD_COUNTER;
    case DaqSubdeviceKind::DigitalOutput:
        return type == COMEDI_SUBD_DO || type == COMEDI_SUBD_DIO;
    }
    return false;
}

} // namespace

ComediDevice::ComediDevice(std::string path) : path_(std::move(path)) { }

ComediDevice::~ComediDevice() { close(); }

void ComediDevice::open()
{
    if (device_ != nullptr) {
        return;
    }
    device_ = comedi_open(path_.c_str());
    if (device_ == nullptr) {
        throw RobotIoError(path_ + ": cannot open the DAQ device: " + lastComediError());
    }
}

void ComediDevice::close() noexcept
{
    if (device_ != nullptr) {
        comedi_close(device_);
        device_ = nullptr;
    }
}

void ComediDevice::checkChannel(DaqSubdeviceKind kind, unsigned subdevice, unsigned channel) const
{
    const std::string where = path_ + ": subdevice " + std::to_string(subdevice);
    if (device_ == nullptr) {
        throw RobotIoError(path_ + ": the DAQ device is not open");
    }
    const int subdevices = comedi_get_n_subdevices(device_);
    if (subdevices < 0 || subdevice >= static_cast<unsigned>(subdevices)) {
        throw RobotIoError(
            where + ": no such subdevice (the device has " + std::to_string(subdevices) + ")");
    }
    if (!hasKind(kind, comedi_get_subdevice_type(device_, subdevice))) {
        throw RobotIoError(where + ": not " + kindName(kind) + " subdevice");
    }
    const int channels = comedi_get_n_channels(device_, subdevice);
    if (channels < 0 || channel >= static_cast<unsigned>(channels)) {
        throw RobotIoError(where + ": no channel " + std::to_string(channel) +
            " (the subdevice has " + std::to_string(channels) + ")");
    }
}

std::uint32_t ComediDevice::maxdata(DaqSubdeviceKind kind, unsigned subdevice, unsigned channel)
{
    checkChannel(kind, subdevice, channel);
    const lsampl_t value = comedi_get_maxdata(device_, subdevice, channel);
    if (value == 0) {
        throw RobotIoError(path_ + ": subdevice " + std::to_string(subdevice) + " channel " +
            std::to_string(channel) + ": no maxdata: " + lastComediError());
    }
    return value;
}

VoltageRange ComediDevice::analogOutputRange(unsigned subdevice, unsigned channel, unsigned range)
{
    checkChannel(DaqSubdeviceKind::AnalogOutput, subdevice, channel);
    const comedi_range* span = comedi_get_range(device_, subdevice, channel, range);
    const std::string where = path_ + ": subdevice " + std::to_string(subdevice) + " channel " +
        std::to_string(channel) + " range " + std::to_string(range);
    if (span == nullptr) {
        throw RobotIoError(where + ": no such range: " + lastComediError());
    }
    if (span->unit != UNIT_volt) {
        throw RobotIoError(where + ": not a voltage range");
    }
    return {span->min, span->max};
}

void ComediDevice::configureDigitalOutput(unsigned subdevice, unsigned channel)
{
    checkChannel(DaqSubdeviceKind::DigitalOutput, subdevice, channel);
    if (comedi_get_subdevice_type(device_, subdevice) == COMEDI_SUBD_DIO &&
        comedi_dio_config(device_, subdevice, channel, COMEDI_OUTPUT) < 0) {
        throw RobotIoError(path_ + ": subdevice " + std::to_string(subdevice) + " channel " +
            std::to_string(channel) + ": cannot make it an output: " + lastComediError());
    }
}

bool ComediDevice::analogWrite(
    unsigned subdevice, unsigned channel, unsigned range, std::uint32_t raw) noexcept
{
    return device_ != nullptr &&
        comedi_data_write(device_, subdevice, channel, range, AREF_GROUND, raw) >= 0;
}

bool ComediDevice::counterRead(unsigned subdevice, unsigned channel, std::uint32_t& raw) noexcept
{
    lsampl_t value = 0;
    if (device_ == nullptr ||
        comedi_data_read(device_, subdevice, channel, 0, AREF_GROUND, &value) < 0) {
        return false;
    }
    raw = value;
    return true;
}

bool ComediDevice::digitalWrite(unsigned subdevice, unsigned channel, bool high) noexcept
{
    return device_ != nullptr && comedi_dio_write(device_, subdevice, channel, high ? 1u : 0u) >= 0;
}

} // namespace genu::hardware
