// genu-cli demo: the headless demonstration `make run` shows until the GUI exists: the robot model
// at a few poses, then the controller estimating the load on the platform on the digital twin.
#include "app/cli/command.hpp"

#include "core/model/actuator_jacobian.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/model/singularity.hpp"
#include "hardware/paper_experiment.hpp"

#include <cmath>
#include <cstdio>

namespace genu::cli {

namespace {

constexpr double kDegree = M_PI / 180.0;

void showModel(const model::RobotDescription& robot)
{
    std::printf(
        "The robot: %s, configuration %s\n\n", robot.name.c_str(), robot.configuration.c_str());
    std::printf("%8s %7s %7s %7s | %8s %8s %8s %8s | %7s %7s | %24s\n", "x_m", "z_m", "theta",
        "psi", "q13", "q23", "q33", "q42", "det J", "OTS min", "holding forces G (N)");
    const model::GravityParameters phi = model::gravityParameters(robot.bodies);
    const model::Pose poses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656},
        {-0.10, 0.75, 5.0 * kDegree, -5.0 * kDegree}, {0.0, 0.70, 0.0, 9.0 * kDegree}};
    for (const model::Pose& x : poses) {
        const model::ActuatorVector q = model::actuatorLengths(robot.geometry, x);
        const model::SingularityIndices s =
            model::singularityIndices(robot.geometry, robot.limits, x);
        const model::ActuatorVector g = model::gravityForces(robot.geometry, phi, x);
        std::printf("%8.4f %7.4f %6.1f° %6.1f° | %8.5f %8.5f %8.5f %8.5f | %7.4f %6.2f° | %5.1f "
                    "%5.1f %5.1f %6.1f%s\n",
            x[0], x[1], x[2] / kDegree, x[3] / kDegree, q[0], q[1], q[2], q[3], s.determinant,
            s.otsAngleSmallest / kDegree, g[0], g[1], g[2], g[3],
            s.singular ? "  near-singular" : "");
    }
}

void showEstimation(hardware::ExperimentController controller)
{
    hardware::ExperimentOptions options = hardware::defaultExperimentOptions();
    options.controller = controller;
    // A shortened payload experiment: five stages, a payload of 25 kg then 15 kg placed and
    // removed.
    options.scenario.exerciseDuration = 40.0;
    options.scenario.holdDuration = 10.0;
    const hardware::ExperimentResult r = hardware::runPaperExperiment(options);
    std::printf("\n%s on the digital twin (%.0f s simulated in %.2f s):\n",
        hardware::experimentControllerName(controller), r.simulatedSeconds, r.wallSeconds);
    std::printf("  %5s %10s %20s %22s %18s\n", "stage", "payload", "true mass Phi_1",
        "estimate error (MAE)", "tracking MAE q23");
    for (const hardware::StageResult& s : r.stages) {
        std::printf("  %5d %7.1f kg %17.2f kg %19.2f kg %15.3f mm\n", s.index, s.payloadKg,
            s.phi1True, s.phi1Mae, s.maeMm[1]);
    }
    if (!r.completed) {
        std::printf("  stopped by the safety supervisor: %s\n", r.fault.c_str());
    }
}

int runDemo(const Arguments&)
{
    showModel(model::defaultRobotDescription());
    showEstimation(hardware::ExperimentController::PdG);
    showEstimation(hardware::ExperimentController::RecursiveLeastSquares);
    std::printf("\nMore: genu-cli --help; genu-cli experiment --scenario paper-payload "
                "--controller wls --json\n");
    return 0;
}

} // namespace

Command demoCommand()
{
    return {{"demo",
                "a short headless demonstration: the robot model, and the leg-mass estimate on the "
                "twin",
                {}},
        runDemo};
}

} // namespace genu::cli
