#pragma once

// The repeatable `--fault KIND@SECONDS` of `experiment` and `session run` (design/cli.md):
// hardware/fault_injection.hpp says what each kind does.

#include "app/cli/arguments.hpp"
#include "hardware/fault_injection.hpp"

#include <vector>

namespace genu::cli {

OptionSpec faultOptionSpec();

// Every --fault given; bad input names the option and what is wrong with it (exit 2).
std::vector<hardware::InjectedFault> faultOptions(const Arguments& arguments);

} // namespace genu::cli
