#pragma once

#include "app/cli/arguments.hpp"

#include <functional>
#include <vector>

namespace genu::cli {

// One genu-cli command: its options and what it does. run() returns the exit code or throws
// CliError.
struct Command {
    CommandSpec spec;
    std::function<int(const Arguments&)> run;
};

// Every command, in the order `genu-cli --help` lists them. Each is defined in
// app/cli/<name>_command.cpp.
Command demoCommand();
Command modelCommand();
Command kinematicsCommand();
Command identifyCommand();
Command estimatorReplayCommand();
Command experimentCommand();
Command faultCampaignCommand();
Command dbInitCommand();        // clinic data: app/cli/db_command.cpp
Command dbCheckCommand();       // clinic data: app/cli/db_command.cpp
Command dbMigrateCommand();     // clinic data: app/cli/db_command.cpp
Command userAddCommand();       // clinic data: app/cli/db_command.cpp
Command patientAddCommand();    // clinic data: app/cli/patient_command.cpp
Command patientListCommand();   // clinic data: app/cli/patient_command.cpp
Command protocolListCommand();  // clinic data: app/cli/protocol_command.cpp
Command sessionListCommand();   // clinic data: app/cli/session_command.cpp
Command sessionShowCommand();   // clinic data: app/cli/session_command.cpp
Command sessionExportCommand(); // clinic data: app/cli/session_command.cpp
Command sessionRunCommand();    // clinic data: app/cli/session_run_command.cpp
Command hwCheckCommand();       // the DAQ backend: app/cli/hw_check_command.cpp

inline std::vector<Command> allCommands()
{
    return {
        demoCommand(),
        modelCommand(),
        kinematicsCommand(),
        identifyCommand(),
        estimatorReplayCommand(),
        experimentCommand(),
        faultCampaignCommand(),
        dbInitCommand(),
        dbCheckCommand(),
        dbMigrateCommand(),
        userAddCommand(),
        patientAddCommand(),
        patientListCommand(),
        protocolListCommand(),
        sessionListCommand(),
        sessionShowCommand(),
        sessionExportCommand(),
        sessionRunCommand(),
        hwCheckCommand(),
    };
}

} // namespace genu::cli
