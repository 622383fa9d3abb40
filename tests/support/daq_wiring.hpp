#pragma once

// The lab's DAQ wiring (resources/hardware/upv-pci1720-pci1784.json) with device files no machine
// has: what a workstation without the card, or with its driver not loaded, meets. For the tests of
// the sessions that are asked to run on the real robot.

#include "tests/support/text_file.hpp"

#include <string>

namespace genu::test {

inline constexpr const char* kMissingDaqDevice = "/dev/genu-test-no-card";

// Writes it to path and returns path. sourceDir: the repository (the test target's
// GENU_SOURCE_DIR).
inline std::string writeDaqWiringWithoutACard(const std::string& sourceDir, const std::string& path)
{
    std::string wiring = readTextFile(sourceDir + "/resources/hardware/upv-pci1720-pci1784.json");
    for (const std::string device : {"/dev/comedi0", "/dev/comedi1"}) {
        for (auto at = wiring.find(device); at != std::string::npos; at = wiring.find(device)) {
            wiring.replace(at, device.size(), kMissingDaqDevice);
        }
    }
    return writeTextFile(path, wiring);
}

} // namespace genu::test
