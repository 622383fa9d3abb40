#pragma once

// Operations on the inertial data of rigid bodies (robot-model.md, "Inertial data": mass, COM in
// the link frame, inertia about the COM in the link frame).

#include "core/model/robot_description.hpp"

namespace genu::model {

// The single rigid body equivalent to a and b fixed to each other, both given in the same link
// frame (e.g. a payload or the patient's boot added to the platform): masses add, the COM is the
// mass-weighted mean, and each inertia is carried to the common COM (parallel-axis theorem).
// Two massless bodies give a massless body with its COM at the origin.
InertialBody combineRigidBodies(const InertialBody& a, const InertialBody& b) noexcept;

} // namespace genu::model
