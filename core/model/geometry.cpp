#include "core/model/robot_description.hpp"

#include <cmath>

namespace genu::model {

Geometry geometryFromParameters(const GeometryParameters& p)
{
    Geometry g;
    g.baseJoints[0] = {-p.baseRadius[0], 0.0, 0.0};
    g.baseJoints[1] = {
        p.baseRadius[1] * std::cos(p.beta2), p.baseRadius[1] * std::sin(p.beta2), 0.0};
    g.baseJoints[2] = {
        p.baseRadius[2] * std::cos(p.beta3), -p.baseRadius[2] * std::sin(p.beta3), 0.0};
    g.centralOffset = p.centralOffset;
    g.platformJoints[0] = {-p.platformRadius[0], 0.0, 0.0};
    g.platformJoints[1] = {
        p.platformRadius[1] * std::cos(p.alpha2), p.platformRadius[1] * std::sin(p.alpha2), 0.0};
    g.platformJoints[2] = {
        p.platformRadius[2] * std::cos(p.alpha3), -p.platformRadius[2] * std::sin(p.alpha3), 0.0};
    return g;
}

} // namespace genu::model
