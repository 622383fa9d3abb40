#include "core/model/inverse_kinematics.hpp"

namespace genu::model {

Coordinates inverseKinematics(const Geometry& g, const Pose& x) noexcept
{
    const std::array<double, kCoordinateCount> q =
        inverseKinematicsAll<double>(g, {x[0], x[1], x[2], x[3]});
    return Eigen::Map<const Coordinates>(q.data());
}

ActuatorVector actuatorLengths(const Geometry& g, const Pose& x) noexcept
{
    return inverseKinematics(g, x).tail<4>();
}

} // namespace genu::model
