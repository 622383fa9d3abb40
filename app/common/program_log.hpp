#pragma once

#include "app/common/data_locations.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace genu::app {

// Sizes of the rotating log: at most kLogFiles files of kLogFileBytes each (the oldest dropped).
inline constexpr std::size_t kLogFileBytes = 1024 * 1024;
inline constexpr std::size_t kLogFiles = 5;

// Makes spdlog's default logger write to standard error (spdlog's own default is standard output,
// which cli.md keeps for JSON) and to the rotating file PROGRAM.log in LOCATIONS' log directory,
// flushed at every info line so that a crash loses nothing. Returns the log file; when the
// directory cannot be made or the file opened, the result is empty and only standard error gets the
// log: a log must never stop a session.
std::filesystem::path installProgramLog(const std::string& program, const DataLocations& locations);
// The same in the user's log directory (dataLocations()); standard error alone without a home.
std::filesystem::path installProgramLog(const std::string& program);

} // namespace genu::app
