#pragma once

#include <string>

namespace genu::database {

// Identifies the process recording a session, so that the next open of the database can tell a
// session whose process died (left 'running') from one still being recorded: host name, and on
// that host the boot, the pid and the pid's start time (a reused pid has another start time).
struct ProcessIdentity {
    std::string host;
    std::string process; // "boot-id:pid:start-ticks"

    static ProcessIdentity current();
};

// On this host: false when PROCESS names a process that no longer runs (other boot, no such pid,
// another process under that pid, or a zombie). Meaningless for another host's identity.
bool processAlive(const std::string& process);

} // namespace genu::database
