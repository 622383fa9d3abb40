#include "hardware/daq/daq_rig.hpp"

#include <algorithm>

namespace genu::hardware {

DaqRig::DaqRig(const DaqConfiguration& configuration, const std::array<model::Drive, 4>& drives)
{
    ComediDevice& analogOutput = device(configuration.analogOutput.device);
    ComediDevice& counter = device(configuration.counter.device);
    ComediDevice& digitalOutput = device(configuration.digitalOutput.device);
    robot_ =
        std::make_unique<DaqRobot>(configuration, drives, analogOutput, counter, digitalOutput);
}

ComediDevice& DaqRig::device(const std::string& path)
{
    const auto found = std::find_if(
        devices_.begin(), devices_.end(), [&](const auto& d) { return d->path() == path; });
    if (found != devices_.end()) {
        return **found;
    }
    devices_.push_back(std::make_unique<ComediDevice>(path));
    return *devices_.back();
}

} // namespace genu::hardware
