#pragma once

#include <fstream>
#include <string>

namespace genu::cli {

// Writes to PATH.partial and renames it to PATH on commit(); a command that fails (or throws)
// before commit() leaves no partial output file behind.
class OutputFile {
public:
    explicit OutputFile(std::string path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream() { return out_; }
    void commit();

private:
    std::string path_;
    std::string partial_;
    std::ofstream out_;
    bool committed_ = false;
};

} // namespace genu::cli
