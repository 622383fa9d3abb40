#include "core/control/patient_effort.hpp"

#include "core/model/friction_model.hpp"

#include <cmath>

namespace genu::control {

namespace {

// An actuator whose length changes by less than this per metre of the centre's path carries too
// little of the motion for its friction zone to matter along it.
constexpr double kZoneShareMax = 0.1;

} // namespace

bool pathShare(const Eigen::Matrix4d& jacobian, const Eigen::Vector4d& poseRate,
    Eigen::Vector4d& share) noexcept
{
    const double speed = std::hypot(poseRate[0], poseRate[1]);
    if (!(speed > kAlongPathMinimumSpeed)) {
        share.setZero();
        return false;
    }
    share = jacobian * poseRate / speed;
    return share.allFinite();
}

void estimatePatientEffort(
    const ControlSettings& settings, const PatientEffortInput& in, PatientEffort& out) noexcept
{
    const Eigen::Index ep = in.theta.size();
    if (in.K_E.cols() != ep || in.thetaSigma.size() != ep) {
        out = PatientEffort{};
        return;
    }
    out.actuators = in.K_E * in.theta + in.G_NE +
        model::frictionForce(settings.friction, in.qDot, settings.frictionLaw) + in.inertialForce -
        in.tauApplied;
    Eigen::Vector4d variance;
    for (int i = 0; i < model::kActuatorCount; ++i) {
        const model::Friction& f = settings.friction[static_cast<std::size_t>(i)];
        double v = f.coulombUncertainty * f.coulombUncertainty +
            f.viscousUncertainty * in.qDot[i] * f.viscousUncertainty * in.qDot[i];
        for (Eigen::Index j = 0; j < ep; ++j) {
            const double s = in.K_E(i, j) * in.thetaSigma[j];
            v += s * s;
        }
        if (std::abs(in.qDot[i]) < settings.frictionZoneSpeed) {
            v += f.coulomb * f.coulomb / 3.0; // sticking: anything within +/- Fc
        }
        variance[i] = v;
    }
    out.actuatorsSigma = variance.cwiseSqrt();
    out.platform = in.jacobian.transpose() * out.actuators;
    out.platformSigma = (in.jacobian.cwiseAbs2().transpose() * variance).cwiseSqrt();
    Eigen::Vector4d share;
    out.alongPathValid = pathShare(in.jacobian, in.poseRate, share) && out.actuators.allFinite();
    for (int i = 0; i < model::kActuatorCount && out.alongPathValid; ++i) {
        // An actuator that carries the motion but turns (the friction zone) reads its friction's
        // flip as effort: along the path nothing is said there.
        if (std::abs(share[i]) > kZoneShareMax &&
            std::abs(in.qDot[i]) < settings.frictionZoneSpeed) {
            out.alongPathValid = false;
        }
    }
    if (out.alongPathValid) {
        out.alongPath = out.actuators.dot(share);
        out.alongPathSigma = std::sqrt(share.cwiseAbs2().dot(variance));
    } else {
        out.alongPath = out.alongPathSigma = 0.0;
    }
}

} // namespace genu::control
