#pragma once

// The paper's metrics (section 4; algorithms.md, "Metrics"), accumulated tick by tick so that a
// 580 s run needs no stored history:
//   MAE = (1/n) sum |x_k|,  std = sqrt((1/n) sum (x_k - mean)^2)  (population, Welford's update),
//   RV  = (1/n) sum_{k=2..n} |x_k - x_{k-1}|  (relative variation of a signal: of the control
//   action
//         tau_j in N, of the estimate of Phi_1 in kg).

#include <cstdint>

namespace genu::metrics {

// Mean absolute value, mean and standard deviation of a signal (e.g. the tracking error e_j).
class SignalStatistics {
public:
    void add(double x) noexcept;
    std::uint64_t count() const noexcept { return n_; }
    // 0 for an empty signal.
    double meanAbsolute() const noexcept;
    double mean() const noexcept { return mean_; }
    double standardDeviation() const noexcept;

private:
    std::uint64_t n_ = 0;
    double sumAbsolute_ = 0.0;
    double mean_ = 0.0;
    double m2_ = 0.0; // sum of squared deviations from the running mean
};

// RV: the mean absolute change from one sample to the next, over the n samples given.
class VariationStatistics {
public:
    void add(double x) noexcept;
    std::uint64_t count() const noexcept { return n_; }
    // 0 for fewer than two samples.
    double relativeVariation() const noexcept;

private:
    std::uint64_t n_ = 0;
    double previous_ = 0.0;
    double sumChange_ = 0.0;
};

} // namespace genu::metrics
