#pragma once

// What the patient did in an active exercise, from the sensorless effort along the path
// (control::PatientEffort, docs/active-exercises.md), per repetition as a dynamometer reports it:
// the largest force helping the motion and resisting it, and the patient's work (the force along
// the path times the centre's speed, integrated: > 0 the patient drove the motion, < 0 the robot
// drove it against the patient). Only ticks where the force along the path is defined count. The
// peaks are of the force smoothed over kPeakSmoothingSeconds (exponentially), as a dynamometer's
// are of its filtered torque: one tick's estimate at a turn of the stroke is no peak effort.
// Thread: real-time (no alloc, no lock, no throw), fixed storage.

#include <array>
#include <cstdint>

namespace genu::clinical {

struct RepetitionEffort {
    bool seen = false;
    std::uint64_t ticks = 0;
    double peakAssistingN = 0.0; // >= 0
    double peakResistingN = 0.0; // >= 0, the largest force against the motion
    double workJ = 0.0;
};

class EffortMetrics {
public:
    static constexpr int kMaxRepetitions = 32;
    static constexpr double kPeakSmoothingSeconds = 0.1;

    // One tick: the force along the path (N) with its sigma, the centre's speed (m/s) over dt (s),
    // in repetition (from 0; beyond kMaxRepetitions - 1 counted in the last one).
    void add(double alongPathN, double sigmaN, double speedMps, double dt, int repetition) noexcept;

    std::uint64_t ticks() const noexcept { return ticks_; }
    double meanN() const noexcept { return ticks_ > 0 ? sum_ / static_cast<double>(ticks_) : 0.0; }
    // The mean of the ticks' 95 % bands (1.96 sigma).
    double meanBandN() const noexcept
    {
        return ticks_ > 0 ? 1.96 * sigmaSum_ / static_cast<double>(ticks_) : 0.0;
    }
    double peakAssistingN() const noexcept { return peakAssisting_; }
    double peakResistingN() const noexcept { return peakResisting_; }
    double workJ() const noexcept { return work_; }
    const std::array<RepetitionEffort, kMaxRepetitions>& repetitions() const noexcept
    {
        return repetitions_;
    }

private:
    std::uint64_t ticks_ = 0;
    double sum_ = 0.0;
    double sigmaSum_ = 0.0;
    double peakAssisting_ = 0.0;
    double peakResisting_ = 0.0;
    double work_ = 0.0;
    double smoothed_ = 0.0;
    bool haveSmoothed_ = false;
    std::array<RepetitionEffort, kMaxRepetitions> repetitions_{};
};

} // namespace genu::clinical
