#include "core/trajectory/leg_weighing.hpp"

#include <cmath>
#include <stdexcept>

namespace genu::trajectory {

Trajectory withLegWeighing(const Trajectory& path, const LegWeighingOptions& o)
{
    if (path.empty()) {
        throw std::invalid_argument("leg weighing: the path is empty");
    }
    if (!(o.rise > 0.0) || !std::isfinite(o.rise) || o.cycles < 1 || !(o.restSeconds >= 0.0)) {
        throw std::invalid_argument("leg weighing: rise must be > 0, cycles >= 1, rest >= 0");
    }
    const Pose bottom = path.startPose();
    Pose top = bottom;
    top[1] += o.rise;
    Trajectory out;
    for (int c = 0; c < o.cycles; ++c) {
        out.appendMove(PathSegment::line(bottom, top), o.speed, 0, 0);
        out.appendMove(PathSegment::line(top, bottom), o.speed, 0, 0);
    }
    out.appendHold(o.restSeconds, 0, 0);
    out.appendTrajectory(path);
    return out;
}

double firstStageEnd(const Trajectory& path) noexcept
{
    double end = 0.0;
    for (const Segment& s : path.segments()) {
        if (s.stage != 0) {
            return end;
        }
        end = s.startTime + s.duration;
    }
    return end;
}

} // namespace genu::trajectory
