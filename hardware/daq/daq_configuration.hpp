#pragma once

// Where each signal of the robot is wired on the DAQ cards, and the per-channel signs and offsets
// (resources/hardware/upv-pci1720-pci1784.json). The drive scaling itself (N/V, m/count, the
// saturation voltage) comes from the robot description's "drives", not from here.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace genu::hardware {

// One comedi subdevice on one device file.
struct DaqSubdeviceAddress {
    std::string device; // e.g. /dev/comedi0
    unsigned subdevice = 0;
};

// The wiring of one actuator (q13, q23, q33, q42 in this order).
struct DaqActuatorChannels {
    unsigned analogOutputChannel = 0; // the drive's current command
    unsigned counterChannel = 0;      // the motor encoder
    double forceSign = 1.0;           // +1 or -1: volts = forceSign * tau / (N/V)
    double encoderSign = 1.0;         // +1 or -1: q = homeOffset + encoderSign * count * (m/count)
    double homeOffsetMetres = 0.0;    // q_ind when the counter reads 0 (m)
};

struct DaqConfiguration {
    DaqSubdeviceAddress analogOutput;
    unsigned analogOutputRange = 0; // comedi range number of the analog outputs
    DaqSubdeviceAddress counter;
    DaqSubdeviceAddress digitalOutput;
    std::array<DaqActuatorChannels, 4> actuators{};
    std::vector<unsigned> brakeChannels; // digital outputs of the brakes
    bool brakeReleaseLevel = true;       // the level that releases a brake (the other engages it)
    unsigned heartbeatChannel = 0;       // digital output the external watchdog monitors
};

// Reads a "genu-daq-configuration" document. Throws RobotIoError with one line:
// "NAME: <key path>: <problem>", or "NAME:LINE:COLUMN: <problem>" when the text is not valid JSON.
DaqConfiguration parseDaqConfiguration(std::string_view text, const std::string& name);
// The same for a file; NAME is the path.
DaqConfiguration readDaqConfiguration(const std::string& path);

} // namespace genu::hardware
