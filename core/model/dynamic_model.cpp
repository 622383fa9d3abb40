#include "core/model/dynamic_model.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/body_frames.hpp"
#include "core/model/dual_number.hpp"
#include "core/model/rigid_body.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace genu::model {

namespace {

using Dual4 = Dual<4>;
using PoseJacobian = Eigen::Matrix<double, 3, 4>; // d(3-vector)/dX

// Bodies whose rotation differs from another's by a constant factor have the same angular velocity:
// each limb's cylinder and rod share their frame's axes, and the central rod's frame is the central
// cylinder's turned by a constant rotation. Their angular terms are computed once, at the source.
constexpr std::array<std::size_t, kBodyCount> kAngularSource{0, 0, 2, 2, 4, 4, 6, 6, 8};

// Rotation matrix of a frame (row-major storage of body_frames.hpp) and its derivatives.
template <class Part>
Eigen::Matrix3d matrixOf(const std::array<Dual4, 9>& rotation, Part part) noexcept
{
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            m(i, j) = part(rotation[static_cast<std::size_t>(3 * i + j)]);
        }
    }
    return m;
}

// Axial vector of a . b^T when it is skew-symmetric (a = R_dot, b = R: the angular velocity).
Eigen::Vector3d skewAxial(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) noexcept
{
    return Eigen::Vector3d(a.row(2).dot(b.row(1)), a.row(0).dot(b.row(2)), a.row(1).dot(b.row(0)));
}

// Axial vector of the skew-symmetric part of a . b^T.
Eigen::Vector3d antisymmetricAxial(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) noexcept
{
    return 0.5 *
        Eigen::Vector3d(a.row(2).dot(b.row(1)) - a.row(1).dot(b.row(2)),
            a.row(0).dot(b.row(2)) - a.row(2).dot(b.row(0)),
            a.row(1).dot(b.row(0)) - a.row(0).dot(b.row(1)));
}

// Per body: COM Jacobian J_c, angular-velocity Jacobian J_w; per angular source, the inertia in F
// of all the bodies that share its angular velocity (zero elsewhere); and J.
struct Jacobians {
    std::array<PoseJacobian, kBodyCount> linear;
    std::array<PoseJacobian, kBodyCount> angular;
    std::array<Eigen::Matrix3d, kBodyCount> worldInertia;
    Eigen::Matrix4d actuator; // J = dq_ind/dX
    Eigen::Vector4d q;        // q_ind
};

// Whether body b's rotation is its source's (a limb's rod turns with its cylinder); otherwise it is
// the source's times a constant rotation (the central rod), or b is a source.
constexpr bool sharesRotation(std::size_t b) noexcept
{
    return kAngularSource[b] != b && b < bodyIndex(Body::CentralCylinder);
}

void differentiate(const Geometry& g, const std::array<InertialBody, kBodyCount>& bodies,
    const std::array<Eigen::Matrix3d, kBodyCount>& sourceInertia, const Pose& x,
    Jacobians& out) noexcept
{
    const std::array<Dual4, 4> seed{Dual4::variable(x[0], 0), Dual4::variable(x[1], 1),
        Dual4::variable(x[2], 2), Dual4::variable(x[3], 3)};
    const BodyFrames<Dual4> frames = bodyFrames<Dual4>(g, seed);
    std::array<Eigen::Matrix3d, 4> dr; // dR/dX_k of the last body whose rotation was differentiated
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        const BodyFrame<Dual4>& f = frames.body[b];
        const Eigen::Vector3d& c = bodies[b].centreOfMass;
        const bool source = kAngularSource[b] == b;
        if (!sharesRotation(b)) {
            for (std::size_t k = 0; k < 4; ++k) {
                dr[k] = matrixOf(f.rotation, [k](const Dual4& e) { return e.d[k]; });
            }
        }
        Eigen::Matrix3d r;
        if (source) {
            r = matrixOf(f.rotation, [](const Dual4& e) { return e.value; });
        }
        for (std::size_t k = 0; k < 4; ++k) {
            const Eigen::Index column = static_cast<Eigen::Index>(k);
            out.linear[b].col(column) =
                Eigen::Vector3d(f.origin[0].d[k], f.origin[1].d[k], f.origin[2].d[k]) + dr[k] * c;
            if (source) {
                out.angular[b].col(column) = skewAxial(dr[k], r);
            }
        }
        if (source) {
            out.worldInertia[b] = r * sourceInertia[b] * r.transpose();
        } else {
            out.angular[b] = out.angular[kAngularSource[b]];
        }
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(kActuatorCount); ++i) {
        const Dual4& q = frames.actuators[i];
        out.actuator.row(static_cast<Eigen::Index>(i)) << q.d[0], q.d[1], q.d[2], q.d[3];
        out.q[static_cast<Eigen::Index>(i)] = q.value;
    }
}

