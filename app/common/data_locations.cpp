#include "app/common/data_locations.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <pwd.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace genu::app {

namespace {

constexpr const char* kDirectoryName = "genu";

std::filesystem::path homeDirectory(const EnvironmentLookup& lookup)
{
    if (const char* home = lookup("HOME"); home != nullptr && home[0] == '/') {
        return home;
    }
    // Services and sudo may run without HOME; the account still has one.
    if (const passwd* entry = ::getpwuid(::getuid());
        entry != nullptr && entry->pw_dir != nullptr && entry->pw_dir[0] == '/') {
        return entry->pw_dir;
    }
    throw std::runtime_error("no home directory: HOME is not set and the account has none");
}

std::filesystem::path baseDirectory(
    const EnvironmentLookup& lookup, const char* variable, const char* fallbackUnderHome)
{
    // The specification: "If an implementation encounters a relative path in any of these
    // variables it should consider the path invalid and ignore it."
    if (const char* value = lookup(variable); value != nullptr && value[0] == '/') {
        return value;
    }
    return homeDirectory(lookup) / fallbackUnderHome;
}

} // namespace

DataLocations dataLocations(const EnvironmentLookup& lookup)
{
    DataLocations locations;
    locations.dataDirectory =
        baseDirectory(lookup, "XDG_DATA_HOME", ".local/share") / kDirectoryName;
    locations.stateDirectory =
        baseDirectory(lookup, "XDG_STATE_HOME", ".local/state") / kDirectoryName;
    return locations;
}

DataLocations dataLocations()
{
    return dataLocations([](const char* name) -> const char* { return std::getenv(name); });
}

void createPrivateDirectory(const std::filesystem::path& directory)
{
    // Parents first, each created owner-only; existing ones keep their permissions.
    std::vector<std::filesystem::path> missing;
    for (std::filesystem::path p = directory; !p.empty() && !std::filesystem::exists(p);
         p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) {
            break;
        }
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (::mkdir(it->c_str(), S_IRWXU) != 0 && errno != EEXIST) {
            throw std::runtime_error(
                "cannot create the directory " + it->string() + ": " + std::strerror(errno));
        }
    }
    if (!std::filesystem::is_directory(directory)) {
        throw std::runtime_error("cannot create the directory " + directory.string() +
            ": a file of that name is in the way");
    }
}

std::filesystem::path shippedResource(const std::string& relative)
{
    std::error_code error;
    const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        const std::filesystem::path installed =
            program.parent_path().parent_path() / "share" / kDirectoryName / relative;
        if (std::filesystem::exists(installed, error)) {
            return installed;
        }
    }
    return std::filesystem::path("resources") / relative;
}

} // namespace genu::app
