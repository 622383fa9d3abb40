#pragma once

#include "core/clinical/session_event.hpp"
#include "core/json/json_writer.hpp"

#include <optional>
#include <string>

namespace genu::database {

// Writes the JSON value in TEXT (e.g. a stored summary object) into W as one value; empty or
// malformed text is written as null.
void writeJsonText(json::JsonWriter& w, const std::string& text);

// One session event as the exports and `genu-cli session show --json` write it: t, kind, priority,
// code, value, text, user.
void writeSessionEvent(json::JsonWriter& w, const clinical::SessionEvent& event);

// The number at KEY of the JSON object in TEXT, when there is one.
std::optional<double> jsonNumber(const std::string& text, const char* key);

} // namespace genu::database
