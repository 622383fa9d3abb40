#include "app/session/twin_settings.hpp"

#include <algorithm>

namespace genu::session {

namespace {

// An active patient's scripted effort on the twin: a push along the tibia every period.
constexpr double kEffortPeriodS = 12.0;
constexpr double kEffortDurationS = 4.0;
constexpr double kEffortRampS = 1.0;
constexpr double kEffortForceN = 15.0;
// Twin time before the path starts: the transfer from where the twin rests to the path's start.
constexpr double kTransferAllowanceS = 2.0;

} // namespace

hardware::SimRobotSettings twinSettings(const SessionPreparation& p, double rateHz)
{
    hardware::SimRobotSettings twin;
    twin.truth = p.truth;
    twin.physicsRateHz = std::max(1000.0, rateHz);
    twin.integrator = hardware::SimIntegrator::Heun;
    twin.initialPose = p.plan.trajectory.startPose();
    twin.legPresent = p.legMassKg > 0.0;
    clinical::LegModel twinLeg = p.legModel;
    twinLeg.centreOfMass = p.legCentreOfMass;
    twin.leg = clinical::legBody(twinLeg, p.legMassKg);
    if (p.plan.mode == trajectory::ExerciseMode::Active) {
        // The patient relaxes while the leg is weighed (stage 0) and works in the exercise.
        const double horizon = p.plan.trajectory.duration() + 60.0;
        const double relaxed = p.weighingEnd + kTransferAllowanceS;
        for (double t = relaxed + kEffortPeriodS; t < horizon; t += kEffortPeriodS) {
            hardware::ScriptedWrench effort;
            effort.start = t;
            effort.duration = kEffortDurationS;
            effort.rampSeconds = kEffortRampS;
            effort.wrench.force = Eigen::Vector3d(kEffortForceN, 0.0, 0.0);
            effort.wrench.point = p.legModel.centreOfMass;
            twin.voluntary.push_back(effort);
        }
    }
    return twin;
}

} // namespace genu::session
