#include "core/model/actuator_jacobian.hpp"

#include "core/model/inverse_kinematics.hpp"

#include <Eigen/Geometry>

namespace genu::model {

Eigen::Matrix4d actuatorJacobian(const Geometry& g, const Pose& x) noexcept
{
    const std::array<double, 9> r = platformRotation(x[2], x[3]);
    const Eigen::Matrix3d rotation =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
    const Eigen::Vector3d p(x[0], 0.0, x[1]);
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d n = rotation.col(2); // platform normal R z
    Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 3; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Vector3d rb = rotation * g.platformJoints[k];
        const Eigen::Vector3d u = (p + rb - g.baseJoints[k]).normalized();
        j(i, 0) = u.x();
        j(i, 1) = u.z();
        j(i, 2) = u.dot(y.cross(rb));
        j(i, 3) = u.dot(n.cross(rb));
    }
    const double dx = x[0] - g.centralOffset;
    const double q42 = std::sqrt(dx * dx + x[1] * x[1]);
    j(3, 0) = dx / q42;
    j(3, 1) = x[1] / q42;
    return j;
}

} // namespace genu::model
