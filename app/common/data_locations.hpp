#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace genu::app {

// Where an installed Genu keeps one user's files, after the XDG Base Directory specification:
// the clinic data (SQLite) under the data directory, the logs under the state directory. The GUI
// and genu-cli resolve them the same way, so that both open the same database by default.
struct DataLocations {
    std::filesystem::path dataDirectory;  // $XDG_DATA_HOME/genu, else ~/.local/share/genu
    std::filesystem::path stateDirectory; // $XDG_STATE_HOME/genu, else ~/.local/state/genu

    std::filesystem::path databaseFile() const { return dataDirectory / "genu.sqlite"; }
    std::filesystem::path logDirectory() const { return stateDirectory; }
};

// The value of an environment variable, or nullptr when unset (std::getenv in the programs).
using EnvironmentLookup = std::function<const char*(const char*)>;

// The locations for the environment LOOKUP gives. Relative or empty XDG values are ignored, as the
// specification says; without HOME the passwd entry gives the home directory. Throws
// std::runtime_error when there is no home directory either.
DataLocations dataLocations(const EnvironmentLookup& lookup);
DataLocations dataLocations();

// Creates DIRECTORY and any missing parents. The directories it creates are owner-only (0700):
// they hold patient data and logs naming patients. Throws std::runtime_error naming the directory.
void createPrivateDirectory(const std::filesystem::path& directory);

// A file shipped in resources/ (RELATIVE, e.g. "hardware/upv-pci1720-pci1784.json"): the installed
// copy beside the running program (<prefix>/share/genu/RELATIVE for <prefix>/bin/genu-cli) when
// there is one, else "resources/RELATIVE", relative to the working directory of a source checkout.
std::filesystem::path shippedResource(const std::string& relative);

// The lab's DAQ wiring (PCI-1720 outputs, PCI-1784 counters) that `hw check` and a session on the
// real robot use unless told otherwise.
inline constexpr const char* kShippedDaqConfiguration = "hardware/upv-pci1720-pci1784.json";

} // namespace genu::app
