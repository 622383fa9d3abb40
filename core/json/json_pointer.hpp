#pragma once

// RFC 6901 JSON pointers over a parsed document, with "*" standing for every element of an array or
// every member of an object (the robot description's "proposed" entries name paths such as
// "/drives/*/reflected_inertia_kg").

#include "core/json/json_value.hpp"

#include <string_view>

namespace genu::json {

// Whether the pointer names an existing value; a "*" token must hold for every element of a
// non-empty array or every member of a non-empty object.
bool pointerExists(const Value& value, std::string_view pointer);

} // namespace genu::json
