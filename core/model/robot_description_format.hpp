#pragma once

// What the robot description's file format fixes, shared by its reader
// (robot_description_loader.cpp) and its writer (robot_description_writer.cpp): the format's name
// and version, the bodies' keys, angles in degrees, numbers in their shortest exact text
// (json::shortestNumber).

#include "core/model/robot_description.hpp"

#include <array>
#include <numbers>
#include <string_view>

namespace genu::model::format {

inline constexpr std::string_view kFormat = "genu-robot-description";
inline constexpr int kFormatVersion = 1;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// Keys of the nine bodies in the paper's order (enum Body).
inline constexpr std::array<std::string_view, kBodyCount> kBodyKeys{
    "11", "12", "21", "22", "31", "32", "41", "42", "m"};

} // namespace genu::model::format
