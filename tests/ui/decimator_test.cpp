// The min/max decimator, the live time window and the Qt Charts plot behind TimeSeriesPlot.
#include "ui/charts/decimator.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/charts/time_window.hpp"

#include <QApplication>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace genu::ui {
namespace {

std::vector<QPointF> randomWalk(std::size_t count, unsigned seed, double dt = 1e-3)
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
        auto& column = result[static_cast<std::size_t>(decimationColumn(point.x(), x0, width, columns))];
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
            auto& column = seen[static_cast<std::size_t>(decimationColumn(point.x(), x0, width, columns))];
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
        EXPECT_TRUE(std::is_sorted(out.begin(), out.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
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
    EXPECT_TRUE(std::any_of(out.begin(), out.end(), [](const QPointF& p) { return p.y() == 50.0; }));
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
    EXPECT_TRUE(std::none_of(out.begin(), out.end(), [](const QPointF& p) { return std::isnan(p.y()); }));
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

TEST(TimeSeriesPlot, DrawsAtMostTwoPointsPerColumnOfTheFollowedWindow)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot());
    plot->resize(800, 300);
    plot->show();
    QApplication::processEvents();
    const int series = plot->addSeries("e");
    plot->followLatest(10.0);
    const auto points = randomWalk(30'000, 13); // 30 s at 1 kHz
    plot->setData(series, points);
    plot->flush();
    QApplication::processEvents(); // the chart lays out its plot area: the columns are known now
    plot->flush();
    const auto [xMin, xMax] = plot->xRange();
    EXPECT_NEAR(xMax, points.back().x(), 1e-9);
    EXPECT_NEAR(xMax - xMin, 10.0, 1e-9);
    const QList<QPointF> drawn = plot->drawnPoints(series);
    EXPECT_LE(drawn.size(), 2 * plot->columns());
    EXPECT_GT(drawn.size(), plot->columns() / 2);
    const double column = (xMax - xMin) / plot->columns();
    EXPECT_GE(drawn.back().x(), points.back().x() - column); // the newest column is drawn
    EXPECT_GE(drawn.front().x(), xMin - 2e-3);               // the visible slice and one point before it
    const auto [yMin, yMax] = plot->yRange();
    for (const QPointF& point : drawn) {
        if (point.x() >= xMin) {
            EXPECT_GE(point.y(), yMin);
            EXPECT_LE(point.y(), yMax);
        }
    }
}

TEST(TimeSeriesPlot, ZoomAndPanReDecimateAndTellLinkedPlots)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot());
    plot->resize(600, 300);
    plot->show();
    QApplication::processEvents();
    const int series = plot->addSeries("signal");
    const auto points = randomWalk(20'000, 17);
    plot->setData(series, points);
    plot->fitX();
    plot->setInteraction(PlotInteraction::ZoomPan);
    plot->flush();
    QApplication::processEvents();
    plot->flush();
    const auto [allMin, allMax] = plot->xRange();
    EXPECT_NEAR(allMin, points.front().x(), 1e-12);
    EXPECT_NEAR(allMax, points.back().x(), 1e-12);

    std::vector<std::pair<double, double>> told;
    QObject::connect(plot.get(), &TimeSeriesPlot::xRangeChanged, [&](double a, double b) { told.emplace_back(a, b); });
    plot->setFocus();
    QTest::keyClick(plot.get(), Qt::Key_Plus);
    QTest::keyClick(plot.get(), Qt::Key_Plus);
    ASSERT_EQ(told.size(), 2u);
    EXPECT_EQ(plot->xAxisMode(), XAxisMode::Fixed);
    const auto [zoomMin, zoomMax] = plot->xRange();
    EXPECT_NEAR(zoomMax - zoomMin, 0.64 * (allMax - allMin), 1e-9);
    // Zoomed in, the drawn points are denser in x: the whole 20 s would give fewer per second.
    const QList<QPointF> drawn = plot->drawnPoints(series);
    EXPECT_LE(drawn.size(), 2 * plot->columns());
    const double column = (zoomMax - zoomMin) / plot->columns();
    EXPECT_LE(drawn.front().x(), zoomMin + column);
    EXPECT_GE(drawn.back().x(), zoomMax - column);
    EXPECT_GT(drawn.size(), plot->columns()); // 13 s of 1 kHz samples fill every column

    QTest::keyClick(plot.get(), Qt::Key_Right);
    const auto [panMin, panMax] = plot->xRange();
    EXPECT_NEAR(panMin - zoomMin, 0.1 * (zoomMax - zoomMin), 1e-9);
    EXPECT_NEAR(panMax - panMin, zoomMax - zoomMin, 1e-9);
    QTest::keyClick(plot.get(), Qt::Key_Home);
    EXPECT_EQ(plot->xAxisMode(), XAxisMode::FitData);
    EXPECT_EQ(told.size(), 4u);
}

TEST(TimeSeriesPlot, AutoRangeIncludesBandsAndLimitLinesUnlessExcluded)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot());
    plot->resize(600, 300);
    const int series = plot->addSeries("force");
    const int band = plot->addBand("uncertainty");
    std::vector<QPointF> line{{0.0, 1.0}, {1.0, 2.0}, {2.0, 1.5}};
    std::vector<QPointF> lower{{0.0, -5.0}, {2.0, -5.0}};
    std::vector<QPointF> upper{{0.0, 3.0}, {2.0, 3.0}};
    plot->setData(series, line);
    plot->setBandData(band, lower, upper);
    plot->fitX();
    plot->setLimitLines({LimitLine{40.0, "limit", {}}}, LimitsInRange::Included);
    plot->flush();
    EXPECT_LE(plot->yRange().first, -5.0);
    EXPECT_GE(plot->yRange().second, 40.0);

    plot->setLimitLines({LimitLine{40.0, "limit", {}}}, LimitsInRange::Excluded);
    plot->flush();
    EXPECT_LT(plot->yRange().second, 40.0);
    EXPECT_GE(plot->yRange().second, 3.0);

    plot->setYRange(-1.0, 1.0);
    plot->flush();
    EXPECT_EQ(plot->yRange(), std::make_pair(-1.0, 1.0));
}

} // namespace
} // namespace genu::ui
