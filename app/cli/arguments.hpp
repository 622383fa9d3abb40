#pragma once

#include <optional>
#include <string>
#include <vector>

namespace genu::cli {

// One option a command accepts. Options take `--name value` or `--name=value`; flags take neither.
struct OptionSpec {
    std::string name;      // without the leading dashes
    std::string valueName; // empty for a flag, else what the value is (shown in --help)
    std::string help;
    bool repeatable = false; // may be given several times (values() has them all)
};

struct CommandSpec {
    std::string name;     // e.g. "model" or "hw check"
    std::string synopsis; // one line
    std::vector<OptionSpec> options;
};

// Parsed options of one command; every getter names the option in its error (exit 2).
class Arguments {
public:
    Arguments(const CommandSpec& spec, const std::vector<std::string>& args);

    bool helpRequested() const noexcept { return help_; }
    bool has(const std::string& name) const;
    bool flag(const std::string& name) const { return has(name); }
    std::optional<std::string> value(const std::string& name) const;
    // Every value of a repeatable option, in the order given.
    std::vector<std::string> values(const std::string& name) const;
    std::string required(const std::string& name) const;
    std::string valueOr(const std::string& name, const std::string& fallback) const;
    double number(const std::string& name, double fallback) const;
    std::optional<double> number(const std::string& name) const;
    long integer(const std::string& name, long fallback) const;
    // A comma-separated list of finite numbers; count < 0 accepts any length >= 1.
    std::optional<std::vector<double>> numbers(const std::string& name, int count) const;
    // One of the listed words.
    std::string choice(const std::string& name, const std::vector<std::string>& allowed,
        const std::string& fallback) const;

    // The help text of the command (usage line and options).
    static std::string helpText(const CommandSpec& spec);

private:
    const OptionSpec* find(const std::string& name) const;

    const CommandSpec& spec_;
    std::vector<std::pair<std::string, std::string>> values_;
    bool help_ = false;
};

// Parses a finite double from the whole of text; nullopt when it is not one.
std::optional<double> parseFiniteDouble(const std::string& text);

} // namespace genu::cli
