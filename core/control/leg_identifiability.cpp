#include "core/control/leg_identifiability.hpp"

#include "core/control/reduced_model.hpp"
#include "core/model/gravity_regressor.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace genu::control {

namespace {

double conditionOf(const Eigen::MatrixXd& w)
{
    if (w.cols() == 0 || w.rows() < w.cols()) {
        return std::numeric_limits<double>::infinity();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(w);
    const Eigen::VectorXd& s = svd.singularValues();
    return s[s.size() - 1] > 0.0 ? s[0] / s[s.size() - 1] : std::numeric_limits<double>::infinity();
}

Eigen::MatrixXd columns(const Eigen::MatrixXd& w, const std::vector<int>& chosen)
{
    Eigen::MatrixXd out(w.rows(), static_cast<Eigen::Index>(chosen.size()));
    for (std::size_t j = 0; j < chosen.size(); ++j) {
        out.col(static_cast<Eigen::Index>(j)) = w.col(chosen[j]);
    }
    return out;
}

std::string formatted(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", v);
    return text;
}

} // namespace

LegIdentifiability legIdentifiability(const model::RobotDescription& robot,
    const trajectory::Trajectory& path, const LegIdentifiabilityOptions& o)
{
    LegIdentifiability out;
    out.parameters = LegParameterSet::massOnly();
    std::vector<Eigen::Matrix<double, 1, kLegParameterCount>> rows;
    const double duration = std::min(path.duration(), o.until);
    for (double t = 0.0; t <= duration; t += o.samplePeriod) {
        const trajectory::TrajectorySample s = path.sample(t);
        const trajectory::ActuatorReference r =
            trajectory::actuatorReference(robot.geometry, s.pose, s.poseRate);
        const model::GravityRegressor K_G = model::gravityRegressor(robot.geometry, s.pose);
        if (!r.qDot.allFinite() || !K_G.allFinite()) {
            continue;
        }
        for (int i = 0; i < model::kActuatorCount; ++i) {
            if (std::abs(r.qDot[i]) < o.frictionZoneSpeed) {
                continue;
            }
            Eigen::Matrix<double, 1, kLegParameterCount> row;
            for (int p = 0; p < kLegParameterCount; ++p) {
                row[p] =
                    K_G(i, platformColumn(static_cast<LegParameter>(p))) * (p == 0 ? 1.0 : o.lever);
            }
            rows.push_back(row);
        }
    }
    out.rows = static_cast<int>(rows.size());
    Eigen::MatrixXd w(out.rows, kLegParameterCount);
    for (int k = 0; k < out.rows; ++k) {
        w.row(k) = rows[static_cast<std::size_t>(k)];
    }
    const double massNorm = out.rows > 0 ? w.col(0).norm() : 0.0;
    if (!(massNorm > 0.0)) {
        out.reason = "no actuator moves faster than " + formatted(o.frictionZoneSpeed * 1e3) +
            " mm/s on this path: nothing weighs the leg";
        return out;
    }
    out.massIdentified = true;
    std::vector<int> chosen{0};
    std::string leftOut;
    for (;;) {
        int best = -1;
        double bestCondition = o.conditionMax;
        for (int p = 1; p < kLegParameterCount; ++p) {
            const auto lp = static_cast<LegParameter>(p);
            if (out.parameters.contains(lp) || w.col(p).norm() < o.minimumShare * massNorm) {
                continue;
            }
            std::vector<int> trial = chosen;
            trial.push_back(p);
            const double c = conditionOf(columns(w, trial));
            if (c < bestCondition) {
                bestCondition = c;
                best = p;
            }
        }
        if (best < 0) {
            break;
        }
        chosen.push_back(best);
        out.parameters = out.parameters.with(static_cast<LegParameter>(best));
    }
    out.condition = conditionOf(columns(w, chosen));
    {
        // The mass's worst-case sensitivity to a systematic force error of 1 N on every moving row,
        // and how much of it a moment left out at the prior takes (a scaled moment of 1 is 1 kg
        // at the lever).
        const Eigen::MatrixXd wc = columns(w, chosen);
        const Eigen::MatrixXd gram = wc.transpose() * wc;
        const Eigen::VectorXd e0 = Eigen::VectorXd::Unit(wc.cols(), 0);
        const Eigen::VectorXd a = gram.ldlt().solve(e0);
        const Eigen::VectorXd weights = wc * a;
        out.massSensitivity = weights.cwiseAbs().sum();
        for (int p = 1; p < kLegParameterCount; ++p) {
            if (!out.parameters.contains(static_cast<LegParameter>(p))) {
                out.leakage = std::max(
                    out.leakage, std::abs(weights.dot(w.col(p))) * o.centreOfMassSpread / o.lever);
            }
        }
    }
    if (out.leakage > o.leakageMax) {
        out.massIdentified = false;
        out.reason = "a centre of mass " + formatted(o.centreOfMassSpread * 1e2) +
            " cm from the leg model's, along a moment this motion cannot estimate, would move the "
            "mass by " +
            formatted(out.leakage * 1e2) + " %";
        return out;
    }
    if (!(out.massSensitivity <= o.massSensitivityMax)) {
        out.massIdentified = false;
        out.reason =
            "the moving actuators carry too little of the leg: 1 N of friction moves the mass by " +
            formatted(out.massSensitivity) + " kg";
        return out;
    }
    for (int p = 1; p < kLegParameterCount; ++p) {
        const auto lp = static_cast<LegParameter>(p);
        if (out.parameters.contains(lp)) {
            continue;
        }
        leftOut += std::string(leftOut.empty() ? "" : "; ") + legParameterName(lp) +
            (w.col(p).norm() < o.minimumShare * massNorm
                    ? " barely loads the moving actuators"
                    : " moves with the estimated ones (collinear)");
    }
    out.reason = leftOut.empty() ? "every leg parameter identified" : leftOut;
    return out;
}

} // namespace genu::control
