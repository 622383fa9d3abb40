#include "core/model/dynamic_model.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/body_frames.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/allocation_guard.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace {

using namespace genu::model;

const RobotDescription& cf1()
{
    static const RobotDescription description = defaultRobotDescription();
    return description;
}

const Pose kPoses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
    {-0.15, 0.72, -0.2, 0.2}, {0.1, 0.78, 0.15, -0.25}};
const Pose kRates[] = {
    {0.02, -0.01, 0.05, 0.04}, {-0.03, 0.02, -0.04, 0.06}, {0.01, 0.03, 0.02, -0.05}};

// The patient's boot on the platform (robot-model.md): mass and COM in M; its inertia is not
// published, so a plausible one is used here.
InertialBody boot()
{
    InertialBody b;
    b.mass = 2.2816;
    b.centreOfMass = Eigen::Vector3d(0.1201, 0.0007, 0.0453);
    b.inertia = Eigen::Vector3d(0.004, 0.012, 0.011).asDiagonal();
    return b;
}

Eigen::Matrix3d rotationOf(const BodyFrame<double>& f)
{
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.rotation.data());
}

Eigen::Vector3d comOf(const BodyFrame<double>& f, const InertialBody& body)
{
    return Eigen::Map<const Eigen::Vector3d>(f.origin.data()) + rotationOf(f) * body.centreOfMass;
}

// Kinetic energy summed body by body, with every body's velocity taken by central differences of
// its pose along the short path X + t X_dot (independent of the model's Jacobians), rotors
// included.
double kineticEnergyByBodies(const DynamicModel& model, const Pose& x, const Pose& xDot)
{
    const double h = 1e-6;
    const Pose xp = x + h * xDot, xm = x - h * xDot;
    const BodyFrames<double> fp =
        bodyFrames<double>(model.geometry(), {xp[0], xp[1], xp[2], xp[3]});
    const BodyFrames<double> f0 = bodyFrames<double>(model.geometry(), {x[0], x[1], x[2], x[3]});
    const BodyFrames<double> fm =
        bodyFrames<double>(model.geometry(), {xm[0], xm[1], xm[2], xm[3]});
    double energy = 0.0;
    for (std::size_t b = 0; b < static_cast<std::size_t>(kBodyCount); ++b) {
        const InertialBody& body = model.bodies()[b];
        const Eigen::Vector3d v = (comOf(fp.body[b], body) - comOf(fm.body[b], body)) / (2.0 * h);
        const Eigen::Matrix3d r = rotationOf(f0.body[b]);
        const Eigen::Matrix3d spin =
            (rotationOf(fp.body[b]) - rotationOf(fm.body[b])) / (2.0 * h) * r.transpose();
        const Eigen::Vector3d w(spin(2, 1), spin(0, 2), spin(1, 0));
        energy +=
            0.5 * body.mass * v.squaredNorm() + 0.5 * w.dot(r * body.inertia * r.transpose() * w);
    }
    const ActuatorVector qDot =
        (actuatorLengths(model.geometry(), xp) - actuatorLengths(model.geometry(), xm)) / (2.0 * h);
    energy += 0.5 * qDot.dot(model.reflectedInertia().cwiseProduct(qDot));
    return energy;
}

// The pose rate that gives the actuator rates qDot at x.
Pose poseRateOf(const DynamicModel& model, const Pose& x, const ActuatorVector& qDot)
{
    return actuatorJacobian(model.geometry(), x).partialPivLu().solve(qDot);
}

TEST(DynamicModel, KineticEnergyEqualsSumOverBodies)
{
    DynamicModel model(cf1());
    for (const bool withBoot : {false, true}) {
        if (withBoot) {
            model.setPayload(boot());
        }
        for (const Pose& x : kPoses) {
            for (const Pose& xDot : kRates) {
                const DynamicTerms t = model.terms(x, xDot);
                const double quadratic = 0.5 * t.qDot.dot(t.massMatrix * t.qDot);
                const double bodies = kineticEnergyByBodies(model, x, xDot);
                EXPECT_NEAR(quadratic, bodies, 1e-8 * bodies) << x.transpose();
                EXPECT_NEAR(model.kineticEnergy(x, xDot), bodies, 1e-8 * bodies);
            }
        }
    }
}

