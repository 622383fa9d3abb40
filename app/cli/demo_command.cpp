// genu-cli demo: the headless demonstration `make run` shows until the GUI exists.
#include "app/cli/command.hpp"

#include "core/model/inverse_kinematics.hpp"
#include "core/model/robot_description.hpp"

#include <cmath>
#include <cstdio>

namespace genu::cli {

namespace {

int runDemo(const Arguments&)
{
    model::GeometryParameters p;
    p.baseRadius = {0.4, 0.4, 0.4};
    p.centralOffset = 0.15;
    p.beta2 = M_PI / 2;
    p.beta3 = M_PI / 4;
    p.platformRadius = {0.3, 0.3, 0.3};
    p.alpha2 = 50.0 * M_PI / 180.0;
    p.alpha3 = M_PI / 2;
    const model::Geometry g = model::geometryFromParameters(p);
    std::printf("Genu: 3UPS+RPU knee robot, configuration CF1 (inverse kinematics)\n\n");
    std::printf("%9s %9s %9s %9s | %9s %9s %9s %9s\n", "x_m", "z_m", "theta", "psi", "q13", "q23", "q33", "q42");
    const model::Pose poses[] = {{0.0, 0.70, 0.0, 0.0}, {0.029390, 0.608390, 0.082380, 0.025656}, {-0.1, 0.75, 0.1, -0.1}};
    for (const model::Pose& x : poses) {
        const model::ActuatorVector q = model::actuatorLengths(g, x);
        std::printf("%9.5f %9.5f %9.5f %9.5f | %9.6f %9.6f %9.6f %9.6f\n", x[0], x[1], x[2], x[3], q[0], q[1], q[2], q[3]);
    }
    return 0;
}

} // namespace

Command demoCommand()
{
    return {{"demo", "a short headless demonstration of the robot model", {}}, runDemo};
}

} // namespace genu::cli
