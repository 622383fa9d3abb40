#pragma once

#include "core/json/json_writer.hpp"

#include <optional>
#include <string>

namespace genu::database {

// Writes the JSON value in TEXT (e.g. a stored summary object) into W as one value; empty or
// malformed text is written as null.
void writeJsonText(json::JsonWriter& w, const std::string& text);

// The number at KEY of the JSON object in TEXT, when there is one.
std::optional<double> jsonNumber(const std::string& text, const char* key);

} // namespace genu::database
