#include "core/identification/identification_data.hpp"

#include "core/model/forward_kinematics.hpp"
#include "core/model/gravity_regressor.hpp"
#include "core/model/singularity.hpp"
#include "core/telemetry/sample.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace genu::identification {

namespace {

std::string sampleName(std::size_t k) { return "sample " + std::to_string(k + 1); }

void checkFinite(const RecordedRun& run)
{
    for (std::size_t k = 0; k < run.size(); ++k) {
        if (!std::isfinite(run[k].t) || !run[k].q.allFinite() || !run[k].tau.allFinite()) {
            throw std::invalid_argument(sampleName(k) + " has a non-finite value");
        }
    }
}

bool excluded(const RecordedSample& s, const StackingOptions& o)
{
    return (o.excludeFaults && (s.flags & telemetry::kFlagFault) != 0u) ||
        (o.excludeSaturated && (s.flags & telemetry::kFlagSaturated) != 0u);
}

} // namespace

std::vector<model::ActuatorVector> estimateVelocities(const RecordedRun& run, int halfWindow)
{
    if (halfWindow < 1) {
        throw std::invalid_argument("the velocity window needs at least one sample each side");
    }
    for (std::size_t k = 1; k < run.size(); ++k) {
        if (!(run[k].t > run[k - 1].t)) {
            throw std::invalid_argument(sampleName(k) + ": time does not increase");
        }
    }
    const auto n = static_cast<std::ptrdiff_t>(run.size());
    std::vector<model::ActuatorVector> v(run.size(), model::ActuatorVector::Zero());
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::ptrdiff_t first = std::max<std::ptrdiff_t>(0, k - halfWindow);
        const std::ptrdiff_t last = std::min<std::ptrdiff_t>(n - 1, k + halfWindow);
        if (last == first) {
            continue;
        }
        double tMean = 0.0;
        model::ActuatorVector qMean = model::ActuatorVector::Zero();
        for (std::ptrdiff_t j = first; j <= last; ++j) {
            tMean += run[static_cast<std::size_t>(j)].t;
            qMean += run[static_cast<std::size_t>(j)].q;
        }
        const auto count = static_cast<double>(last - first + 1);
        tMean /= count;
        qMean /= count;
        double stt = 0.0;
        model::ActuatorVector stq = model::ActuatorVector::Zero();
        for (std::ptrdiff_t j = first; j <= last; ++j) {
            const RecordedSample& s = run[static_cast<std::size_t>(j)];
            stt += (s.t - tMean) * (s.t - tMean);
            stq += (s.t - tMean) * (s.q - qMean);
        }
        v[static_cast<std::size_t>(k)] = stq / stt;
    }
    return v;
}

std::vector<model::ActuatorVector> estimateAccelerations(const RecordedRun& run, int halfWindow)
{
    // Checks the window and the times.
    (void)estimateVelocities(run, halfWindow);
    const auto n = static_cast<std::ptrdiff_t>(run.size());
    std::vector<model::ActuatorVector> a(run.size(), model::ActuatorVector::Zero());
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::ptrdiff_t first = std::max<std::ptrdiff_t>(0, k - halfWindow);
        const std::ptrdiff_t last = std::min<std::ptrdiff_t>(n - 1, k + halfWindow);
        if (last - first < 2) {
            continue;
        }
        // q = c0 + c1 (t - t_k) + c2 (t - t_k)^2 by least squares; q_ddot = 2 c2.
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Matrix<double, 3, 4> rhs = Eigen::Matrix<double, 3, 4>::Zero();
        const double tk = run[static_cast<std::size_t>(k)].t;
        const model::ActuatorVector qk = run[static_cast<std::size_t>(k)].q;
        for (std::ptrdiff_t j = first; j <= last; ++j) {
            const RecordedSample& s = run[static_cast<std::size_t>(j)];
            const double dt = s.t - tk;
            const Eigen::Vector3d basis(1.0, dt, dt * dt);
            normal += basis * basis.transpose();
            rhs += basis * (s.q - qk).transpose();
        }
        const Eigen::Matrix<double, 3, 4> c = normal.ldlt().solve(rhs);
        a[static_cast<std::size_t>(k)] = 2.0 * c.row(2).transpose();
    }
    return a;
}

std::vector<model::Pose> estimatePoses(
    const model::Geometry& geometry, const RecordedRun& run, const model::Pose& warmStart)
{
    std::vector<model::Pose> poses;
    poses.reserve(run.size());
    model::Pose previous = warmStart;
    for (std::size_t k = 0; k < run.size(); ++k) {
        const model::ForwardKinematicsResult fk =
            model::forwardKinematics(geometry, run[k].q, previous);
        if (fk.converged) {
            previous = fk.pose;
            poses.push_back(fk.pose);
        } else {
            poses.push_back(model::Pose::Constant(std::numeric_limits<double>::quiet_NaN()));
        }
    }
    return poses;
}