// M_X = sum_b m J_c^T J_c + J_w^T I_w J_w (kinetic energy 0.5 X_dot^T M_X X_dot of the nine
// bodies), the angular terms once per group of bodies sharing an angular velocity.
Eigen::Matrix4d poseMassMatrix(
    const std::array<InertialBody, kBodyCount>& bodies, const Jacobians& j) noexcept
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        m.noalias() += bodies[b].mass * j.linear[b].transpose() * j.linear[b];
        if (kAngularSource[b] == b) {
            m.noalias() += j.angular[b].transpose() * j.worldInertia[b] * j.angular[b];
        }
    }
    return m;
}

// dU/dX = g sum_b m J_c(z row)^T.
Eigen::Vector4d poseGravity(
    const std::array<InertialBody, kBodyCount>& bodies, const Jacobians& j) noexcept
{
    Eigen::Vector4d gx = Eigen::Vector4d::Zero();
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        gx += (kGravity * bodies[b].mass) * j.linear[b].row(2).transpose();
    }
    return gx;
}

// Velocity-product generalized force b_X and J_dot X_dot, from one Jet pass along X + t X_dot
// (X_ddot = 0, so the second derivatives are exactly the velocity-product accelerations).
void velocityProducts(const Geometry& g, const std::array<InertialBody, kBodyCount>& bodies,
    const Jacobians& j, const Pose& x, const Pose& xDot, Eigen::Vector4d& bias,
    Eigen::Vector4d& jacobianRateTerm) noexcept
{
    const std::array<Jet, 4> seed{Jet(x[0], xDot[0], 0.0), Jet(x[1], xDot[1], 0.0),
        Jet(x[2], xDot[2], 0.0), Jet(x[3], xDot[3], 0.0)};
    const BodyFrames<Jet> frames = bodyFrames<Jet>(g, seed);
    bias.setZero();
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
    Eigen::Matrix3d r, r1, r2; // R, R', R'' of the last body whose rotation was read
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        const BodyFrame<Jet>& f = frames.body[b];
        if (!sharesRotation(b)) {
            for (int i = 0; i < 3; ++i) {
                for (int k = 0; k < 3; ++k) {
                    const Jet& e = f.rotation[static_cast<std::size_t>(3 * i + k)];
                    r(i, k) = e.value;
                    r1(i, k) = e.d1;
                    r2(i, k) = e.d2;
                }
            }
        }
        if (kAngularSource[b] == b) {
            // w^ = R' R^T; alpha^ = R'' R^T + R' R'^T, whose second term is symmetric.
            w = skewAxial(r1, r);
            alpha = antisymmetricAxial(r2, r);
        }
        const InertialBody& body = bodies[b];
        // a_c = o'' + R'' c.
        const Eigen::Vector3d a = Eigen::Vector3d(f.origin[0].d2, f.origin[1].d2, f.origin[2].d2) +
            r2 * body.centreOfMass;
        bias.noalias() += j.linear[b].transpose() * (body.mass * a);
        if (kAngularSource[b] == b) {
            // The group's I alpha + w x I w: linear in I, so summed over the group at once.
            const Eigen::Matrix3d& inertia = j.worldInertia[b];
            bias.noalias() += j.angular[b].transpose() * (inertia * alpha + w.cross(inertia * w));
        }
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(kActuatorCount); ++i) {
        jacobianRateTerm[static_cast<Eigen::Index>(i)] = frames.actuators[i].d2;
    }
}

