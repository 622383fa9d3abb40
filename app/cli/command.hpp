#pragma once

#include "app/cli/arguments.hpp"

#include <functional>
#include <vector>

namespace genu::cli {

// One genu-cli command: its options and what it does. run() returns the exit code or throws CliError.
struct Command {
    CommandSpec spec;
    std::function<int(const Arguments&)> run;
};

// Every command, in the order `genu-cli --help` lists them. Each is defined in app/cli/<name>_command.cpp.
Command demoCommand();
Command modelCommand();
Command kinematicsCommand();
Command identifyCommand();

inline std::vector<Command> allCommands()
{
    return {
        demoCommand(),
        modelCommand(),
        kinematicsCommand(),
        identifyCommand(),
    };
}

} // namespace genu::cli
