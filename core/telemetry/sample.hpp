#pragma once

#include <array>
#include <cstdint>
#include <type_traits>

namespace genu::telemetry {

// Most parameters an online estimator may estimate (EP = 1..8).
inline constexpr int kMaxEstimated = 8;

// Bits of Sample::flags.
enum SampleFlag : std::uint32_t {
    kFlagSaturated = 1u << 0,      // a drive command was clamped
    kFlagLimitWarning = 1u << 1,   // close to a stroke, cone or singularity limit
    kFlagHold = 1u << 2,           // holding (pause, stop, payload change)
    kFlagFault = 1u << 3,          // a fault is latched
    kFlagDeadlineMissed = 1u << 4, // this tick started late
    kFlagLearning = 1u << 5, // the estimator learned from this tick (normal running, unclamped)
    kFlagWeighing = 1u << 6, // the tick belongs to the session's weighing phase (docs/leg-mass.md)
    kFlagEffortAlongPath = 1u << 7, // effortAlongPath is defined (the platform's centre moves)
    kFlagBrakes = 1u << 8, // the brakes hold the platform (a hold's standstill, or the drives off)
};

// One control tick, as the worker publishes it to the GUI and to the recorder (architecture.md,
// "the path of one sample"). Trivially copyable: it crosses threads by value through SPSC rings.
struct Sample {
    std::uint64_t tick = 0;
    double t = 0.0;                               // s since the session started
    std::array<double, 4> qRef{};                 // reference actuator lengths (m)
    std::array<double, 4> q{};                    // measured actuator lengths (m)
    std::array<double, 4> qDot{};                 // actuator velocities (m/s)
    std::array<double, 4> e{};                    // tracking error q - q_ref (m)
    std::array<double, 4> tau{};                  // commanded actuator forces (N)
    std::array<double, 4> pose{};                 // measured pose (x_m, z_m, theta, psi)
    std::array<double, kMaxEstimated> thetaHat{}; // estimate (first estimatedCount entries)
    std::array<double, kMaxEstimated> sigma{};    // its standard deviation, 0 where none exists
    // The patient's effort (control::PatientEffort): the generalized force on the platform
    // (N, N, N m, N m in x, z, theta, psi) and along the path at its centre (N, with its sigma).
    std::array<double, 4> effort{};
    double effortAlongPath = 0.0;
    double effortAlongPathSigma = 0.0;
    std::int32_t estimatedCount = 0; // EP
    std::int32_t stage = 0;          // protocol stage index
    std::uint32_t flags = 0;         // SampleFlag bits
};

static_assert(std::is_trivially_copyable_v<Sample>);

} // namespace genu::telemetry
