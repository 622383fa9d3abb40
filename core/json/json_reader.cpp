#include "core/json/json_reader.hpp"

#include <charconv>

namespace genu::json {

SchemaError::SchemaError(std::string path, std::string problem, int line, int column)
    : std::runtime_error(path.empty() ? problem : path + ": " + problem), path_(std::move(path)),
      problem_(std::move(problem)), line_(line), column_(column)
{
}

std::string shortestNumber(double v)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string keyList(std::initializer_list<std::string_view> keys)
{
    std::string out;
    for (const std::string_view k : keys) {
        out += out.empty() ? "" : ", ";
        out += k;
    }
    return out;
}

} // namespace genu::json