TEST(DynamicModel, MassMatrixMatchesSecondDifferencesOfBodyKineticEnergy)
{
    // Kinetic energy is quadratic in q_dot: M_ij = T(e_i + e_j) - T(e_i) - T(e_j), M_ii = 2 T(e_i).
    const DynamicModel model(cf1());
    for (const Pose& x : kPoses) {
        const Eigen::Matrix4d m = model.massMatrix(x);
        auto energy = [&](const ActuatorVector& qDot) {
            return kineticEnergyByBodies(model, x, poseRateOf(model, x, qDot));
        };
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < 4; ++j) {
                const ActuatorVector ei = ActuatorVector::Unit(i), ej = ActuatorVector::Unit(j);
                const double expected =
                    i == j ? 2.0 * energy(ei) : energy(ei + ej) - energy(ei) - energy(ej);
                EXPECT_NEAR(m(i, j), expected, 1e-7 * m.diagonal().maxCoeff())
                    << i << "," << j << " at " << x.transpose();
            }
        }
        EXPECT_LT((model.terms(x, Pose::Zero()).massMatrix - m).norm(), 1e-12 * m.norm());
    }
}

TEST(DynamicModel, MassMatrixIsSymmetricPositiveDefiniteOverTheWorkspace)
{
    const DynamicModel model(cf1());
    int checked = 0;
    for (double x = -0.20; x <= 0.1751; x += 0.025) {
        for (double z = 0.62; z <= 0.8001; z += 0.03) {
            for (double theta = -0.2; theta <= 0.2001; theta += 0.1) {
                for (double psi = -0.3; psi <= 0.3001; psi += 0.15) {
                    const Pose pose(x, z, theta, psi);
                    const ActuatorVector q = actuatorLengths(model.geometry(), pose);
                    bool inside = true;
                    for (int i = 0; i < 4; ++i) {
                        const Interval& stroke = cf1().limits.strokes[static_cast<std::size_t>(i)];
                        inside = inside && q[i] >= stroke.min && q[i] <= stroke.max;
                    }
                    if (!inside ||
                        std::abs(actuatorJacobian(model.geometry(), pose).determinant()) <
                            cf1().limits.determinantMin) {
                        continue;
                    }
                    const Eigen::Matrix4d m = model.massMatrix(pose);
                    EXPECT_LT((m - m.transpose()).norm(), 1e-12 * m.norm());
                    // The rigid bodies alone, without the rotors' diagonal that would hide a
                    // defect.
                    Eigen::Matrix4d rigid = m;
                    rigid.diagonal() -= model.reflectedInertia();
                    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(
                        0.5 * (rigid + rigid.transpose()));
                    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0) << pose.transpose();
                    ++checked;
                }
            }
        }
    }
    EXPECT_GT(checked, 200);
}

TEST(DynamicModel, JacobianAndItsRateTermMatchFiniteDifferences)
{
    const DynamicModel model(cf1());
    const double h = 1e-4;
    for (const Pose& x : kPoses) {
        for (const Pose& xDot : kRates) {
            const DynamicTerms t = model.terms(x, xDot);
            EXPECT_LT(
                (t.jacobian - actuatorJacobian(model.geometry(), x)).cwiseAbs().maxCoeff(), 1e-13);
            EXPECT_LT((t.q - actuatorLengths(model.geometry(), x)).cwiseAbs().maxCoeff(), 1e-15);
            EXPECT_LT((t.qDot - t.jacobian * xDot).cwiseAbs().maxCoeff(), 1e-15);
            // J_dot X_dot = d2 q / dt2 along X + t X_dot.
            const ActuatorVector second =
                (actuatorLengths(model.geometry(), x + h * xDot) - 2.0 * t.q +
                    actuatorLengths(model.geometry(), x - h * xDot)) /
                (h * h);
            EXPECT_LT((t.jacobianRateTerm - second).cwiseAbs().maxCoeff(), 1e-7);
        }
    }
}

