#pragma once

#include <stdexcept>
#include <string>

namespace genu::cli {

// Exit codes of design/cli.md.
enum class ExitCode : int { Ok = 0, Failure = 1, BadInput = 2, ComputationFailed = 3 };

// Thrown by a command; main() prints the message as one line on stderr and exits with the code.
class CliError : public std::runtime_error {
public:
    CliError(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code)
    {
    }
    ExitCode code() const noexcept { return code_; }

private:
    ExitCode code_;
};

// Bad input (exit 2): an option, a file, a line and column.
inline CliError badInput(const std::string& message)
{
    return CliError(ExitCode::BadInput, message);
}

} // namespace genu::cli
