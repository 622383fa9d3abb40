#include "core/identification/friction_identification.hpp"

#include "core/identification/relevant_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace genu::identification {

FrictionFit fitFriction(const std::vector<double>& velocities, const std::vector<double>& forces,
    const std::vector<double>& positions)
{
    if (velocities.size() != forces.size()) {
        throw std::invalid_argument("friction fit: " + std::to_string(velocities.size()) +
            " velocities for " + std::to_string(forces.size()) + " forces");
    }
    if (!positions.empty() && positions.size() != forces.size()) {
        throw std::invalid_argument("friction fit: " + std::to_string(positions.size()) +
            " positions for " + std::to_string(forces.size()) + " forces");
    }
    bool forward = false, backward = false;
    for (std::size_t k = 0; k < velocities.size(); ++k) {
        if (!std::isfinite(velocities[k]) || !std::isfinite(forces[k])) {
            throw std::invalid_argument(
                "friction fit: sample " + std::to_string(k + 1) + " is not finite");
        }
        forward = forward || velocities[k] > 0.0;
        backward = backward || velocities[k] < 0.0;
    }
    if (!forward || !backward) {
        throw std::invalid_argument("friction fit: needs runs in both directions");
    }
    // The gravity model's error along the stroke, as a cubic in the actuator's length scaled to
    // [-1, 1] over the run (beside the offset): the error depends on the pose, and where the runs
    // at different speeds cover the stroke differently, a constant offset alone leaves the rest
    // of it to the viscous term (15 % off on a twin whose masses are 20-30 % off the CAD data).
    double low = 0.0, high = 0.0;
    if (!positions.empty()) {
        const auto [lo, hi] = std::minmax_element(positions.begin(), positions.end());
        if (!std::isfinite(*lo) || !std::isfinite(*hi)) {
            throw std::invalid_argument("friction fit: a position is not finite");
        }
        low = *lo;
        high = *hi;
    }
    const int shapeTerms = high > low ? kPositionTerms : 0;
    const auto n = static_cast<Eigen::Index>(velocities.size());
    Eigen::MatrixXd x(n, 3 + shapeTerms);
    Eigen::VectorXd f(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const auto s = static_cast<std::size_t>(k);
        const double v = velocities[s];
        x(k, 0) = v > 0.0 ? 1.0 : -1.0;
        x(k, 1) = v;
        x(k, 2) = 1.0;
        if (shapeTerms > 0) {
            const double z = (2.0 * positions[s] - low - high) / (high - low);
            double power = 1.0;
            for (int j = 0; j < shapeTerms; ++j) {
                power *= z;
                x(k, 3 + j) = power;
            }
        }
        f(k) = forces[s];
    }
    LeastSquaresEstimate e;
    try {
        e = estimateLeastSquares(x, f);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(
            std::string("friction fit: ") + error.what() + " (needs at least two speeds)");
    }
    FrictionFit fit;
    fit.coulomb = e.values(0);
    fit.viscous = e.values(1);
    fit.offset = e.values(2);
    fit.coulombStandardDeviation = e.standardDeviations(0);
    fit.viscousStandardDeviation = e.standardDeviations(1);
    fit.residualRms = e.residualRms;
    fit.samples = velocities.size();
    return fit;
}

std::array<FrictionFit, model::kActuatorCount> identifyFriction(const model::Geometry& geometry,
    const model::GravityParameters& phi, const RecordedRun& run,
    const std::vector<FrictionSegment>& segments, const model::Pose& warmStart,
    int velocityHalfWindow)
{
    const std::vector<model::ActuatorVector> velocities =
        estimateVelocities(run, velocityHalfWindow);
    const std::vector<model::Pose> poses = estimatePoses(geometry, run, warmStart);
    std::array<std::vector<double>, model::kActuatorCount> v, f, q;
    for (std::size_t k = 0; k < run.size(); ++k) {
        const int s = run[k].segment;
        if (s < 0) {
            continue;
        }
        if (static_cast<std::size_t>(s) >= segments.size()) {
            throw std::invalid_argument("friction run: sample " + std::to_string(k + 1) +
                " names segment " + std::to_string(s) + " of " + std::to_string(segments.size()));
        }
        const int i = segments[static_cast<std::size_t>(s)].actuator;
        if (i < 0 || i >= model::kActuatorCount) {
            throw std::invalid_argument(
                "friction run: segment " + std::to_string(s) + " has no actuator 0..3");
        }
        if (!poses[k].allFinite()) {
            continue;
        }
        const model::ActuatorVector g = model::gravityForces(geometry, phi, poses[k]);
        v[static_cast<std::size_t>(i)].push_back(velocities[k][i]);
        f[static_cast<std::size_t>(i)].push_back(run[k].tau[i] - g[i]);
        q[static_cast<std::size_t>(i)].push_back(run[k].q[i]);
    }
    std::array<FrictionFit, model::kActuatorCount> fits;
    for (std::size_t i = 0; i < fits.size(); ++i) {
        try {
            fits[i] = fitFriction(v[i], f[i], q[i]);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("actuator " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    return fits;
}

} // namespace genu::identification
