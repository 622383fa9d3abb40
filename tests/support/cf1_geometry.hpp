#pragma once

#include "core/model/robot_description.hpp"

#include <cmath>

namespace genu::test {

// The joint centres of configuration CF1 from the lab's parameter vector (robot-model.md). Built
// without the description loader so that it allocates nothing: tests call it inside allocation
// guards.
inline model::Geometry cf1()
{
    model::GeometryParameters p;
    p.baseRadius = {0.4, 0.4, 0.4};
    p.centralOffset = 0.15;
    p.beta2 = M_PI / 2;
    p.beta3 = M_PI / 4;
    p.platformRadius = {0.3, 0.3, 0.3};
    p.alpha2 = 50.0 * M_PI / 180.0;
    p.alpha3 = M_PI / 2;
    return model::geometryFromParameters(p);
}

} // namespace genu::test
