// The sensorless patient effort (core/control/patient_effort.hpp): the force the model leaves
// unexplained, at the actuators, on the platform and along the path, with its band.

#include "core/control/patient_effort.hpp"
#include "core/model/actuator_jacobian.hpp"
#include "core/model/dynamic_model.hpp"
#include "core/model/friction_model.hpp"
#include "core/model/robot_description_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace genu;

struct Rig {
    model::RobotDescription d = model::defaultRobotDescription();
    control::ControlSettings settings = control::controlSettingsFromDescription(d, d.paperGains);
    model::DynamicModel dynamics{d};
    model::Pose pose = d.homePose;
    control::PatientEffortInput in;

    Rig()
    {
        in.K_E.resize(4, 2);
        in.K_E << 9.8, 0.5, 9.7, -0.4, 9.6, 0.3, 9.9, 0.0;
        in.theta.resize(2);
        in.theta << 4.5, 0.3;
        in.thetaSigma.setZero(2);
        in.G_NE << 120.0, 118.0, 121.0, 240.0;
        in.qDot << 0.012, -0.008, 0.015, 0.02;
        in.inertialForce << 0.4, -0.2, 0.1, 3.0;
        in.jacobian = model::actuatorJacobian(d.geometry, pose);
    }

    // The drives' force when the patient adds tauPatient at the actuators and the model is exact.
    void patientAdds(const Eigen::Vector4d& tauPatient)
    {
        in.tauApplied = in.K_E * in.theta + in.G_NE +
            model::frictionForce(settings.friction, in.qDot, settings.frictionLaw) +
            in.inertialForce - tauPatient;
    }
};

TEST(PatientEffort, IsTheForceTheModelLeavesUnexplainedAndTheWrenchItCameFrom)
{
    Rig rig;
    // 30 N forwards and 10 N up at the platform's origin, and 2 N m about the flexion axis.
    model::PlatformWrench push;
    push.force = Eigen::Vector3d(30.0, 0.0, 10.0);
    push.torque = Eigen::Vector3d(0.0, 2.0, 0.0);
    const Eigen::Vector4d tauPatient = rig.dynamics.externalForces(rig.pose, push);
    rig.patientAdds(tauPatient);
    control::PatientEffort e;
    control::estimatePatientEffort(rig.settings, rig.in, e);
    EXPECT_LT((e.actuators - tauPatient).cwiseAbs().maxCoeff(), 1e-9);
    // J^T of the actuators' forces is the wrench's generalized force: the force itself along x
    // and z at the origin of the platform.
    EXPECT_NEAR(e.platform[0], 30.0, 1e-6);
    EXPECT_NEAR(e.platform[1], 10.0, 1e-6);
    EXPECT_NEAR(e.platform[2], 2.0, 1e-6) << e.platform.transpose();
    // Along a path that moves the centre forwards at 20 mm/s: the forward push helps it.
    rig.in.poseRate << 0.02, 0.0, 0.0, 0.0;
    control::estimatePatientEffort(rig.settings, rig.in, e);
    ASSERT_TRUE(e.alongPathValid);
    EXPECT_NEAR(e.alongPath, 30.0, 1e-6);
    // Backwards along it, the same push resists.
    rig.in.poseRate << -0.02, 0.0, 0.0, 0.0;
    control::estimatePatientEffort(rig.settings, rig.in, e);
    EXPECT_NEAR(e.alongPath, -30.0, 1e-6);
    // An actuator that carries the motion but turns (slower than the friction zone's speed) reads
    // its friction's flip as effort: nothing is said along the path then.
    const double turning = rig.in.qDot[0];
    rig.in.qDot[0] = 0.001;
    rig.patientAdds(tauPatient);
    control::estimatePatientEffort(rig.settings, rig.in, e);
    EXPECT_FALSE(e.alongPathValid);
    rig.in.qDot[0] = turning;
    rig.patientAdds(tauPatient);
    // A rotation in place moves no centre: no force along the path.
    rig.in.poseRate << 0.0, 0.0, 0.2, 0.0;
    control::estimatePatientEffort(rig.settings, rig.in, e);
    EXPECT_FALSE(e.alongPathValid);
    EXPECT_EQ(e.alongPath, 0.0);
}

TEST(PatientEffort, ItsBandHoldsTheFrictionModelsTheEstimatesAndTheFrictionZonesUncertainty)
{
    Rig rig;
    for (std::size_t i = 0; i < 4; ++i) {
        rig.settings.friction[i].coulombUncertainty = 0.5;
        rig.settings.friction[i].viscousUncertainty = 10.0;
    }
    rig.in.thetaSigma << 0.1, 0.0;
    rig.patientAdds(Eigen::Vector4d::Zero());
    rig.in.poseRate << 0.02, 0.0, 0.0, 0.0;
    control::PatientEffort e;
    control::estimatePatientEffort(rig.settings, rig.in, e);
    EXPECT_LT(e.actuators.cwiseAbs().maxCoeff(), 1e-9); // a relaxed patient: no effort
    for (int i = 0; i < 4; ++i) {
        const double expected = std::sqrt(
            0.25 + std::pow(10.0 * rig.in.qDot[i], 2) + std::pow(rig.in.K_E(i, 0) * 0.1, 2));
        EXPECT_NEAR(e.actuatorsSigma[i], expected, 1e-12) << i;
    }
    const Eigen::Vector4d share = rig.in.jacobian * rig.in.poseRate / 0.02;
    EXPECT_NEAR(
        e.alongPathSigma, std::sqrt(share.cwiseAbs2().dot(e.actuatorsSigma.cwiseAbs2())), 1e-12);
    for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(e.platformSigma[k],
            std::sqrt(rig.in.jacobian.col(k).cwiseAbs2().dot(e.actuatorsSigma.cwiseAbs2())), 1e-12);
    }
    // An actuator that sticks (slower than the friction zone's speed) may hold any friction within
    // +/- Fc: its share of the band grows by Fc / sqrt(3).
    const double before = e.actuatorsSigma[1];
    rig.in.qDot[1] = 0.001;
    rig.patientAdds(Eigen::Vector4d::Zero());
    control::estimatePatientEffort(rig.settings, rig.in, e);
    const double fc = rig.settings.friction[1].coulomb;
    EXPECT_GT(e.actuatorsSigma[1], before);
    EXPECT_NEAR(e.actuatorsSigma[1],
        std::sqrt(
            0.25 + std::pow(10.0 * 0.001, 2) + std::pow(rig.in.K_E(1, 0) * 0.1, 2) + fc * fc / 3.0),
        1e-12);
}

} // namespace
