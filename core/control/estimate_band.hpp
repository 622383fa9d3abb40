#pragma once

// The standard deviations behind the 95 % band of an estimate (theta +/- 1.96 sigma), from the data
// the estimate was fitted to, shared by WLS (sums over its window) and RLS (the same sums weighted
// by its forgetting factor):
//   sigma_j^2 = s^2 (1 + rho) / (1 - rho) [G^-1]_jj                       the residual's part
//             + sum_i ([G^-1 c_i]_j sFc_i)^2 + ([G^-1 v_i]_j sFv_i)^2   the friction model's part
// with G = sum K^T K over the rows that taught, s^2 the variance per row of the residual
// r = tau_E - K theta of the estimate the band is for, rho the lag-1 autocorrelation of each row's
// residual from one tick to the next (residuals of a model error are smooth: n samples in a row
// hold about n (1 - rho) / (1 + rho) independent ones), and for actuator i
// c_i = sum K_i^T sign(q_dot_i), v_i = sum K_i^T q_dot_i the estimate's sensitivity to an error of
// its Coulomb and viscous coefficients, whose standard deviations sFc_i, sFv_i come from the
// identification. The sums are kept in the data (K, tau_E), not in residuals, so that the residuals
// are those of the estimate asked about: for RLS the current one, not the one each tick had before
// its update. (docs/leg-mass.md has the coverage on the twin.)

#include "core/control/estimator.hpp"

#include <Eigen/Cholesky>

#include <array>

namespace genu::control {

// Standard deviations of the friction model's coefficients per actuator (N, N s/m), >= 0.
struct FrictionUncertainty {
    Eigen::Vector4d coulomb = Eigen::Vector4d::Zero();
    Eigen::Vector4d viscous = Eigen::Vector4d::Zero();
};

// The autocorrelation is kept below this: beyond it a window holds less than one independent
// sample.
inline constexpr double kMaximumResidualCorrelation = 0.995;

// Running sums of the band (EP columns). add() a taught sample's rows, scale() by a forgetting
// factor.
class BandSums {
public:
    // Allocates.
    void configure(int parameterCount);
    // Thread: real-time (no alloc, no lock, no throw), as the rest.
    void clear() noexcept;
    void scale(double factor) noexcept;
    // One tick's rows: those with a zero regressor row taught nothing and count for nothing.
    void add(const EstimatedRegressor& K_E, const Eigen::Vector4d& tau_E,
        const Eigen::Vector4d& qDot) noexcept;

    const ParameterMatrix& gram() const noexcept { return gram_; }
    double rows() const noexcept { return rows_; }
    // s^2 and rho of the residuals of theta over the rows added (0 without enough of them).
    double residualVariance(const ParameterVector& theta) const noexcept;
    double residualCorrelation(const ParameterVector& theta) const noexcept;

    // sigma of every parameter of theta into out (size EP); false (out untouched) when G is
    // singular.
    bool standardDeviations(const FrictionUncertainty& friction, const ParameterVector& theta,
        ParameterVector& out) noexcept;

private:
    ParameterMatrix gram_;   // sum K^T K
    ParameterVector moment_; // sum K^T tau
    double squares_ = 0.0;   // sum tau^2
    // Lag-1 sums over consecutive rows of one actuator: sum tau_t tau_{t-1}, sum K_t^T tau_{t-1},
    // sum K_{t-1}^T tau_t, sum K_t^T K_{t-1}.
    double lagSquares_ = 0.0;
    ParameterVector lagMomentNow_;
    ParameterVector lagMomentBefore_;
    ParameterMatrix lagGram_;
    std::array<ParameterVector, 4> coulomb_{};
    std::array<ParameterVector, 4> viscous_{};
    double rows_ = 0.0;
    double lagRows_ = 0.0;
    std::array<
        Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxEstimatedParameters>, 4>
        previousRow_{};
    Eigen::Vector4d previousForce_ = Eigen::Vector4d::Zero();
    std::array<bool, 4> havePrevious_{};
    Eigen::LLT<ParameterMatrix> cholesky_;
    ParameterVector work_;
};

} // namespace genu::control
