#include "app/cli/fault_option.hpp"

#include "app/cli/cli_error.hpp"

#include <stdexcept>

namespace genu::cli {

OptionSpec faultOptionSpec()
{
    return {"fault", "KIND@S",
        "inject a fault at S seconds (repeatable): encoder-freeze, encoder-freeze-unreported, "
        "encoder-jump, "
        "drive-fault, command-loss, knock, stall-MS, db-unwritable (session run)",
        true};
}

std::vector<hardware::InjectedFault> faultOptions(const Arguments& arguments)
{
    std::vector<hardware::InjectedFault> faults;
    for (const std::string& text : arguments.values("fault")) {
        try {
            faults.push_back(hardware::parseInjectedFault(text));
        } catch (const std::invalid_argument& e) {
            throw badInput(std::string("option --fault: ") + e.what());
        }
    }
    return faults;
}

} // namespace genu::cli
