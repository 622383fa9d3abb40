#pragma once

// The real robot's backend with the comedilib devices it talks through: one ComediDevice per device
// file (the counters and the digital outputs may share a card), owned here so that they outlive
// the DaqRobot. What `genu-cli hw check` and a session on the robot open.

#include "hardware/daq/comedi_device.hpp"
#include "hardware/daq/daq_robot.hpp"

#include <memory>
#include <string>
#include <vector>

namespace genu::hardware {

class DaqRig {
public:
    // Nothing is opened yet: DaqRobot::configure() opens the devices and checks every channel.
    DaqRig(const DaqConfiguration& configuration, const std::array<model::Drive, 4>& drives);

    DaqRobot& robot() noexcept { return *robot_; }

private:
    ComediDevice& device(const std::string& path);

    std::vector<std::unique_ptr<ComediDevice>> devices_;
    std::unique_ptr<DaqRobot> robot_;
};

} // namespace genu::hardware
