#include "core/model/singularity.hpp"

#include "core/model/actuator_jacobian.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace genu::model {

namespace {

// Determinant of the 3x3 minor of j without row skipRow and column skipColumn.
double minor3(const Eigen::Matrix4d& j, int skipRow, int skipColumn) noexcept
{
    Eigen::Matrix3d m;
    for (int r = 0, mr = 0; r < 4; ++r) {
        if (r == skipRow) {
            continue;
        }
        for (int c = 0, mc = 0; c < 4; ++c) {
            if (c == skipColumn) {
                continue;
            }
            m(mr, mc) = j(r, c);
            ++mc;
        }
        ++mr;
    }
    return m.determinant();
}

} // namespace

SingularityIndices singularityIndices(
    const Eigen::Matrix4d& jacobian, const Limits& limits) noexcept
{
    SingularityIndices s;
    s.determinant = jacobian.determinant();
    // Angular rows (theta, psi) of adj(J): adj(J)(r, k) = (-1)^(r+k) det(minor without row k,
    // column r).
    std::array<Eigen::Vector2d, kActuatorCount> angular;
    for (int k = 0; k < kActuatorCount; ++k) {
        const double sign = (k % 2 == 0) ? 1.0 : -1.0; // (-1)^(2+k) = (-1)^(3+k) * -1
        angular[static_cast<std::size_t>(k)] = {
            sign * minor3(jacobian, k, 2), -sign * minor3(jacobian, k, 3)};
    }
    s.otsAngleSmallest = M_PI / 2;
    for (std::size_t p = 0; p < kOtsPairs.size(); ++p) {
        const Eigen::Vector2d& a = angular[static_cast<std::size_t>(kOtsPairs[p][0])];
        const Eigen::Vector2d& b = angular[static_cast<std::size_t>(kOtsPairs[p][1])];
        // atan2(|a x b|, |a . b|) is the folded angle, accurate near 0 and 90 deg alike.
        const double angle =
            std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), std::abs(a.dot(b)));
        s.otsAngles[p] = angle;
        s.otsAngleSmallest = std::min(s.otsAngleSmallest, angle);
    }
    s.singular = !(std::abs(s.determinant) >= limits.determinantMin) ||
        !(s.otsAngleSmallest >= limits.otsAngleMin);
    return s;
}

SingularityIndices singularityIndices(
    const Geometry& g, const Limits& limits, const Pose& x) noexcept
{
    return singularityIndices(actuatorJacobian(g, x), limits);
}

} // namespace genu::model