// Generalized force in X of a wrench on the platform: v_point = v_P + w x r, w = theta_dot y +
// psi_dot n.
Eigen::Vector4d poseWrench(const Pose& x, const PlatformWrench& wrench) noexcept
{
    const std::array<double, 9> rm = platformRotation(x[2], x[3]);
    const Eigen::Matrix3d r =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rm.data());
    const Eigen::Vector3d moment = wrench.torque + (r * wrench.point).cross(wrench.force);
    const Eigen::Vector3d normal(std::sin(x[2]), 0.0, std::cos(x[2]));
    return Eigen::Vector4d(wrench.force.x(), wrench.force.z(), moment.y(), moment.dot(normal));
}

} // namespace

DynamicModel::DynamicModel(const RobotDescription& description)
    : geometry_(description.geometry),
      platformWithoutPayload_(description.bodies[bodyIndex(Body::Platform)]),
      bodies_(description.bodies), gravityParameters_(model::gravityParameters(description.bodies)),
      friction_(description.friction)
{
    for (int i = 0; i < kActuatorCount; ++i) {
        reflectedInertia_[i] = description.drives[static_cast<std::size_t>(i)].reflectedInertia;
    }
    // K_b = R_s^T R_b is the same at every pose (body_frames.hpp); read it at the home pose.
    const BodyFrames<double> frames = bodyFrames<double>(geometry_,
        {description.homePose[0], description.homePose[1], description.homePose[2],
            description.homePose[3]});
    auto rotation = [&](std::size_t b) {
        return Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            frames.body[b].rotation.data()));
    };
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        frameOffset_[b] = sharesRotation(b) || kAngularSource[b] == b
            ? Eigen::Matrix3d(Eigen::Matrix3d::Identity())
            : Eigen::Matrix3d(rotation(kAngularSource[b]).transpose() * rotation(b));
    }
    updateBodies();
}

void DynamicModel::setPayload(const InertialBody& payload) noexcept
{
    bodies_[bodyIndex(Body::Platform)] = combineRigidBodies(platformWithoutPayload_, payload);
    updateBodies();
}

void DynamicModel::clearPayload() noexcept
{
    bodies_[bodyIndex(Body::Platform)] = platformWithoutPayload_;
    updateBodies();
}

void DynamicModel::updateBodies() noexcept
{
    gravityParameters_ = model::gravityParameters(bodies_);
    // R_b I_b R_b^T = R_s (K_b I_b K_b^T) R_s^T with K_b = R_s^T R_b constant: one inertia per
    // group.
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        sourceInertia_[b].setZero();
    }
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        const Eigen::Matrix3d& k = frameOffset_[b];
        sourceInertia_[kAngularSource[b]] += k * bodies_[b].inertia * k.transpose();
    }
}

DynamicTerms DynamicModel::terms(const Pose& x, const Pose& xDot) const noexcept
{
    Jacobians j;
    differentiate(geometry_, bodies_, sourceInertia_, x, j);
    const Eigen::Matrix4d poseMass = poseMassMatrix(bodies_, j);
    Eigen::Vector4d bias, jacobianRateTerm;
    velocityProducts(geometry_, bodies_, j, x, xDot, bias, jacobianRateTerm);
    const Eigen::Matrix4d inverse = j.actuator.inverse();

    DynamicTerms t;
    t.q = j.q;
    t.jacobian = j.actuator;
    t.qDot = j.actuator * xDot;
    t.jacobianRateTerm = jacobianRateTerm;
    t.massMatrix = inverse.transpose() * poseMass * inverse;
    t.massMatrix.diagonal() += reflectedInertia_;
    // X_ddot = J^-1 (q_ddot - J_dot X_dot): the J_dot part moves to the velocity-product side.
    t.coriolis = inverse.transpose() * (bias - poseMass * (inverse * jacobianRateTerm));
    t.gravity = inverse.transpose() * poseGravity(bodies_, j);
    return t;
}

