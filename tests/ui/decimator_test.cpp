// The min/max decimator and the live time window.
#include "ui/charts/decimator.hpp"
#include "ui/charts/time_window.hpp"
#include "tests/ui/random_walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace genu::ui {
namespace {

using test::randomWalk;

// The extremes of each column, computed the slow way.
struct ColumnExtremes {
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    bool any = false;
};

std::vector<ColumnExtremes> extremesPerColumn(const std::vector<QPointF>& points, int columns)
{
    std::vector<ColumnExtremes> result(static_cast<std::size_t>(columns));
    const double x0 = points.front().x();
    const double width = (points.back().x() - x0) / columns;
    for (const QPointF& point : points) {
        auto& column =
            result[static_cast<std::size_t>(decimationColumn(point.x(), x0, width, columns))];
        column.low = std::min(column.low, point.y());
        column.high = std::max(column.high, point.y());
        column.any = true;
    }
    return result;
}

TEST(Decimator, KeepsTheExtremesOfEveryColumn)
{
    for (const int columns : {1, 7, 300, 1920}) {
        const auto points = randomWalk(50'000, static_cast<unsigned>(columns));
        QList<QPointF> out;
        decimateMinMax(points, columns, out);
        const auto expected = extremesPerColumn(points, columns);
        std::vector<ColumnExtremes> seen(static_cast<std::size_t>(columns));
        const double x0 = points.front().x();
        const double width = (points.back().x() - x0) / columns;
        for (const QPointF& point : out) {
            auto& column =
                seen[static_cast<std::size_t>(decimationColumn(point.x(), x0, width, columns))];
            column.low = std::min(column.low, point.y());
            column.high = std::max(column.high, point.y());
            column.any = true;
        }
        for (std::size_t c = 0; c < expected.size(); ++c) {
            ASSERT_EQ(seen[c].any, expected[c].any) << "column " << c << " of " << columns;
            if (expected[c].any) {
                EXPECT_EQ(seen[c].low, expected[c].low) << "column " << c << " of " << columns;
                EXPECT_EQ(seen[c].high, expected[c].high) << "column " << c << " of " << columns;
            }
        }
    }
}

TEST(Decimator, OutputIsBoundedByTwicePerColumnAndKeepsOrder)
{
    const auto points = randomWalk(100'000, 3);
    for (const int columns : {1, 2, 10, 333, 1000, 4000}) {
        QList<QPointF> out;
        decimateMinMax(points, columns, out);
        EXPECT_LE(out.size(), 2 * columns);
        EXPECT_GE(out.size(), std::min<qsizetype>(columns, 1));
        // A subsequence of the input: x never decreases and every point is one of the input's.
        EXPECT_TRUE(std::is_sorted(out.begin(), out.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
        for (const QPointF& point : out) {
            const auto at = std::lower_bound(points.begin(), points.end(), point.x(),
                [](const QPointF& p, double x) { return p.x() < x; });
            ASSERT_NE(at, points.end());
            EXPECT_EQ(*at, point);
        }
    }
}

TEST(Decimator, CopiesInputThatAlreadyFits)
{
    const auto points = randomWalk(200, 5);
    QList<QPointF> out;
    decimateMinMax(points, 100, out);
    ASSERT_EQ(out.size(), 200);
    EXPECT_TRUE(std::equal(out.begin(), out.end(), points.begin()));
}

TEST(Decimator, KeepsAOneSampleSpike)
{
    std::vector<QPointF> points;
    for (int i = 0; i < 10'000; ++i) {
        points.emplace_back(i * 1e-3, i == 6'543 ? 50.0 : std::sin(i * 1e-3));
    }
    QList<QPointF> out;
    decimateMinMax(points, 200, out);
    EXPECT_TRUE(
        std::any_of(out.begin(), out.end(), [](const QPointF& p) { return p.y() == 50.0; }));
}

TEST(Decimator, HandlesEqualXNaNAndNoColumns)
{
    std::vector<QPointF> sameX(1'000, QPointF(2.0, 0.0));
    sameX[10].setY(-3.0);
    sameX[900].setY(4.0);
    QList<QPointF> out;
    decimateMinMax(sameX, 100, out);
    ASSERT_EQ(out.size(), 2);
    EXPECT_EQ(out[0].y(), -3.0);
    EXPECT_EQ(out[1].y(), 4.0);

    auto withNaN = randomWalk(5'000, 9);
    withNaN[17].setY(std::numeric_limits<double>::quiet_NaN());
    decimateMinMax(withNaN, 50, out);
    EXPECT_TRUE(
        std::none_of(out.begin(), out.end(), [](const QPointF& p) { return std::isnan(p.y()); }));
    EXPECT_LE(out.size(), 100);

    decimateMinMax(withNaN, 0, out);
    EXPECT_LE(out.size(), 2);
    decimateMinMax(std::span<const QPointF>(), 10, out);
    EXPECT_TRUE(out.empty());
}

TEST(Decimator, StrideKeepsTheLastPointWithinTheBound)
{
    const auto points = randomWalk(10'001, 11);
    for (const int most : {2, 3, 100, 999, 20'000}) {
        QList<QPointF> out;
        decimateStride(points, most, out);
        EXPECT_LE(out.size(), std::max(most, 2));
        ASSERT_FALSE(out.isEmpty());
        EXPECT_EQ(out.back(), points.back());
    }
}

TEST(TimeWindow, KeepsTheNewestPointsContiguous)
{
    TimeWindow window(100);
    for (int i = 0; i < 1'000; ++i) {
        window.push(QPointF(i, -i));
        const auto points = window.points();
        ASSERT_EQ(points.size(), static_cast<std::size_t>(std::min(i + 1, 100)));
        EXPECT_EQ(points.back().x(), i);
        EXPECT_EQ(points.front().x(), std::max(0, i - 99));
    }
    window.clear();
    EXPECT_TRUE(window.empty());
}

} // namespace
} // namespace genu::ui
