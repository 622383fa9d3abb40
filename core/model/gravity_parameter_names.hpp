#pragma once

#include "core/model/robot_description.hpp"

#include <array>
#include <string_view>

namespace genu::model {

// Names of the 36 gravitational parameters Phi_G in the paper's eq. 13 order: for each body
// 11, 12, 21, 22, 31, 32, 41, 42, m the four values m, m cx, m cy, m cz, named "m11", "mx11",
// "my11", "mz11", ..., "m42", "mx42", "my42", "mz42", and for the platform "m_m", "mx_m", "my_m",
// "mz_m". Index k is the column of the gravity regressor K_G that multiplies Phi_G[k].
const std::array<std::string_view, kGravityParameterCount>& gravityParameterNames() noexcept;

// Position of a name in gravityParameterNames(), or -1 when the name is not one of them.
int gravityParameterIndex(std::string_view name) noexcept;

} // namespace genu::model
