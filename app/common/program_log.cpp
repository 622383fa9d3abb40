#include "app/common/program_log.hpp"

#include <spdlog/sinks/rotating_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>
#include <memory>
#include <optional>
#include <vector>

namespace genu::app {

namespace {

std::filesystem::path install(
    const std::string& program, const std::optional<DataLocations>& locations)
{
    std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
    std::filesystem::path file;
    if (locations) {
        try {
            createPrivateDirectory(locations->logDirectory());
            const std::filesystem::path path = locations->logDirectory() / (program + ".log");
            sinks.push_back(std::make_shared<spdlog::sinks::rotating_file_sink_mt>(
                path.string(), kLogFileBytes, kLogFiles));
            file = path;
        } catch (const std::exception&) {
            file.clear();
        }
    }
    auto logger = std::make_shared<spdlog::logger>(program, sinks.begin(), sinks.end());
    logger->set_level(spdlog::default_logger()->level());
    logger->flush_on(spdlog::level::info);
    spdlog::set_default_logger(logger);
    return file;
}

} // namespace

std::filesystem::path installProgramLog(const std::string& program, const DataLocations& locations)
{
    return install(program, locations);
}

std::filesystem::path installProgramLog(const std::string& program)
{
    std::optional<DataLocations> locations;
    try {
        locations = dataLocations();
    } catch (const std::runtime_error&) {
        locations.reset();
    }
    return install(program, locations);
}

} // namespace genu::app
