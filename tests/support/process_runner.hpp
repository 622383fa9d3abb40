#pragma once

#include <string>
#include <utility>
#include <vector>

namespace genu::test {

// What a child process did: its exit code (128 + signal number when a signal ended it), and all it
// wrote to stdout and stderr.
struct ProcessResult {
    int exitCode = -1;
    bool timedOut = false; // killed after ProcessOptions::timeoutSeconds
    std::string out;
    std::string err;
};

struct ProcessOptions {
    std::string standardInput; // written to the child's stdin, then closed
    std::vector<std::pair<std::string, std::string>> environment; // set (overriding) in the child
    std::string workingDirectory;                                 // empty: the caller's
    double timeoutSeconds = 120.0;
};

// Runs program with args (fork/exec, no shell: arguments reach the program verbatim) and waits.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
    const ProcessOptions& options = {});

#ifdef GENU_CLI_PATH
// Runs the genu-cli built with this tree (the GENU_CLI_PATH macro of the test suites).
inline ProcessResult runCli(
    const std::vector<std::string>& args, const ProcessOptions& options = {})
{
    return runProcess(GENU_CLI_PATH, args, options);
}
#endif

} // namespace genu::test