StackedData stackGravityData(const model::Geometry& geometry, const model::Limits& limits,
    const RecordedRun& run, const std::array<model::Friction, model::kActuatorCount>& friction,
    const std::array<model::Drive, model::kActuatorCount>& drives, const model::Pose& warmStart,
    const StackingOptions& options)
{
    if (options.downsample < 1) {
        throw std::invalid_argument("downsampling must keep every n-th sample with n >= 1");
    }
    if (!(options.minSpeed >= 0.0)) {
        throw std::invalid_argument("the speed threshold must not be negative");
    }
    if (!(options.maxAcceleration > 0.0)) {
        throw std::invalid_argument("the acceleration bound must be positive");
    }
    checkFinite(run);
    const std::vector<model::ActuatorVector> velocities =
        estimateVelocities(run, options.velocityHalfWindow);
    const std::vector<model::ActuatorVector> accelerations =
        estimateAccelerations(run, options.velocityHalfWindow);
    model::ActuatorVector reflected = model::ActuatorVector::Zero();
    for (int i = 0; options.subtractDriveInertia && i < model::kActuatorCount; ++i) {
        reflected[i] = drives[static_cast<std::size_t>(i)].reflectedInertia;
    }
    const std::vector<model::Pose> poses = estimatePoses(geometry, run, warmStart);

    StackedData data;
    data.samples = run.size();
    // A sample's pose is usable when the kinematics converged and it is clear of the singularity.
    auto usable = [&](std::size_t k) {
        if (!poses[k].allFinite()) {
            ++data.samplesWithoutPose;
            return false;
        }
        if (options.excludeSingular &&
            model::singularityIndices(geometry, limits, poses[k]).singular) {
            ++data.samplesNearSingularity;
            return false;
        }
        return true;
    };
    // Which (sample, actuator) rows enter, and with what friction.
    std::vector<std::size_t> rowSample;
    std::vector<int> rowActuator;
    std::vector<double> rowFriction;
    auto keep = [&](std::size_t k, int i, double f) {
        rowSample.push_back(k);
        rowActuator.push_back(i);
        rowFriction.push_back(f);
    };
    if (options.mode == StackingMode::Moving) {
        std::size_t counter = 0;
        for (std::size_t k = 0; k < run.size(); ++k) {
            const RecordedSample& s = run[k];
            if (excluded(s, options) ||
                (options.excludeHolds && (s.flags & telemetry::kFlagHold) != 0u)) {
                continue;
            }
            if (!usable(k)) {
                continue;
            }
            if (accelerations[k].cwiseAbs().maxCoeff() > options.maxAcceleration) {
                ++data.samplesAccelerating;
                continue;
            }
            if (counter++ % static_cast<std::size_t>(options.downsample) != 0) {
                continue;
            }
            const model::ActuatorVector f =
                model::frictionForce(friction, velocities[k], options.frictionLaw) +
                reflected.cwiseProduct(accelerations[k]);
            for (int i = 0; i < model::kActuatorCount; ++i) {
                if (std::abs(velocities[k][i]) >= options.minSpeed) {
                    keep(k, i, f[i]);
                }
            }
        }
    } else {
        for (std::size_t k = 0; k < run.size(); ++k) {
            const bool hold = (run[k].flags & telemetry::kFlagHold) != 0u;
            const bool lastOfHold =
                hold && (k + 1 == run.size() || (run[k + 1].flags & telemetry::kFlagHold) == 0u);
            if (lastOfHold && !excluded(run[k], options) && usable(k)) {
                for (int i = 0; i < model::kActuatorCount; ++i) {
                    keep(k, i, 0.0);
                }
            }
        }
    }

    const auto rows = static_cast<Eigen::Index>(rowSample.size());
    data.w.resize(rows, model::kGravityParameterCount);
    data.t.resize(rows);
    std::size_t lastSample = run.size();
    model::GravityRegressor kg;
    for (Eigen::Index r = 0; r < rows; ++r) {
        const std::size_t k = rowSample[static_cast<std::size_t>(r)];
        const int i = rowActuator[static_cast<std::size_t>(r)];
        if (k != lastSample) {
            kg = model::gravityRegressor(geometry, poses[k]);
            if (!kg.allFinite()) {
                throw std::runtime_error(sampleName(k) +
                    ": the gravity regressor is not finite (a Type II singularity)");
            }
            lastSample = k;
            ++data.samplesUsed;
        }
        data.w.row(r) = kg.row(i);
        data.t(r) = run[k].tau[i] - rowFriction[static_cast<std::size_t>(r)];
    }
    data.rowSample = std::move(rowSample);
    data.rowActuator = std::move(rowActuator);
    return data;
}

} // namespace genu::identification
