#pragma once

// What every TimeSeriesPlot does whatever draws it: holds the series, bands, limit lines and
// markers; decides the shown x range (follow the latest window, fixed, fit) and y range (auto with
// hysteresis, or fixed); decimates the visible range of what changed to the plot's pixel columns;
// zooms and pans on the user's wheel, drag and keys. A renderer subclass draws the result: Qt
// Charts (charts_time_series_plot) or plain QPainter (painter_time_series_plot).

#include "ui/charts/time_series_plot.hpp"

#include <QList>
#include <QPen>
#include <QPoint>
#include <QRectF>

#include <utility>
#include <vector>

namespace genu::ui {

struct PlotLine {
    QString name;
    QPen pen;
    std::vector<QPointF> data; // as the caller set it
    QList<QPointF> drawn;      // decimated to the visible range and the pixel columns
    bool dirty = false;        // data changed since the last flush
};

struct PlotBand {
    QString name;
    QColor colour;
    PlotLine lower;
    PlotLine upper;
};

class DecimatingPlot : public TimeSeriesPlot {
public:
    using TimeSeriesPlot::TimeSeriesPlot;

    void setTitle(const QString& title) override;
    void setAxisTitles(const QString& xTitle, const QString& yTitle) override;
    int addSeries(const QString& name, QColor colour, Qt::PenStyle style) override;
    int addBand(const QString& name, QColor colour) override;
    int seriesCount() const override { return static_cast<int>(lines_.size()); }
    void clearSeries() override;

    void setData(int series, std::span<const QPointF> points) override;
    void setBandData(
        int band, std::span<const QPointF> lower, std::span<const QPointF> upper) override;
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
    void setEqualAspect(bool equal) override;

    XAxisMode xAxisMode() const override { return xMode_; }
    std::pair<double, double> xRange() const override { return shownX_; }
    std::pair<double, double> yRange() const override { return shownY_; }
    int columns() const override;
    QList<QPointF> drawnPoints(int series) const override;

    const QString& title() const noexcept { return title_; }
    const QString& xTitle() const noexcept { return xTitle_; }
    const QString& yTitle() const noexcept { return yTitle_; }
    const std::vector<PlotLine>& lines() const noexcept { return lines_; }
    const std::vector<PlotBand>& bands() const noexcept { return bands_; }
    const std::vector<LimitLine>& limitLines() const noexcept { return limits_; }
    const std::vector<PlotMarker>& markers() const noexcept { return markers_; }

protected:
    // The renderer's side.
    virtual void titlesChanged() = 0;
    virtual void lineAdded(int line) = 0;
    virtual void bandAdded(int band) = 0;
    virtual void seriesCleared() = 0;
    // After a flush: each redrawn line and band once, then the shown ranges (and whether they
    // moved).
    virtual void lineRedrawn(int line) = 0;
    virtual void bandRedrawn(int band) = 0;
    virtual void rangesShown(bool xMoved, bool yMoved) = 0;
    virtual void overlayChanged() = 0; // limit lines or markers
    // The plot area in the coordinates of the widget that receives the mouse (the canvas), or an
    // empty rectangle before the first layout.
    virtual QRectF plotArea() const = 0;

    // Zoom and pan take the keys of focusWidget and the mouse of canvas when the interaction is
    // ZoomPan.
    void handleInputOf(QWidget* focusWidget, QWidget* canvas);
    bool eventFilter(QObject* watched, QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void scheduleFlush();

private:
    QColor nextColour();
    std::pair<double, double> wantedXRange() const;
    void decimate(PlotLine& line, double xMin, double xMax, int columns) const;
    void updateYRange();
    void equaliseAspect();
    void userXRange(double min, double max);
    void zoomAround(double centreFraction, double factor);
    void pan(double fraction);
    double plotFraction(QPoint canvasPosition) const;

    QString title_;
    QString xTitle_;
    QString yTitle_;
    std::vector<PlotLine> lines_;
    std::vector<PlotBand> bands_;
    std::vector<LimitLine> limits_;
    std::vector<PlotMarker> markers_;
    QWidget* focusWidget_ = nullptr;
    QWidget* canvas_ = nullptr;
    LimitsInRange limitsInRange_ = LimitsInRange::Included;
    XOrder xOrder_ = XOrder::Increasing;
    XAxisMode xMode_ = XAxisMode::FollowLatest;
    YAxisMode yMode_ = YAxisMode::Auto;
    PlotInteraction interaction_ = PlotInteraction::None;
    double window_ = 10.0;
    std::pair<double, double> fixedX_{0.0, 1.0};
    std::pair<double, double> fixedY_{0.0, 1.0};
    std::pair<double, double> decimatedX_{0.0, 10.0}; // the range the lines were decimated to
    std::pair<double, double> shownX_{0.0, 10.0};     // that range, widened for an equal aspect
    std::pair<double, double> shownY_{0.0, 1.0};
    int shownColumns_ = 0;
    int colourIndex_ = 0;
    bool equalAspect_ = false;
    bool flushPending_ = false;
    bool panning_ = false;
    QPoint panFrom_;
};

} // namespace genu::ui
