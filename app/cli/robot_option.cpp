#include "app/cli/robot_option.hpp"

#include "app/cli/cli_error.hpp"
#include "core/model/robot_description_loader.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace genu::cli {

OptionSpec robotOptionSpec()
{
    return {"robot", "FILE",
        "robot description (JSON, format genu-robot-description); default: the built-in CF1"};
}

model::RobotDescription loadRobotFile(const std::string& path)
{
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) {
        throw badInput(path + ": is a directory, not a robot description");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw badInput(path + ": cannot open the robot description");
    }
    std::string text;
    try {
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::ios_base::failure&) {
        throw badInput(path + ": cannot read the robot description");
    }
    if (in.bad()) {
        throw badInput(path + ": cannot read the robot description");
    }
    try {
        return model::parseRobotDescription(text);
    } catch (const model::DescriptionError& e) {
        if (e.line() > 0) {
            const std::string where =
                e.keyPath().empty() ? std::string() : " (at " + e.keyPath() + ")";
            throw badInput(path + ":" + std::to_string(e.line()) + ":" +
                std::to_string(e.column()) + ": " + e.problem() + where);
        }
        throw badInput(path + ": " + e.what());
    }
}

model::RobotDescription loadRobotOption(const Arguments& arguments)
{
    if (const std::optional<std::string> path = arguments.value("robot")) {
        return loadRobotFile(*path);
    }
    return model::defaultRobotDescription();
}

} // namespace genu::cli
