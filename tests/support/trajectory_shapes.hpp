#pragma once

// Poses along paths shaped like the lab's nine knee-rehabilitation identification trajectories of
// CF1 (robot-model.md, "Trajectories"): x translation; coupled x and theta; z translation (twice);
// psi; flexion-like arcs in x-z; an arc with theta and psi linear in x; psi at another pose.
// Generated here so that tests that need rich excitation (e.g. the rank of the stacked gravity
// regressor) run without the lab's files.

#include "core/model/coordinates.hpp"

#include <cmath>
#include <vector>

namespace genu::test {

// samplesPerPath poses on each of the nine paths, all within CF1's strokes and away from the Type
// II singularity (|det J| > 0.015).
inline std::vector<genu::model::Pose> trrLikePoses(int samplesPerPath)
{
    using genu::model::Pose;
    std::vector<Pose> poses;
    auto add = [&](auto&& pose) {
        for (int k = 0; k < samplesPerPath; ++k) {
            const double s =
                samplesPerPath > 1 ? static_cast<double>(k) / (samplesPerPath - 1) : 0.5;
            poses.push_back(pose(2.0 * s - 1.0)); // s in [-1, 1]
        }
    };
    add([](double s) { return Pose(0.15 * s, 0.70, 0.0, 0.0); });         // TRR1: x
    add([](double s) { return Pose(0.10 * s, 0.70, 0.15 * s, 0.0); });    // TRR2: x and theta
    add([](double s) { return Pose(0.0, 0.715 + 0.06 * s, 0.0, 0.0); });  // TRR3: z
    add([](double s) { return Pose(0.05, 0.72 + 0.05 * s, 0.05, 0.0); }); // TRR4: z, other x
    add([](double s) { return Pose(0.0, 0.70, 0.0, 0.15 * s); });         // TRR5: psi
    const double legLength = 0.55;
    for (double centreX : {0.02, 0.05}) { // TRR6, TRR7: knee arcs
        add([=](double s) {
            const double phi = 0.2 * s;
            return Pose(
                centreX + legLength * std::sin(phi), 1.26 - legLength * std::cos(phi), phi, 0.0);
        });
    }
    add([](double s) { return Pose(0.10 * s, 0.71 + 0.02 * s * s, 0.12 * s, 0.15 * s); }); // TRR8
    add([](double s) { return Pose(-0.05, 0.75, -0.05, 0.12 * s); }); // TRR9: psi
    return poses;
}

} // namespace genu::test
