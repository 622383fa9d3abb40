#pragma once

#include <string>
#include <vector>

namespace genu::test {

struct ProcessResult {
    int exitCode = -1; // -1 when the process could not run or died of a signal
    std::string output; // stdout and stderr together
};

// Runs ARGV (argv[0] searched in PATH) to completion, capturing its output.
ProcessResult runProcess(const std::vector<std::string>& argv);

// A temporary directory, removed with everything in it when destroyed.
class TemporaryDirectory {
public:
    explicit TemporaryDirectory(const std::string& prefix = "genu-db-test-");
    ~TemporaryDirectory();
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::string& path() const noexcept { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

} // namespace genu::test
