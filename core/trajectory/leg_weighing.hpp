#pragma once

// A short passive phase that weighs the leg (docs/leg-mass.md) before a protocol whose own first
// stage cannot: a clinical test that only moves a few millimetres at a few millimetres per second
// (Lachman), or a rotation that leaves the central limb, which carries most of the leg's weight,
// standing still (tibial rotation). The platform rises and sinks `rise` along z from the path's
// start pose `cycles` times, at the given speed, every actuator out of its friction zone for most
// of the way; it belongs to stage 0 (the warm-up or set-up), where the session weighs the leg.

#include "core/trajectory/motion_profile.hpp"

namespace genu::trajectory {

struct LegWeighingOptions {
    double rise = 0.020; // m
    int cycles = 2;
    // Half the clinical 20 mm/s: the minimum-jerk moves then accelerate at 8 mm/s^2, so that the
    // drives' 500 kg of reflected inertia on the central limb push less than 5 N (the estimator
    // takes that push out, and a faster move leaves more of it in the residual).
    SpeedLimits speed{0.010, 1.0 * kDegree};
    double restSeconds = 0.5; // at the bottom before the protocol's own path
};

// The weighing phase followed by `path`. Throws std::invalid_argument for an empty path or bad
// options.
Trajectory withLegWeighing(const Trajectory& path, const LegWeighingOptions& options = {});

// Seconds from the path's start to the end of its stage 0 (the whole path when it has no other
// stage).
double firstStageEnd(const Trajectory& path) noexcept;

} // namespace genu::trajectory