Eigen::Matrix4d DynamicModel::massMatrix(const Pose& x) const noexcept
{
    Jacobians j;
    differentiate(geometry_, bodies_, sourceInertia_, x, j);
    const Eigen::Matrix4d inverse = j.actuator.inverse();
    Eigen::Matrix4d m = inverse.transpose() * poseMassMatrix(bodies_, j) * inverse;
    m.diagonal() += reflectedInertia_;
    return m;
}

ActuatorVector DynamicModel::gravity(const Pose& x) const noexcept
{
    return gravityForces(geometry_, gravityParameters_, x);
}

ActuatorVector DynamicModel::frictionForces(
    const ActuatorVector& qDot, FrictionLaw law) const noexcept
{
    return frictionForce(friction_, qDot, law);
}

ActuatorVector DynamicModel::externalForces(
    const Pose& x, const PlatformWrench& wrench) const noexcept
{
    return actuatorJacobian(geometry_, x).transpose().partialPivLu().solve(poseWrench(x, wrench));
}

double DynamicModel::kineticEnergy(const Pose& x, const Pose& xDot) const noexcept
{
    Jacobians j;
    differentiate(geometry_, bodies_, sourceInertia_, x, j);
    const Eigen::Vector4d qDot = j.actuator * xDot;
    return 0.5 *
        (xDot.dot(poseMassMatrix(bodies_, j) * xDot) +
            qDot.dot(reflectedInertia_.cwiseProduct(qDot)));
}

double DynamicModel::potentialEnergy(const Pose& x) const noexcept
{
    return model::potentialEnergy(geometry_, gravityParameters_, x);
}

ForwardDynamicsResult DynamicModel::forwardDynamics(const DynamicState& state,
    const ActuatorVector& tau, const PlatformWrench& wrench, FrictionLaw law) const noexcept
{
    // Solved in pose space, which needs no inverse of J: multiplying the actuated equation by J^T,
    //   (M_X + J^T D J) X_ddot = J^T (tau - F_f - D J_dot X_dot) + Q_ext - b_X - G_X,
    // with D the reflected rotor inertia and Q_ext = J^T tau_ext the wrench's generalized force.
    Jacobians j;
    differentiate(geometry_, bodies_, sourceInertia_, state.pose, j);
    Eigen::Vector4d bias, jacobianRateTerm;
    velocityProducts(geometry_, bodies_, j, state.pose, state.poseRate, bias, jacobianRateTerm);
    const ActuatorVector qDot = j.actuator * state.poseRate;
    Eigen::Matrix4d mass = poseMassMatrix(bodies_, j);
    mass.noalias() += j.actuator.transpose() * reflectedInertia_.asDiagonal() * j.actuator;
    const ActuatorVector actuatorSide = tau - frictionForce(friction_, qDot, law) -
        reflectedInertia_.cwiseProduct(jacobianRateTerm);
    const Eigen::Vector4d rhs = j.actuator.transpose() * actuatorSide +
        poseWrench(state.pose, wrench) - bias - poseGravity(bodies_, j);
    ForwardDynamicsResult result;
    result.poseAcceleration = mass.llt().solve(rhs);
    result.qDDot = j.actuator * result.poseAcceleration + jacobianRateTerm;
    return result;
}

DynamicState DynamicModel::rungeKuttaStep(const DynamicState& state, const ActuatorVector& tau,
    const PlatformWrench& wrench, FrictionLaw law, double dt) const noexcept
{
    auto acceleration = [&](const Pose& x, const Pose& v) {
        return forwardDynamics(DynamicState{x, v}, tau, wrench, law).poseAcceleration;
    };
    const Pose& x = state.pose;
    const Pose& v = state.poseRate;
    const Pose a1 = acceleration(x, v);
    const Pose v2 = v + 0.5 * dt * a1;
    const Pose a2 = acceleration(x + 0.5 * dt * v, v2);
    const Pose v3 = v + 0.5 * dt * a2;
    const Pose a3 = acceleration(x + 0.5 * dt * v2, v3);
    const Pose v4 = v + dt * a3;
    const Pose a4 = acceleration(x + dt * v3, v4);
    DynamicState next;
    next.pose = x + (dt / 6.0) * (v + 2.0 * v2 + 2.0 * v3 + v4);
    next.poseRate = v + (dt / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    return next;
}

} // namespace genu::model
