#include "core/identification/identification_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace genu::identification {

namespace {

using model::Pose;

constexpr double kDegree = M_PI / 180.0;

// A geometric path u in [0, 1] -> pose.
using Path = std::function<Pose(double)>;

// Linear in u between two poses.
Path line(const Pose& from, const Pose& to)
{
    return [=](double u) { return Pose(from + u * (to - from)); };
}

// Time for one run along the path so that, with s(t) = (1 - cos(pi t / T)) / 2 (peak ds/dt = pi /
// (2 T)), neither the speed of P nor the rates of theta and psi exceed their nominal values
// anywhere.
double runDuration(const Path& path, const IdentificationTrajectoryOptions& o)
{
    constexpr int kSteps = 400;
    double peak = 0.0; // largest of |dP/du| / v, |dtheta/du| / w, |dpsi/du| / w
    Pose previous = path(0.0);
    for (int k = 1; k <= kSteps; ++k) {
        const Pose current = path(static_cast<double>(k) / kSteps);
        const Pose d = (current - previous) * kSteps;
        peak = std::max({peak, std::hypot(d[0], d[1]) / o.linearSpeed,
            std::abs(d[2]) / o.angularSpeed, std::abs(d[3]) / o.angularSpeed});
        previous = current;
    }
    return 0.5 * M_PI * peak;
}

// Samples runs forth and back along the path, starting and ending at path(0).
std::vector<Pose> sample(const Path& path, const IdentificationTrajectoryOptions& o)
{
    const double duration = runDuration(path, o);
    const auto steps = static_cast<int>(std::ceil(duration / o.samplePeriod));
    std::vector<Pose> poses;
    poses.reserve(static_cast<std::size_t>(2 * o.repetitions * steps + 1));
    for (int run = 0; run < 2 * o.repetitions; ++run) {
        const bool forth = run % 2 == 0;
        for (int k = 0; k < steps; ++k) {
            const double t = std::min(k * o.samplePeriod, duration);
            const double s = 0.5 * (1.0 - std::cos(M_PI * t / duration));
            poses.push_back(path(forth ? s : 1.0 - s));
        }
    }
    poses.push_back(path(0.0));
    return poses;
}

// A flexion-like arc in the x-z plane: x from x0 to x1, z on a circle of radius r whose highest
// point (x_top, z_top) lies above the path, at constant orientation.
Path arc(double x0, double x1, double xTop, double zTop, double r, double theta, double psi)
{
    return [=](double u) {
        const double x = x0 + u * (x1 - x0);
        const double z = zTop - (r - std::sqrt(r * r - (x - xTop) * (x - xTop)));
        return Pose(x, z, theta, psi);
    };
}

} // namespace

std::vector<IdentificationTrajectory> identificationTrajectories(
    const IdentificationTrajectoryOptions& options)
{
    if (!(options.samplePeriod > 0.0) || !(options.linearSpeed > 0.0) ||
        !(options.angularSpeed > 0.0) || options.repetitions < 1) {
        throw std::invalid_argument(
            "identification trajectories need a positive sample period, speeds and repetitions");
    }
    struct Shape {
        const char* name;
        const char* motion;
        Path path;
    };
    const std::vector<Shape> shapes = {
        {"TRR1", "x translation", line(Pose(0.02, 0.70, 0.0, 0.0), Pose(-0.20, 0.70, 0.0, 0.0))},
        {"TRR2", "x translation with theta linear in x",
            line(Pose(-0.20, 0.70, -8.0 * kDegree, 0.0), Pose(0.20, 0.70, 20.0 * kDegree, 0.0))},
        {"TRR3", "z translation, tilted platform",
            line(Pose(0.11, 0.67, 18.0 * kDegree, 0.0), Pose(0.11, 0.78, 18.0 * kDegree, 0.0))},
        {"TRR4", "z translation, rotated platform",
            line(Pose(0.0, 0.67, 0.0, -20.0 * kDegree), Pose(0.0, 0.78, 0.0, -20.0 * kDegree))},
        {"TRR5", "psi (tibial rotation)",
            line(Pose(0.0, 0.67, 0.0, -25.0 * kDegree), Pose(0.0, 0.67, 0.0, 5.0 * kDegree))},
        {"TRR6", "flexion-like arc in x-z, theta 15 deg",
            arc(0.20, 0.0, 0.09, 0.758, 0.5, 15.0 * kDegree, 0.0)},
        {"TRR7", "flexion-like arc in x-z, theta 20 deg",
            arc(0.20, 0.08, 0.13, 0.753, 0.5, 20.0 * kDegree, 0.0)},
        {"TRR8", "arc in x-z with theta and psi linear in x",
            // x stops at -0.12 m: towards -0.2 m with psi at +10 deg the OTS angle of limb 3 and
            // the central limb falls to 2.9 deg, where a PD-tracked twin with its friction loses
            // the path.
            [](double u) {
                const double x = 0.20 - 0.32 * u;
                const double a = (x + 0.20) / 0.40; // 0 at x = -0.2, 1 at x = 0.2
                return Pose(x, 0.72 - 1.2 * x * x, a * 11.5 * kDegree, (10.0 - 27.0 * a) * kDegree);
            }},
        {"TRR9", "psi at a flexed pose",
            line(Pose(0.15, 0.68, 20.0 * kDegree, -12.0 * kDegree),
                Pose(0.15, 0.68, 20.0 * kDegree, 10.0 * kDegree))},
    };
    std::vector<IdentificationTrajectory> trajectories;
    for (const Shape& s : shapes) {
        trajectories.push_back({s.name, s.motion, sample(s.path, options)});
    }
    return trajectories;
}

} // namespace genu::identification
