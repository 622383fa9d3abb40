#pragma once

#include <string>

namespace genu::test {

// A temporary directory, removed with everything in it when destroyed.
class TemporaryDirectory {
public:
    explicit TemporaryDirectory(const std::string& prefix = "genu-test-");
    ~TemporaryDirectory();
    TemporaryDirectory(const TemporaryDirectory&) = delete;
    TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
    const std::string& path() const noexcept { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
    std::string path_;
};

} // namespace genu::test
