#pragma once

// The motion a session achieved, measured on its samples' measured pose (clinical.md "Trends":
// range of motion, laxity). One definition for both users: the session runner accumulates it tick
// by tick and stores it in the session's summary; the patient history measures it from the recorded
// samples of sessions whose summary predates it.
//   range of motion: per pose coordinate (x_m, z_m, theta_rad, psi_rad), the largest minus the
//     smallest value over every sample;
//   Lachman anterior displacement (m): the largest x-z distance of the measured pose from the pose
//   of
//     the first sample of the test stage, over the samples of that stage (the test moves the
//     platform along the anterior direction only, in the x-z plane).

#include "core/telemetry/sample.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace genu::clinical {

// The stage of a Lachman test that pulls the tibia forward (0 set-up, 1 test, 2 back to neutral).
inline constexpr std::int32_t kLachmanTestStage = 1;

class MotionMetrics {
public:
    // Thread: real-time (no alloc, no lock, no throw).
    void add(const telemetry::Sample& sample) noexcept;

    std::size_t sampleCount() const noexcept { return count_; }
    // Peak to peak of the measured pose (x m, z m, theta rad, psi rad); none before the first
    // sample.
    std::optional<std::array<double, 4>> rangeOfMotion() const noexcept;
    // The anterior displacement reached in the test stage (m); none when no sample was in it.
    std::optional<double> lachmanDisplacement() const noexcept;

private:
    std::size_t count_ = 0;
    std::array<double, 4> low_{};
    std::array<double, 4> high_{};
    bool testStarted_ = false;
    std::array<double, 2> testStart_{}; // x, z of the test stage's first sample (m)
    double displacement_ = 0.0;         // m
};

// The metrics of SAMPLES, oldest first.
MotionMetrics motionMetricsOf(std::span<const telemetry::Sample> samples) noexcept;

} // namespace genu::clinical
