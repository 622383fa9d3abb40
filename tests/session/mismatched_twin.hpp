#pragma once

// Twins whose plant is 20-30 % off what the controller believes, and the belief a lab would then
// commission on them (`genu-cli identify --twin --write-robot`): the mismatch the leg-mass and the
// effort targets are measured under (docs/leg-mass.md, docs/active-exercises.md).

#include "core/model/robot_description_loader.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

namespace genu::test {

// The built-in robot with every body's mass (and inertia) and every friction coefficient scaled by
// 1 +- (20..30 %), signs at random.
inline model::RobotDescription mismatchedTwin(std::uint64_t seed)
{
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> size(0.2, 0.3);
    std::bernoulli_distribution sign(0.5);
    const auto factor = [&] { return 1.0 + (sign(random) ? 1.0 : -1.0) * size(random); };
    model::RobotDescription twin = model::defaultRobotDescription();
    for (model::InertialBody& body : twin.bodies) {
        const double s = factor();
        body.mass *= s;
        body.inertia *= s;
    }
    for (model::Friction& f : twin.friction) {
        f.coulomb *= factor();
        f.viscous *= factor();
    }
    twin.name += " (mismatched twin, seed " + std::to_string(seed) + ")";
    return twin;
}

// The belief identified on a twin, as `genu-cli identify --twin --write-robot` writes it (the
// files go to twinPath and robotPath).
inline model::RobotDescription identifiedOn(
    const model::RobotDescription& twin, const std::string& twinPath, const std::string& robotPath)
{
    writeTextFile(twinPath, model::robotDescriptionToJson(twin));
    const ProcessResult r = runCli({"identify", "--twin", twinPath, "--write-robot", robotPath});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return model::parseRobotDescription(readTextFile(robotPath));
}

} // namespace genu::test
