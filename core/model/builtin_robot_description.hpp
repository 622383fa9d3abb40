#pragma once

#include <string_view>

namespace genu::model {

// The text of resources/robots/upv-3ups-rpu-cf1.json (configuration CF1), compiled into the binary.
std::string_view builtinRobotDescriptionJson() noexcept;

} // namespace genu::model