TEST(DynamicModel, CoriolisTermMatchesLagrangeEquationsByFiniteDifferences)
{
    // C(q, q_dot) q_dot = M_dot q_dot - d/dq (0.5 q_dot^T M q_dot) at fixed q_dot (Lagrange), with
    // M_dot along the motion and d/dq = J^-T d/dX.
    const DynamicModel model(cf1());
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        for (const Pose& xDot : kRates) {
            const DynamicTerms t = model.terms(x, xDot);
            const Eigen::Matrix4d mDot = genu::test::centralDifference(
                [&](const Pose& p) { return model.massMatrix(p); }, x, xDot, h);
            Eigen::Vector4d poseGradient;
            for (int k = 0; k < 4; ++k) {
                poseGradient[k] = genu::test::centralDifferenceAt(
                    [&](const Pose& p) { return 0.5 * t.qDot.dot(model.massMatrix(p) * t.qDot); },
                    x, k, h);
            }
            const ActuatorVector expected =
                mDot * t.qDot - t.jacobian.transpose().partialPivLu().solve(poseGradient);
            EXPECT_LT((t.coriolis - expected).cwiseAbs().maxCoeff(),
                1e-5 * (1.0 + expected.cwiseAbs().maxCoeff()))
                << t.coriolis.transpose() << " vs " << expected.transpose();
        }
    }
}

TEST(DynamicModel, GravityTermEqualsRegressorTimesParameters)
{
    DynamicModel model(cf1());
    model.setPayload(boot());
    for (const Pose& x : kPoses) {
        const ActuatorVector expected =
            gravityForces(model.geometry(), model.gravityParameters(), x);
        EXPECT_LT((model.terms(x, kRates[0]).gravity - expected).norm(), 1e-10);
        EXPECT_LT((model.gravity(x) - expected).norm(), 1e-10);
    }
}

TEST(DynamicModel, PayloadActsAsItsWeightOnThePlatform)
{
    // A payload's extra gravity equals minus the actuator forces of its weight applied at its COM.
    const InertialBody payload = boot();
    DynamicModel model(cf1());
    const DynamicModel unloaded(cf1());
    model.setPayload(payload);
    PlatformWrench weight;
    weight.force = Eigen::Vector3d(0.0, 0.0, -kGravity * payload.mass);
    weight.point = payload.centreOfMass;
    for (const Pose& x : kPoses) {
        const ActuatorVector extra = model.gravity(x) - unloaded.gravity(x);
        EXPECT_LT((extra + model.externalForces(x, weight)).norm(), 1e-10);
    }
    model.clearPayload();
    EXPECT_LT((model.gravity(kPoses[1]) - unloaded.gravity(kPoses[1])).norm(), 1e-12);
}

TEST(DynamicModel, MovingMassIsTheSumOfRodsAndPlatform)
{
    // robot-model.md: m12 + m22 + m32 + m42 + m_m = 14.14 kg (the paper's Table 4 simulation
    // value 14.12).
    DynamicModel model(cf1());
    auto movingMass = [&] {
        double sum = 0.0;
        for (const Body b :
            {Body::Rod1, Body::Rod2, Body::Rod3, Body::CentralRod, Body::Platform}) {
            sum += model.bodies()[bodyIndex(b)].mass;
        }
        return sum;
    };
    EXPECT_NEAR(movingMass(), 14.14, 0.005);
    model.setPayload(boot());
    EXPECT_NEAR(movingMass(), 14.14 + 2.2816, 0.005);
    EXPECT_DOUBLE_EQ(model.gravityParameters()[32], model.bodies()[bodyIndex(Body::Platform)].mass);
}

