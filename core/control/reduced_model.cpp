#include "core/control/reduced_model.hpp"

#include <cmath>
#include <stdexcept>

namespace genu::control {

ReducedModel::ReducedModel(const std::vector<model::RelevantParameter>& relevant, const FullGravityParameters& phiG,
                           int estimatedCount)
{
    const auto count = relevant.size();
    if (count == 0 || count > static_cast<std::size_t>(kMaxRelevantParameters)) {
        throw std::invalid_argument("reduced model: the number of relevant parameters must be 1.." +
                                    std::to_string(kMaxRelevantParameters) + ", got " + std::to_string(count));
    }
    if (estimatedCount < 1 || static_cast<std::size_t>(estimatedCount) > count) {
        throw std::invalid_argument("reduced model: the number of estimated parameters EP must be 1.." +
                                    std::to_string(count) + ", got " + std::to_string(estimatedCount));
    }
    const auto inRange = [](int index) { return index >= 0 && index < model::kGravityParameterCount; };
    relevantValues_.resize(static_cast<Eigen::Index>(count));
    for (std::size_t i = 0; i < count; ++i) {
        const model::RelevantParameter& p = relevant[i];
        if (!inRange(p.leading)) {
            throw std::invalid_argument("reduced model: relevant parameter '" + p.name + "' has leading parameter " +
                                        std::to_string(p.leading) + ", outside 0..35");
        }
        double value = 0.0;
        for (const model::ParameterTerm& term : p.terms) {
            if (!inRange(term.parameter)) {
                throw std::invalid_argument("reduced model: relevant parameter '" + p.name + "' has a term on parameter " +
                                            std::to_string(term.parameter) + ", outside 0..35");
            }
            value += term.coefficient * phiG[term.parameter];
        }
        if (p.hasIdentifiedValue) {
            value = p.identifiedValue;
        }
        if (!std::isfinite(value)) {
            throw std::invalid_argument("reduced model: relevant parameter '" + p.name + "' has a non-finite value");
        }
        names_.push_back(p.name);
        leading_.push_back(p.leading);
        relevantValues_[static_cast<Eigen::Index>(i)] = value;
    }
    estimatedCount_ = estimatedCount;
}

ReducedModel ReducedModel::fromDescription(const model::RobotDescription& robot, int estimatedCount)
{
    return ReducedModel(robot.relevantParameters, model::gravityParameters(robot.bodies), estimatedCount);
}

ReducedModel ReducedModel::withEstimatedCount(int estimatedCount) const
{
    if (estimatedCount < 1 || estimatedCount > relevantCount()) {
        throw std::invalid_argument("reduced model: the number of estimated parameters EP must be 1.." +
                                    std::to_string(relevantCount()) + ", got " + std::to_string(estimatedCount));
    }
    ReducedModel copy = *this;
    copy.estimatedCount_ = estimatedCount;
    return copy;
}

void ReducedModel::relevantRegressor(const FullGravityRegressor& K_G, RelevantRegressor& K_rel) const noexcept
{
    K_rel.resize(4, relevantCount());
    for (Eigen::Index j = 0; j < K_rel.cols(); ++j) {
        K_rel.col(j) = K_G.col(leading_[static_cast<std::size_t>(j)]);
    }
}

void ReducedModel::split(const FullGravityRegressor& K_G, EstimatedRegressor& K_E, Eigen::Vector4d& G_NE) const noexcept
{
    K_E.resize(4, estimatedCount_);
    G_NE.setZero();
    for (int j = 0; j < relevantCount(); ++j) {
        const auto column = K_G.col(leading_[static_cast<std::size_t>(j)]);
        if (j < estimatedCount_) {
            K_E.col(j) = column;
        } else {
            G_NE += column * relevantValues_[j];
        }
    }
}

} // namespace genu::control
