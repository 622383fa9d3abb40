// genu-cli: the headless interface of Genu (design/cli.md).
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/common/program_log.hpp"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

void printUsage(std::ostream& out, const std::vector<genu::cli::Command>& commands)
{
    out << "usage: genu-cli <command> [options]   (genu-cli <command> --help for its "
           "options)\n\ncommands:\n";
    for (const auto& c : commands) {
        std::string name = "  " + c.spec.name;
        name.resize(24, ' ');
        out << name << c.spec.synopsis << "\n";
    }
}

} // namespace

int main(int argc, char** argv)
{
    using namespace genu::cli;
    // Log lines go to stderr and to $XDG_STATE_HOME/genu/genu-cli.log (rotated).
    genu::app::installProgramLog("genu-cli");
    const std::vector<std::string> args(argv + 1, argv + argc);
    const std::vector<Command> commands = allCommands();
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        printUsage(args.empty() ? std::cerr : std::cout, commands);
        return args.empty() ? static_cast<int>(ExitCode::BadInput) : 0;
    }
    // A command is one word ("model") or two ("db init"); the longest match wins.
    const Command* chosen = nullptr;
    std::size_t words = 0;
    for (const auto& c : commands) {
        const std::string one = args[0];
        const std::string two = args.size() > 1 ? args[0] + " " + args[1] : std::string();
        if (c.spec.name == two) {
            chosen = &c;
            words = 2;
            break;
        }
        if (c.spec.name == one && words < 1) {
            chosen = &c;
            words = 1;
        }
    }
    if (chosen == nullptr) {
        std::cerr << "genu-cli: unknown command '" << args[0] << "' (genu-cli --help lists them)\n";
        return static_cast<int>(ExitCode::BadInput);
    }
    try {
        const Arguments parsed(chosen->spec,
            std::vector<std::string>(args.begin() + static_cast<long>(words), args.end()));
        if (parsed.helpRequested()) {
            std::cout << Arguments::helpText(chosen->spec);
            return 0;
        }
        return chosen->run(parsed);
    } catch (const CliError& e) {
        std::cerr << "genu-cli " << chosen->spec.name << ": " << e.what() << "\n";
        return static_cast<int>(e.code());
    } catch (const std::exception& e) {
        std::cerr << "genu-cli " << chosen->spec.name << ": " << e.what() << "\n";
        return static_cast<int>(ExitCode::Failure);
    }
}
