#include "core/control/leg_parameters.hpp"

namespace genu::control {

const char* legParameterName(LegParameter p) noexcept
{
    switch (p) {
    case LegParameter::Mass:
        return "mass";
    case LegParameter::FirstMomentX:
        return "first_moment_x";
    case LegParameter::FirstMomentY:
        return "first_moment_y";
    case LegParameter::FirstMomentZ:
        return "first_moment_z";
    }
    return "unknown";
}

int LegParameterSet::size() const noexcept
{
    int n = 0;
    for (unsigned b = bits_; b != 0; b >>= 1) {
        n += static_cast<int>(b & 1u);
    }
    return n;
}

std::string LegParameterSet::text() const
{
    std::string out;
    for (int i = 0; i < kLegParameterCount; ++i) {
        const auto p = static_cast<LegParameter>(i);
        if (contains(p)) {
            out += (out.empty() ? "" : "+") + std::string(legParameterName(p));
        }
    }
    return out;
}

ParameterBounds legParameterBounds(LegParameterSet estimated, double massMaxKg, double reachM)
{
    ParameterBounds b;
    b.lower.resize(estimated.size());
    b.upper.resize(estimated.size());
    Eigen::Index next = 0;
    for (int i = 0; i < kLegParameterCount; ++i) {
        const auto p = static_cast<LegParameter>(i);
        if (!estimated.contains(p)) {
            continue;
        }
        b.lower[next] = p == LegParameter::Mass ? 0.0 : -massMaxKg * reachM;
        b.upper[next] = p == LegParameter::Mass ? massMaxKg : massMaxKg * reachM;
        ++next;
    }
    return b;
}

} // namespace genu::control
