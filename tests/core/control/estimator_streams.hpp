#pragma once

// Generated estimator input streams for the tests of core/control: smooth regressors with a tunable
// near-collinearity, payload steps, pauses (zero velocity), idle stretches (small error) and noise.

#include "core/control/estimator.hpp"

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace genu::test {

struct StreamOptions {
    int parameterCount = 1;
    int ticks = 4000;
    double dt = 0.01;
    double noise = 0.0;         // standard deviation of the noise on tau_E (N)
    bool payloadSteps = false;  // +25 kg on theta_1 over the middle third
    bool pauses = false;        // stretches of zero velocity
    bool idleStretches = false; // stretches of small tracking error (below et = 0.001 m)
    bool nearCollinear = false; // stretches where the columns of K_E become almost parallel
    double regressorOffset =
        0.0; // added to every regressor entry (large values stress running sums)
    unsigned seed = 1;
};

struct Stream {
    std::vector<control::EstimatorInput> inputs;
    std::vector<control::ParameterVector> truth;
};

inline control::ParameterVector trueParameters(int ep)
{
    control::ParameterVector theta(ep);
    for (int j = 0; j < ep; ++j) {
        theta[j] = j == 0 ? 14.14 : 0.3 * std::cos(1.0 + j) + 0.05 * j;
    }
    return theta;
}

inline Stream makeStream(const StreamOptions& o)
{
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    const int ep = o.parameterCount;
    // Per entry: offset, amplitude, frequency, phase.
    Eigen::MatrixXd offset(4, ep), amplitude(4, ep), frequency(4, ep), phase(4, ep);
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < ep; ++c) {
            offset(r, c) = (c == 0 ? 6.0 : 0.0) + 4.0 * (uniform(random) - 0.5) + o.regressorOffset;
            amplitude(r, c) = 1.0 + 3.0 * uniform(random);
            frequency(r, c) = 0.3 + 2.0 * uniform(random);
            phase(r, c) = 6.28 * uniform(random);
        }
    }
    Stream s;
    s.inputs.reserve(static_cast<std::size_t>(o.ticks));
    s.truth.reserve(static_cast<std::size_t>(o.ticks));
    const control::ParameterVector base = trueParameters(ep);
    for (int k = 0; k < o.ticks; ++k) {
        const double t = k * o.dt;
        const double phaseOfRun = static_cast<double>(k) / o.ticks;
        control::EstimatorInput in;
        in.K_E.resize(4, ep);
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < ep; ++c) {
                in.K_E(r, c) =
                    offset(r, c) + amplitude(r, c) * std::sin(frequency(r, c) * t + phase(r, c));
            }
        }
        if (o.nearCollinear && ep > 1) {
            // Every few hundred ticks the columns drift towards the first one, so that cond(W)
            // crosses nt both ways.
            const double blend = 0.5 + 0.5 * std::sin(0.7 * t);
            const double alpha = blend > 0.7 ? 0.9995 + 0.0005 * (blend - 0.7) / 0.3 : 0.0;
            for (int c = 1; c < ep; ++c) {
                in.K_E.col(c) =
                    (1.0 - alpha) * in.K_E.col(c) + alpha * in.K_E.col(0) * (1.0 + 0.1 * c);
            }
        }
        control::ParameterVector theta = base;
        if (o.payloadSteps && phaseOfRun >= 1.0 / 3.0 && phaseOfRun < 2.0 / 3.0) {
            theta[0] += 25.0;
        }
        const bool paused = o.pauses && std::fmod(t, 13.0) > 10.0;
        const bool idle = o.idleStretches && std::fmod(t, 17.0) > 12.0;
        for (int r = 0; r < 4; ++r) {
            const double w = 0.8 + 0.3 * r;
            in.q_dot[r] = paused ? 0.0 : 0.05 * std::sin(w * t + r);
            in.e[r] =
                (idle ? 0.0002 : 0.004) * std::sin(1.3 * w * t + 2.0 * r) + (idle ? 0.0 : 0.002);
            in.e_dot[r] = 0.01 * std::cos(1.3 * w * t + 2.0 * r);
        }
        in.tau_E = in.K_E * theta;
        if (o.noise > 0.0) {
            for (int r = 0; r < 4; ++r) {
                in.tau_E[r] += o.noise * gaussian(random);
            }
        }
        in.dt = o.dt;
        s.inputs.push_back(in);
        s.truth.push_back(theta);
    }
    return s;
}

} // namespace genu::test
