#include "ui/charts/decimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace genu::ui {

int decimationColumn(double x, double x0, double width, int columns) noexcept
{
    if (!(width > 0.0)) {
        return 0;
    }
    const double column = std::floor((x - x0) / width);
    if (!(column >= 0.0)) {
        return 0;
    }
    return column >= static_cast<double>(columns - 1) ? columns - 1 : static_cast<int>(column);
}

void decimateMinMax(std::span<const QPointF> points, int columns, QList<QPointF>& out)
{
    out.clear();
    columns = std::max(columns, 1);
    const auto limit = static_cast<std::size_t>(2 * columns);
    if (points.size() <= limit) {
        for (const QPointF& point : points) {
            if (!std::isnan(point.y())) {
                out.append(point);
            }
        }
        return;
    }
    out.reserve(static_cast<qsizetype>(limit));
    const double x0 = points.front().x();
    const double width = (points.back().x() - x0) / static_cast<double>(columns);

    std::size_t lowest = points.size(); // indices in points; size() = none yet in this column
    std::size_t highest = points.size();
    int column = decimationColumn(x0, x0, width, columns);
    const auto emitColumn = [&] {
        if (lowest == points.size()) {
            return;
        }
        const std::size_t first = std::min(lowest, highest);
        const std::size_t second = std::max(lowest, highest);
        out.append(points[first]);
        if (second != first) {
            out.append(points[second]);
        }
    };
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double y = points[i].y();
        if (std::isnan(y)) {
            continue;
        }
        const int c = decimationColumn(points[i].x(), x0, width, columns);
        if (c != column) {
            emitColumn();
            column = c;
            lowest = points.size();
            highest = points.size();
        }
        if (lowest == points.size() || y < points[lowest].y()) {
            lowest = i;
        }
        if (highest == points.size() || y > points[highest].y()) {
            highest = i;
        }
    }
    emitColumn();
}

void decimateStride(std::span<const QPointF> points, int maxPoints, QList<QPointF>& out)
{
    out.clear();
    if (points.empty()) {
        return;
    }
    const auto most = static_cast<std::size_t>(std::max(maxPoints, 2));
    // ceil((n - 1) / (most - 1)): the steps between the kept points, counted back from the last.
    const std::size_t stride =
        std::max<std::size_t>(1, (points.size() - 1 + most - 2) / (most - 1));
    out.reserve(static_cast<qsizetype>((points.size() - 1) / stride + 1));
    for (std::size_t i = (points.size() - 1) % stride; i < points.size(); i += stride) {
        out.append(points[i]);
    }
}

} // namespace genu::ui
