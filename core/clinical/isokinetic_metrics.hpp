#pragma once

// What an isokinetic exercise measured (docs/active-exercises.md, "Isokinetic"), as a dynamometer
// reports it from its load range: the ticks where the reference has moved the platform's centre at
// the set speed for kSettleSeconds or longer (the acceleration into the set speed and its first
// overshoot left out, as a dynamometer's windowing leaves them out), per repetition: how many,
// the platform's measured centre speed over them, the peak effort along the path (smoothed as
// EffortMetrics' peaks are, over every tick where the force along the path is defined), the path
// time of the peak and the patient's work.
// Thread: real-time (no alloc, no lock, no throw), fixed storage.

#include "core/clinical/effort_metrics.hpp"

#include <array>
#include <cstdint>

namespace genu::clinical {

struct IsokineticRepetition {
    bool seen = false;
    std::uint64_t ticks = 0;
    double speedSum = 0.0;      // m/s, of the measured centre speeds
    double peakN = 0.0;         // the largest smoothed force along the path (with the motion)
    double peakPathTimeS = 0.0; // s of path time where it was
    double workJ = 0.0;
    double meanSpeed() const noexcept
    {
        return ticks > 0 ? speedSum / static_cast<double>(ticks) : 0.0;
    }
};

class IsokineticMetrics {
public:
    static constexpr int kMaxRepetitions = 32;
    static constexpr double kSettleSeconds = 0.5;
    static constexpr double kAtSpeedShare = 0.98; // of the set speed: at it
    // The peaks are smoothed as every effort peak is.
    static constexpr double kPeakSmoothingSeconds = EffortMetrics::kPeakSmoothingSeconds;

    // setSpeed: m/s of the platform's centre (> 0).
    explicit IsokineticMetrics(double setSpeed = 0.0) noexcept : setSpeed_(setSpeed) { }

    // One tick: the reference's centre speed and the measured one (m/s), the force along the
    // path (N) when defined, over dt (s), in repetition (from 0; beyond the last counted in it)
    // at pathTime (s).
    void add(double referenceSpeed, double measuredSpeed, bool effortDefined, double alongPathN,
        double dt, int repetition, double pathTime) noexcept;

    double setSpeed() const noexcept { return setSpeed_; }
    std::uint64_t ticks() const noexcept { return ticks_; }
    double seconds() const noexcept { return seconds_; } // of load range
    double meanSpeed() const noexcept
    {
        return ticks_ > 0 ? speedSum_ / static_cast<double>(ticks_) : 0.0;
    }
    double peakN() const noexcept { return peak_; }
    const std::array<IsokineticRepetition, kMaxRepetitions>& repetitions() const noexcept
    {
        return repetitions_;
    }

private:
    double setSpeed_ = 0.0;
    double atSpeedFor_ = 0.0; // s the reference has run at the set speed
    double smoothed_ = 0.0;
    bool haveSmoothed_ = false;
    std::uint64_t ticks_ = 0;
    double seconds_ = 0.0;
    double speedSum_ = 0.0;
    double peak_ = 0.0;
    std::array<IsokineticRepetition, kMaxRepetitions> repetitions_{};
};

} // namespace genu::clinical
