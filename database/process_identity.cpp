#include "database/process_identity.hpp"

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace genu::database {

namespace {

std::string bootId()
{
    std::ifstream in("/proc/sys/kernel/random/boot_id");
    std::string id;
    std::getline(in, id);
    return id;
}

// Field 3 (state) and field 22 (start time in clock ticks since boot) of /proc/PID/stat.
bool readStat(long pid, char& state, std::string& startTicks)
{
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(in, line)) {
        return false;
    }
    // The command name (field 2) may contain spaces and parentheses: fields restart after the last
    // ')'.
    const auto close = line.rfind(')');
    if (close == std::string::npos) {
        return false;
    }
    std::istringstream fields(line.substr(close + 1));
    std::string value;
    int index = 2;
    while (fields >> value) {
        ++index;
        if (index == 3) {
            state = value.empty() ? '?' : value[0];
        }
        if (index == 22) {
            startTicks = value;
            return true;
        }
    }
    return false;
}

} // namespace

ProcessIdentity ProcessIdentity::current()
{
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    const long pid = static_cast<long>(::getpid());
    char state = '?';
    std::string start;
    readStat(pid, state, start);
    return {host, bootId() + ":" + std::to_string(pid) + ":" + start};
}

bool processAlive(const std::string& process)
{
    const auto first = process.find(':');
    const auto second = process.find(':', first == std::string::npos ? first : first + 1);
    if (first == std::string::npos || second == std::string::npos) {
        return false;
    }
    if (process.substr(0, first) != bootId()) {
        return false;
    }
    const long pid = std::atol(process.substr(first + 1, second - first - 1).c_str());
    char state = '?';
    std::string start;
    if (pid <= 0 || !readStat(pid, state, start)) {
        return false;
    }
    return start == process.substr(second + 1) && state != 'Z' && state != 'X';
}

} // namespace genu::database
