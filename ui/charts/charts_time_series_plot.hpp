#pragma once

// TimeSeriesPlot over Qt Charts (Qt 6.4): one QChartView, a QLineSeries per series, a QAreaSeries
// per band; limit lines and markers are painted over the chart, so that they cost no series. Each
// flush() decimates the visible range of what changed and calls replace() once per series.

#include "ui/charts/time_series_plot.hpp"

#include <QList>
#include <QPoint>

#include <utility>
#include <vector>

class QAreaSeries;
class QChart;
class QLineSeries;
class QValueAxis;

namespace genu::ui {

class ChartsPlotView;

class ChartsTimeSeriesPlot final : public TimeSeriesPlot {
    Q_OBJECT
public:
    explicit ChartsTimeSeriesPlot(QWidget* parent = nullptr);
    ~ChartsTimeSeriesPlot() override;

    void setTitle(const QString& title) override;
    void setAxisTitles(const QString& xTitle, const QString& yTitle) override;
    int addSeries(const QString& name, QColor colour, Qt::PenStyle style) override;
    int addBand(const QString& name, QColor colour) override;
    int seriesCount() const override { return static_cast<int>(series_.size()); }

    void setData(int series, std::span<const QPointF> points) override;
    void setBandData(int band, std::span<const QPointF> lower, std::span<const QPointF> upper) override;
    void setLimitLines(std::vector<LimitLine> lines, LimitsInRange inRange) override;
    void setMarkers(std::vector<PlotMarker> markers) override;
    void flush() override;

    void setXOrder(XOrder order) override;
    void followLatest(double windowWidth) override;
    void setXRange(double min, double max) override;
    void fitX() override;
    void setYRange(double min, double max) override;
    void setYAuto() override;
    void setInteraction(PlotInteraction interaction) override;

    XAxisMode xAxisMode() const override { return xMode_; }
    std::pair<double, double> xRange() const override;
    std::pair<double, double> yRange() const override;
    int columns() const override;
    QList<QPointF> drawnPoints(int series) const override;

    // For the overlay painter.
    const std::vector<LimitLine>& limitLines() const noexcept { return limits_; }
    const std::vector<PlotMarker>& markers() const noexcept { return markers_; }

protected:
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Line {
        QLineSeries* series = nullptr;
        std::vector<QPointF> data;
        QList<QPointF> drawn;
        bool dirty = false;
    };
    struct Band {
        QAreaSeries* area = nullptr;
        Line lower;
        Line upper;
    };

    QColor nextColour();
    void scheduleFlush();
    void applyPalette();
    std::pair<double, double> wantedXRange() const;
    void decimate(Line& line, double xMin, double xMax, int columns);
    void updateYRange();
    void userXRange(double min, double max);
    void zoomAround(double centre, double factor);
    void pan(double fraction);
    double plotFraction(QPoint viewportPosition) const;

    ChartsPlotView* view_ = nullptr;
    QChart* chart_ = nullptr;
    QValueAxis* xAxis_ = nullptr;
    QValueAxis* yAxis_ = nullptr;
    std::vector<Line> series_;
    std::vector<Band> bands_;
    std::vector<LimitLine> limits_;
    std::vector<PlotMarker> markers_;
    LimitsInRange limitsInRange_ = LimitsInRange::Included;
    XOrder xOrder_ = XOrder::Increasing;
    XAxisMode xMode_ = XAxisMode::FollowLatest;
    YAxisMode yMode_ = YAxisMode::Auto;
    PlotInteraction interaction_ = PlotInteraction::None;
    double window_ = 10.0;
    std::pair<double, double> fixedX_{0.0, 1.0};
    std::pair<double, double> fixedY_{0.0, 1.0};
    std::pair<double, double> shownX_{0.0, 1.0};
    int shownColumns_ = 0;
    int colourIndex_ = 0;
    bool flushPending_ = false;
    bool panning_ = false;
    QPoint panFrom_;
};

} // namespace genu::ui