TEST(DynamicModel, ExternalForcesDoTheSameWorkAsTheWrench)
{
    const DynamicModel model(cf1());
    PlatformWrench wrench;
    wrench.force = Eigen::Vector3d(12.0, -7.0, -30.0);
    wrench.point = Eigen::Vector3d(0.12, 0.02, 0.05);
    wrench.torque = Eigen::Vector3d(1.5, -2.0, 0.7);
    const double h = 1e-6;
    for (const Pose& x : kPoses) {
        for (const Pose& xDot : kRates) {
            const ActuatorVector tau = model.externalForces(x, wrench);
            const ActuatorVector qDot = actuatorJacobian(model.geometry(), x) * xDot;
            // Velocity of the point and angular velocity of the platform, by differences of its
            // frame.
            auto frame = [&](const Pose& p) {
                return bodyFrames<double>(model.geometry(), {p[0], p[1], p[2], p[3]})
                    .body[bodyIndex(Body::Platform)];
            };
            const BodyFrame<double> fp = frame(x + h * xDot), fm = frame(x - h * xDot),
                                    f0 = frame(x);
            auto point = [&](const BodyFrame<double>& f) -> Eigen::Vector3d {
                return Eigen::Map<const Eigen::Vector3d>(f.origin.data()) +
                    rotationOf(f) * wrench.point;
            };
            const Eigen::Vector3d v = (point(fp) - point(fm)) / (2.0 * h);
            const Eigen::Matrix3d spin =
                (rotationOf(fp) - rotationOf(fm)) / (2.0 * h) * rotationOf(f0).transpose();
            const Eigen::Vector3d w(spin(2, 1), spin(0, 2), spin(1, 0));
            EXPECT_NEAR(tau.dot(qDot), wrench.force.dot(v) + wrench.torque.dot(w), 1e-7);
        }
    }
}

TEST(DynamicModel, ForwardDynamicsSatisfiesTheEquationOfMotion)
{
    DynamicModel model(cf1());
    model.setPayload(boot());
    PlatformWrench wrench;
    wrench.force = Eigen::Vector3d(5.0, 0.0, -20.0);
    wrench.point = Eigen::Vector3d(0.2, 0.0, 0.0);
    const ActuatorVector tau(30.0, 10.0, -40.0, 200.0);
    for (const FrictionLaw law : {FrictionLaw::None, FrictionLaw::Smooth, FrictionLaw::Sign}) {
        for (const Pose& x : kPoses) {
            const DynamicState state{x, kRates[1]};
            const ForwardDynamicsResult a = model.forwardDynamics(state, tau, wrench, law);
            const DynamicTerms t = model.terms(x, state.poseRate);
            const ActuatorVector residual = t.massMatrix * a.qDDot + t.coriolis + t.gravity +
                model.frictionForces(t.qDot, law) - tau - model.externalForces(x, wrench);
            EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9);
            EXPECT_LT((t.jacobian * a.poseAcceleration + t.jacobianRateTerm - a.qDDot)
                          .cwiseAbs()
                          .maxCoeff(),
                1e-12);
        }
    }
}

TEST(DynamicModel, RungeKuttaStepIsTheClassicalFourStageScheme)
{
    const DynamicModel model(cf1());
    const DynamicState s{kPoses[1], kRates[0]};
    const ActuatorVector tau(20.0, 30.0, -50.0, 140.0);
    const double dt = 1e-3;
    auto f = [&](const Pose& x, const Pose& v) {
        return model.forwardDynamics({x, v}, tau, {}, FrictionLaw::Smooth).poseAcceleration;
    };
    const Pose k1v = s.poseRate, k1a = f(s.pose, k1v);
    const Pose k2v = s.poseRate + 0.5 * dt * k1a, k2a = f(s.pose + 0.5 * dt * k1v, k2v);
    const Pose k3v = s.poseRate + 0.5 * dt * k2a, k3a = f(s.pose + 0.5 * dt * k2v, k3v);
    const Pose k4v = s.poseRate + dt * k3a, k4a = f(s.pose + dt * k3v, k4v);
    const DynamicState next = model.rungeKuttaStep(s, tau, {}, FrictionLaw::Smooth, dt);
    EXPECT_LT((next.pose - (s.pose + dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v))).norm(), 1e-15);
    EXPECT_LT(
        (next.poseRate - (s.poseRate + dt / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a))).norm(), 1e-13);
}

