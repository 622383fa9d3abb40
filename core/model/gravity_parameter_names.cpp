#include "core/model/gravity_parameter_names.hpp"

namespace genu::model {

const std::array<std::string_view, kGravityParameterCount>& gravityParameterNames() noexcept
{
    static constexpr std::array<std::string_view, kGravityParameterCount> kNames{
        "m11",
        "mx11",
        "my11",
        "mz11",
        "m12",
        "mx12",
        "my12",
        "mz12",
        "m21",
        "mx21",
        "my21",
        "mz21",
        "m22",
        "mx22",
        "my22",
        "mz22",
        "m31",
        "mx31",
        "my31",
        "mz31",
        "m32",
        "mx32",
        "my32",
        "mz32",
        "m41",
        "mx41",
        "my41",
        "mz41",
        "m42",
        "mx42",
        "my42",
        "mz42",
        "m_m",
        "mx_m",
        "my_m",
        "mz_m",
    };
    return kNames;
}

int gravityParameterIndex(std::string_view name) noexcept
{
    const auto& names = gravityParameterNames();
    for (std::size_t k = 0; k < names.size(); ++k) {
        if (names[k] == name) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

} // namespace genu::model
