#include "app/cli/arguments.hpp"

#include "app/cli/cli_error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace genu::cli {

std::optional<double> parseFiniteDouble(const std::string& text)
{
    if (text.empty()) {
        return std::nullopt;
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

Arguments::Arguments(const CommandSpec& spec, const std::vector<std::string>& args) : spec_(spec)
{
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--help" || arg == "-h") {
            help_ = true;
            continue;
        }
        if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
            throw badInput("unexpected argument '" + arg + "' for '" + spec_.name +
                "' (options start with --; see --help)");
        }
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        const OptionSpec* option = find(name);
        if (option == nullptr) {
            throw badInput("unknown option --" + name + " for '" + spec_.name + "' (see genu-cli " +
                spec_.name + " --help)");
        }
        if (has(name) && !option->repeatable) {
            throw badInput("option --" + name + " given twice");
        }
        std::string value;
        if (option->valueName.empty()) {
            if (inlineValue) {
                throw badInput("option --" + name + " takes no value");
            }
        } else if (inlineValue) {
            value = *inlineValue;
        } else {
            if (i + 1 >= args.size()) {
                throw badInput("option --" + name + " needs a value (" + option->valueName + ")");
            }
            value = args[++i];
        }
        values_.emplace_back(name, value);
    }
}

const OptionSpec* Arguments::find(const std::string& name) const
{
    for (const OptionSpec& o : spec_.options) {
        if (o.name == name) {
            return &o;
        }
    }
    return nullptr;
}

bool Arguments::has(const std::string& name) const
{
    for (const auto& [n, v] : values_) {
        if (n == name) {
            return true;
        }
    }
    return false;
}

std::optional<std::string> Arguments::value(const std::string& name) const
{
    for (const auto& [n, v] : values_) {
        if (n == name) {
            return v;
        }
    }
    return std::nullopt;
}

std::vector<std::string> Arguments::values(const std::string& name) const
{
    std::vector<std::string> out;
    for (const auto& [n, v] : values_) {
        if (n == name) {
            out.push_back(v);
        }
    }
    return out;
}

std::string Arguments::required(const std::string& name) const
{
    if (auto v = value(name)) {
        return *v;
    }
    throw badInput("missing option --" + name + " for '" + spec_.name + "'");
}

std::string Arguments::valueOr(const std::string& name, const std::string& fallback) const
{
    return value(name).value_or(fallback);
}

std::optional<double> Arguments::number(const std::string& name) const
{
    const auto text = value(name);
    if (!text) {
        return std::nullopt;
    }
    const auto v = parseFiniteDouble(*text);
    if (!v) {
        throw badInput("option --" + name + ": '" + *text + "' is not a finite number");
    }
    return v;
}

double Arguments::number(const std::string& name, double fallback) const
{
    return number(name).value_or(fallback);
}

long Arguments::integer(const std::string& name, long fallback) const
{
    const auto text = value(name);
    if (!text) {
        return fallback;
    }
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text->c_str(), &end, 10);
    if (text->empty() || end != text->c_str() + text->size() || errno == ERANGE) {
        throw badInput("option --" + name + ": '" + *text + "' is not a whole number");
    }
    return v;
}

std::optional<std::vector<double>> Arguments::numbers(const std::string& name, int count) const
{
    const auto text = value(name);
    if (!text) {
        return std::nullopt;
    }
    std::vector<double> out;
    std::stringstream stream(*text);
    std::string item;
    while (std::getline(stream, item, ',')) {
        const auto v = parseFiniteDouble(item);
        if (!v) {
            throw badInput("option --" + name + ": item " + std::to_string(out.size() + 1) + " ('" +
                item + "') is not a finite number");
        }
        out.push_back(*v);
    }
    if (!text->empty() && text->back() == ',') {
        throw badInput("option --" + name + ": trailing comma");
    }
    if ((count >= 0 && out.size() != static_cast<std::size_t>(count)) || out.empty()) {
        throw badInput("option --" + name + ": expected " +
            (count >= 0 ? std::to_string(count) : std::string("at least 1")) +
            " comma-separated numbers, got " + std::to_string(out.size()));
    }
    return out;
}

std::string Arguments::choice(const std::string& name, const std::vector<std::string>& allowed,
    const std::string& fallback) const
{
    const std::string v = valueOr(name, fallback);
    for (const std::string& a : allowed) {
        if (a == v) {
            return v;
        }
    }
    std::string list;
    for (const std::string& a : allowed) {
        list += (list.empty() ? "" : "|") + a;
    }
    throw badInput("option --" + name + ": '" + v + "' is not one of " + list);
}

std::string Arguments::helpText(const CommandSpec& spec)
{
    std::string out =
        "usage: genu-cli " + spec.name + " [options]\n" + spec.synopsis + "\n\noptions:\n";
    for (const OptionSpec& o : spec.options) {
        std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
        if (left.size() < 30) {
            left.resize(30, ' ');
        } else {
            left += "  ";
        }
        out += left + o.help + "\n";
    }
    out += "  --help                      this text\n";
    return out;
}

} // namespace genu::cli
