// TimeSeriesPlot's behaviour, the same for both renderers (Qt Charts and the painter of the live
// view): decimation to the pixel columns, the followed window, zoom and pan, auto and fixed ranges.
#include "ui/charts/time_series_plot.hpp"
#include "tests/ui/random_walk.hpp"

#include <QApplication>
#include <QImage>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace genu::ui {
namespace {

using test::randomWalk;

class TimeSeriesPlotTest : public ::testing::TestWithParam<PlotRefresh> { };

TEST_P(TimeSeriesPlotTest, DrawsAtMostTwoPointsPerColumnOfTheFollowedWindow)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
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
    EXPECT_GE(drawn.front().x(), xMin - 2e-3); // the visible slice and one point before it
    const auto [yMin, yMax] = plot->yRange();
    for (const QPointF& point : drawn) {
        if (point.x() >= xMin) {
            EXPECT_GE(point.y(), yMin);
            EXPECT_LE(point.y(), yMax);
        }
    }
}

TEST_P(TimeSeriesPlotTest, ClearSeriesEmptiesThePlotAndNumbersTheNextSeriesFromZero)
{
    // The review shows another signal in the same plot: old series go, the zoom stays.
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
    plot->resize(800, 300);
    plot->show();
    QApplication::processEvents();
    plot->addSeries("a");
    plot->addSeries("b");
    plot->addBand("band");
    const auto points = randomWalk(1'000, 3);
    plot->setData(1, points);
    plot->setXRange(0.2, 0.6);
    plot->flush();
    plot->clearSeries();
    EXPECT_EQ(plot->seriesCount(), 0);
    EXPECT_EQ(plot->addSeries("c"), 0);
    EXPECT_EQ(plot->addBand("band"), 0);
    plot->setData(0, points);
    plot->flush();
    QApplication::processEvents();
    plot->flush();
    EXPECT_EQ(plot->seriesCount(), 1);
    EXPECT_FALSE(plot->drawnPoints(0).isEmpty());
    EXPECT_EQ(plot->xAxisMode(), XAxisMode::Fixed);
    EXPECT_NEAR(plot->xRange().first, 0.2, 1e-12);
}

TEST_P(TimeSeriesPlotTest, ZoomAndPanReDecimateAndTellLinkedPlots)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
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
    QObject::connect(plot.get(), &TimeSeriesPlot::xRangeChanged,
        [&](double a, double b) { told.emplace_back(a, b); });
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

TEST_P(TimeSeriesPlotTest, AutoRangeIncludesBandsAndLimitLinesUnlessExcluded)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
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

TEST_P(TimeSeriesPlotTest, PaintsTheSeriesInsideThePlotArea)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
    plot->resize(600, 300);
    plot->setTitle("title");
    plot->setAxisTitles("time (s)", "value");
    const QColor colour = QColor::fromRgb(0xd55e00);
    const int series = plot->addSeries("signal", colour);
    plot->addSeries("other", QColor::fromRgb(0x009e73));
    plot->show();
    QApplication::processEvents();
    std::vector<QPointF> ramp;
    for (int i = 0; i <= 100; ++i) {
        ramp.emplace_back(0.1 * i, i % 20 < 10 ? 0.0 : 1.0); // a square wave across the plot
    }
    plot->setData(series, ramp);
    plot->fitX();
    plot->flush();
    QApplication::processEvents();
    plot->flush();
    const QImage image = plot->grab().toImage();
    int coloured = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor pixel = image.pixelColor(x, y);
            coloured += std::abs(pixel.red() - colour.red()) +
                        std::abs(pixel.green() - colour.green()) +
                        std::abs(pixel.blue() - colour.blue()) <
                    60
                ? 1
                : 0;
        }
    }
    // Ten plateaus and their edges across most of the 600 px width.
    EXPECT_GT(coloured, 300);
    EXPECT_GT(plot->columns(), 300);
    EXPECT_LE(plot->columns(), 600);
}

TEST_P(TimeSeriesPlotTest, AnEqualAspectGivesBothAxesTheSameScale)
{
    std::unique_ptr<TimeSeriesPlot> plot(createTimeSeriesPlot(nullptr, GetParam()));
    plot->resize(400, 600); // taller than wide
    const int path = plot->addSeries("path");
    plot->setXOrder(XOrder::Unordered);
    plot->fitX();
    plot->setEqualAspect(true);
    plot->show();
    QApplication::processEvents();
    // An ellipse 140 mm wide and 40 mm high.
    std::vector<QPointF> ellipse;
    for (int i = 0; i <= 360; ++i) {
        const double a = i * 3.141592653589793 / 180.0;
        ellipse.emplace_back(50.0 + 70.0 * std::cos(a), 720.0 + 20.0 * std::sin(a));
    }
    plot->setData(path, ellipse);
    plot->flush();
    QApplication::processEvents();
    plot->flush();
    const auto [x0, x1] = plot->xRange();
    const auto [y0, y1] = plot->yRange();
    EXPECT_LE(x0, -20.0);
    EXPECT_GE(x1, 120.0);
    EXPECT_LE(y0, 700.0);
    EXPECT_GE(y1, 740.0);
    // The same units per pixel both ways: the spans are in the ratio of the plot area's height to
    // its width (about 3:2 in a 400 x 600 widget, axes and titles taken off), where the data alone
    // would give 140:40.
    const double ratio = (y1 - y0) / (x1 - x0);
    EXPECT_GT(ratio, 1.2);
    EXPECT_LT(ratio, 2.0);
    plot->setEqualAspect(false);
    plot->flush();
    EXPECT_LT(plot->yRange().second - plot->yRange().first, 100.0); // back to the data's own range
}

INSTANTIATE_TEST_SUITE_P(Renderers, TimeSeriesPlotTest,
    ::testing::Values(PlotRefresh::OnChange, PlotRefresh::PerFrame),
    [](const ::testing::TestParamInfo<PlotRefresh>& param) {
        return param.param == PlotRefresh::OnChange ? std::string("QtCharts")
                                                    : std::string("Painter");
    });

} // namespace
} // namespace genu::ui
