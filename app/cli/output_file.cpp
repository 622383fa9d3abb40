#include "app/cli/output_file.hpp"

#include "app/cli/cli_error.hpp"

#include <cstdio>

namespace genu::cli {

OutputFile::OutputFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial")
{
    out_.open(partial_, std::ios::out | std::ios::trunc);
    if (!out_) {
        throw badInput(path_ + ": cannot write the output file");
    }
    out_.precision(17);
}

OutputFile::~OutputFile()
{
    if (!committed_) {
        out_.close();
        std::remove(partial_.c_str());
    }
}

void OutputFile::commit()
{
    out_.close();
    if (!out_ || std::rename(partial_.c_str(), path_.c_str()) != 0) {
        std::remove(partial_.c_str());
        throw CliError(ExitCode::Failure, path_ + ": could not write the output file");
    }
    committed_ = true;
}

} // namespace genu::cli
