#pragma once

// Min/max decimation per pixel column (architecture.md, GUI ring): a line drawn from more points
// than the screen has columns looks the same when each column keeps only its lowest and highest
// point, in the order they occurred, and a spike one sample wide still shows. Pure functions: the
// plot calls them once per frame for the visible range.

#include <QList>
#include <QPointF>

#include <span>

namespace genu::ui {

// Splits [points.front().x, points.back().x] into `columns` equal columns (x must not decrease) and
// writes to out, oldest first, each column's lowest and highest point (one point when they
// coincide). At most 2 * columns points; input of at most that many is copied unchanged. Points
// whose y is NaN are not drawn. columns < 1 counts as 1.
void decimateMinMax(std::span<const QPointF> points, int columns, QList<QPointF>& out);

// For a path (x not ordered, e.g. the pose's x-z trace): every k-th point, k the smallest stride
// that leaves at most maxPoints, and always the last point (where the robot is now).
void decimateStride(std::span<const QPointF> points, int maxPoints, QList<QPointF>& out);

// The column of x in [x0, x0 + columns * width): what decimateMinMax uses, for its tests.
int decimationColumn(double x, double x0, double width, int columns) noexcept;

} // namespace genu::ui
