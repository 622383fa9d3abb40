#pragma once

#include "app/cli/arguments.hpp"
#include "core/model/robot_description.hpp"

#include <string>

namespace genu::cli {

// The `--robot FILE` option of design/cli.md; add it to a command's CommandSpec::options.
OptionSpec robotOptionSpec();

// The robot description a command runs with: the file of --robot, or the built-in CF1 description
// when the option is absent. A file that cannot be read or is not a valid description throws
// badInput (exit 2) with one line: "FILE: <key path>: <problem>", or "FILE:LINE:COLUMN: <problem>"
// when the file is not valid JSON.
model::RobotDescription loadRobotOption(const Arguments& arguments);

// The same for a file path (no default): what loadRobotOption() does with --robot FILE.
model::RobotDescription loadRobotFile(const std::string& path);

} // namespace genu::cli