TEST(DynamicModel, FrictionlessMotionConservesEnergy)
{
    // Held by springs at the actuators around a feasible pose (tau = G(q0) - K (q - q0),
    // conservative, re-evaluated at every stage), started with some velocity, 10 s of RK4 at 1 kHz:
    // the energy E = T + U + 0.5 (q - q0)^T K (q - q0) - G(q0) . (q - q0) must stay put.
    DynamicModel model(cf1());
    model.setPayload(boot());
    const Pose x0(0.02, 0.70, 0.03, 0.02);
    const ActuatorVector q0 = actuatorLengths(model.geometry(), x0);
    const ActuatorVector hold = model.gravity(x0);
    const ActuatorVector stiffness(3000.0, 3000.0, 3000.0, 30000.0);
    auto tau = [&](const Pose& x) -> ActuatorVector {
        return hold - stiffness.cwiseProduct(actuatorLengths(model.geometry(), x) - q0);
    };
    auto energy = [&](const DynamicState& s) {
        const ActuatorVector dq = actuatorLengths(model.geometry(), s.pose) - q0;
        return model.kineticEnergy(s.pose, s.poseRate) + model.potentialEnergy(s.pose) +
            0.5 * dq.dot(stiffness.cwiseProduct(dq)) - hold.dot(dq);
    };
    auto f = [&](const Pose& x, const Pose& v) {
        return model.forwardDynamics({x, v}, tau(x), {}, FrictionLaw::None).poseAcceleration;
    };
    DynamicState s{x0, poseRateOf(model, x0, ActuatorVector(0.03, -0.02, 0.025, 0.01))};
    const double e0 = energy(s);
    const double kinetic0 = model.kineticEnergy(s.pose, s.poseRate);
    const double dt = 1e-3;
    double drift = 0.0;
    double maxExcursion = 0.0;
    for (int k = 0; k < 10000; ++k) {
        const Pose& x = s.pose;
        const Pose& v = s.poseRate;
        const Pose a1 = f(x, v);
        const Pose v2 = v + 0.5 * dt * a1, a2 = f(x + 0.5 * dt * v, v2);
        const Pose v3 = v + 0.5 * dt * a2, a3 = f(x + 0.5 * dt * v2, v3);
        const Pose v4 = v + dt * a3, a4 = f(x + dt * v3, v4);
        s.pose = x + dt / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        s.poseRate = v + dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        drift = std::max(drift, std::abs(energy(s) - e0));
        maxExcursion = std::max(
            maxExcursion, (actuatorLengths(model.geometry(), s.pose) - q0).cwiseAbs().maxCoeff());
    }
    ASSERT_TRUE(s.pose.allFinite());
    EXPECT_GT(maxExcursion, 1e-3); // it really moved
    EXPECT_LT(maxExcursion, 0.05); // and stayed near q0
    // Relative to the energy that is exchanged (the initial kinetic energy), a strict measure.
    std::ostringstream measured;
    measured << std::scientific << drift / kinetic0 << " of the kinetic energy, "
             << drift / std::abs(e0) << " of E0";
    RecordProperty("energy_drift", measured.str());
    EXPECT_LT(drift / kinetic0, 1e-6)
        << "drift " << drift << " J of " << kinetic0 << " J kinetic, E0 " << e0 << " J";
}

TEST(DynamicModel, EvaluationsDoNotAllocate)
{
    DynamicModel model(cf1());
    const Pose x(0.02, 0.7, 0.05, 0.02);
    const Pose xDot(0.01, -0.02, 0.03, 0.01);
    PlatformWrench wrench;
    wrench.force = Eigen::Vector3d(1.0, 2.0, -3.0);
    const ActuatorVector tau(20.0, 30.0, -50.0, 140.0);
    genu::test::AllocationGuard guard;
    model.setPayload(boot());
    const DynamicTerms t = model.terms(x, xDot);
    const Eigen::Matrix4d m = model.massMatrix(x);
    const ActuatorVector g = model.gravity(x);
    const ActuatorVector friction = model.frictionForces(t.qDot, FrictionLaw::Smooth);
    const ActuatorVector external = model.externalForces(x, wrench);
    const double energy = model.kineticEnergy(x, xDot) + model.potentialEnergy(x);
    const ForwardDynamicsResult a =
        model.forwardDynamics({x, xDot}, tau, wrench, FrictionLaw::Smooth);
    const DynamicState next =
        model.rungeKuttaStep({x, xDot}, tau, wrench, FrictionLaw::Smooth, 1e-3);
    model.clearPayload();
    EXPECT_EQ(guard.allocations(), 0u);
    EXPECT_TRUE(t.massMatrix.allFinite() && m.allFinite() && g.allFinite() &&
        friction.allFinite() && external.allFinite() && std::isfinite(energy) &&
        a.qDDot.allFinite() && next.pose.allFinite());
}

} // namespace
