#pragma once

// A reproducible random walk sampled with jitter: the signal the plot and decimator tests draw.

#include <QPointF>

#include <random>
#include <vector>

namespace genu::test {

inline std::vector<QPointF> randomWalk(std::size_t count, unsigned seed, double dt = 1e-3)
{
    std::mt19937 random(seed);
    std::normal_distribution<double> step(0.0, 1.0);
    std::uniform_real_distribution<double> jitter(0.0, 0.4 * dt);
    std::vector<QPointF> points;
    double y = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        y += step(random);
        points.emplace_back(static_cast<double>(i) * dt + jitter(random), y);
    }
    return points;
}

} // namespace genu::test
