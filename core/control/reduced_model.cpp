#include "core/control/reduced_model.hpp"

#include <cmath>
#include <stdexcept>

namespace genu::control {

namespace {

constexpr int kPlatformOffset = 4 * static_cast<int>(model::Body::Platform);

void requireEstimatedCount(int estimatedCount, int relevantCount)
{
    if (estimatedCount < 1 || estimatedCount > relevantCount) {
        throw std::invalid_argument(
            "reduced model: the number of estimated parameters EP must be 1.." +
            std::to_string(relevantCount) + ", got " + std::to_string(estimatedCount));
    }
}

} // namespace

int platformColumn(LegParameter p) noexcept { return kPlatformOffset + static_cast<int>(p); }

ReducedModel::ReducedModel(const std::vector<model::RelevantParameter>& relevant,
    const FullGravityParameters& phiG, int estimatedCount)
{
    const auto count = relevant.size();
    if (count == 0 || count > static_cast<std::size_t>(kMaxRelevantParameters)) {
        throw std::invalid_argument("reduced model: the number of relevant parameters must be 1.." +
            std::to_string(kMaxRelevantParameters) + ", got " + std::to_string(count));
    }
    requireEstimatedCount(estimatedCount, static_cast<int>(count));
    const auto inRange = [](int index) {
        return index >= 0 && index < model::kGravityParameterCount;
    };
    relevantValues_.resize(static_cast<Eigen::Index>(count));
    for (std::size_t i = 0; i < count; ++i) {
        const model::RelevantParameter& p = relevant[i];
        if (!inRange(p.leading)) {
            throw std::invalid_argument("reduced model: relevant parameter '" + p.name +
                "' has leading parameter " + std::to_string(p.leading) + ", outside 0..35");
        }
        double value = 0.0;
        for (const model::ParameterTerm& term : p.terms) {
            if (!inRange(term.parameter)) {
                throw std::invalid_argument("reduced model: relevant parameter '" + p.name +
                    "' has a term on parameter " + std::to_string(term.parameter) +
                    ", outside 0..35");
            }
            value += term.coefficient * phiG[term.parameter];
        }
        if (p.hasIdentifiedValue) {
            value = p.identifiedValue;
        }
        if (!std::isfinite(value)) {
            throw std::invalid_argument(
                "reduced model: relevant parameter '" + p.name + "' has a non-finite value");
        }
        names_.push_back(p.name);
        leading_.push_back(p.leading);
        relevantValues_[static_cast<Eigen::Index>(i)] = value;
    }
    estimateFirstRelevant(estimatedCount);
}

void ReducedModel::estimateFirstRelevant(int estimatedCount)
{
    estimatedNames_.clear();
    estimatedColumns_.clear();
    fixedColumns_.clear();
    fixedValues_.clear();
    initial_ = relevantValues_.head(estimatedCount);
    for (int j = 0; j < relevantCount(); ++j) {
        const auto k = static_cast<std::size_t>(j);
        if (j < estimatedCount) {
            estimatedNames_.push_back(names_[k]);
            estimatedColumns_.push_back(leading_[k]);
        } else {
            fixedColumns_.push_back(leading_[k]);
            fixedValues_.push_back(relevantValues_[j]);
        }
    }
    legParameters_.reset();
}

ReducedModel ReducedModel::fromDescription(const model::RobotDescription& robot, int estimatedCount)
{
    return ReducedModel(
        robot.relevantParameters, model::gravityParameters(robot.bodies), estimatedCount);
}

ReducedModel ReducedModel::forLeg(
    const model::RobotDescription& robot, LegParameterSet estimated, const LegLoad& prior)
{
    if (!(prior.mass >= 0.0) || !std::isfinite(prior.mass) || !prior.centreOfMass.allFinite()) {
        throw std::invalid_argument(
            "reduced model: the leg's prior mass must be >= 0 and its centre of mass finite");
    }
    ReducedModel m = fromDescription(robot, 1);
    m.estimatedNames_.clear();
    m.estimatedColumns_.clear();
    m.fixedColumns_.clear();
    m.fixedValues_.clear();
    // The robot is not estimated here, so its gravity is the most exact model there is: every one
    // of the 36 parameters from the inertial data, with the identified relevant parameters
    // replacing their inertial-data values (the relevant set alone leaves a few newtons out, which
    // the leg's mass would take up).
    const FullGravityParameters phiG = model::gravityParameters(robot.bodies);
    for (int k = 0; k < model::kGravityParameterCount; ++k) {
        if (phiG[k] != 0.0) {
            m.fixedColumns_.push_back(k);
            m.fixedValues_.push_back(phiG[k]);
        }
    }
    std::vector<model::RelevantParameter> fromInertialData = robot.relevantParameters;
    for (model::RelevantParameter& p : fromInertialData) {
        p.hasIdentifiedValue = false;
    }
    const ReducedModel inertial(fromInertialData, phiG, 1);
    for (int j = 0; j < m.relevantCount(); ++j) {
        const double identifiedChange = m.relevantValues_[j] - inertial.relevantValues()[j];
        if (identifiedChange != 0.0) {
            m.fixedColumns_.push_back(m.leading_[static_cast<std::size_t>(j)]);
            m.fixedValues_.push_back(identifiedChange);
        }
    }
    const Eigen::Vector4d legValues = prior.parameters();
    m.initial_.resize(estimated.size());
    Eigen::Index next = 0;
    for (int i = 0; i < kLegParameterCount; ++i) {
        const auto p = static_cast<LegParameter>(i);
        if (estimated.contains(p)) {
            m.estimatedNames_.push_back(std::string("leg ") + legParameterName(p));
            m.estimatedColumns_.push_back(platformColumn(p));
            m.initial_[next++] = legValues[i];
        } else {
            m.fixedColumns_.push_back(platformColumn(p));
            m.fixedValues_.push_back(legValues[i]);
        }
    }
    m.legParameters_ = estimated;
    return m;
}

ReducedModel ReducedModel::withEstimatedCount(int estimatedCount) const
{
    if (legParameters_) {
        throw std::invalid_argument("reduced model: a leg model keeps its estimated parameters");
    }
    requireEstimatedCount(estimatedCount, relevantCount());
    ReducedModel copy = *this;
    copy.estimateFirstRelevant(estimatedCount);
    return copy;
}

void ReducedModel::relevantRegressor(
    const FullGravityRegressor& K_G, RelevantRegressor& K_rel) const noexcept
{
    K_rel.resize(4, relevantCount());
    for (Eigen::Index j = 0; j < K_rel.cols(); ++j) {
        K_rel.col(j) = K_G.col(leading_[static_cast<std::size_t>(j)]);
    }
}

void ReducedModel::split(
    const FullGravityRegressor& K_G, EstimatedRegressor& K_E, Eigen::Vector4d& G_NE) const noexcept
{
    K_E.resize(4, estimatedCount());
    for (Eigen::Index j = 0; j < K_E.cols(); ++j) {
        K_E.col(j) = K_G.col(estimatedColumns_[static_cast<std::size_t>(j)]);
    }
    G_NE.setZero();
    for (std::size_t k = 0; k < fixedColumns_.size(); ++k) {
        G_NE += K_G.col(fixedColumns_[k]) * fixedValues_[k];
    }
}

} // namespace genu::control
