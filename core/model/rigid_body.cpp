#include "core/model/rigid_body.hpp"

namespace genu::model {

namespace {

// Inertia of a point mass m at offset d, about the origin of d.
Eigen::Matrix3d pointInertia(double m, const Eigen::Vector3d& d) noexcept
{
    return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

} // namespace

InertialBody combineRigidBodies(const InertialBody& a, const InertialBody& b) noexcept
{
    InertialBody sum;
    sum.mass = a.mass + b.mass;
    if (sum.mass > 0.0) {
        sum.centreOfMass = (a.mass * a.centreOfMass + b.mass * b.centreOfMass) / sum.mass;
    }
    sum.inertia = a.inertia + pointInertia(a.mass, a.centreOfMass - sum.centreOfMass) + b.inertia +
        pointInertia(b.mass, b.centreOfMass - sum.centreOfMass);
    return sum;
}

} // namespace genu::model
