#pragma once

// The small plotting interface every page draws through (architecture.md, GUI ring): the chart
// library sits behind it, so that moving from Qt Charts (Qt 6.4, deprecated from Qt 6.10) to Qt
// Graphs touches one renderer file (ui/charts/decimating_plot.hpp holds what does not draw). A plot
// holds named series; the caller replaces a series' points once per frame (setData) and the plot
// draws at most two points per pixel column of the visible x range (min/max decimation,
// ui/charts/decimator.hpp), so a 10 s window at 1 kHz costs the chart library what a screen width
// of points costs.
//
// Usage (live view): addSeries() once, then each frame setData() for every series and flush().
// Usage (review): setData() once with the whole recording, setInteraction(ZoomPan); the plot
// re-decimates the visible range on zoom and pan and says so with xRangeChanged().

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <span>
#include <utility>
#include <vector>

namespace genu::ui {

enum class XAxisMode {
    FollowLatest, // [latest x - window, latest x]: the live view's time window
    Fixed,        // what setXRange() set, or where zoom and pan left it
    FitData,      // everything the series hold
};

enum class YAxisMode {
    Auto,  // fits the visible points, bands and (unless excluded) limit lines, with a margin
    Fixed, // what setYRange() set
};

enum class XOrder {
    Increasing, // a time series: x never decreases (decimated per pixel column)
    Unordered,  // a path in the plane, e.g. the pose's x-z trace (thinned by stride)
};

enum class PlotInteraction {
    None,    // the live view: the window moves by itself
    ZoomPan, // wheel or +/- zooms x, drag or arrows pans, double click or Home shows all
};

enum class LimitsInRange { Included, Excluded };

// A horizontal line at a fixed y (a force limit, a tracking-error threshold).
struct LimitLine {
    double y = 0.0;
    QString label;
    QColor colour; // invalid: the palette's text colour
};

// A vertical line at an x (an event, an annotation on the timeline).
struct PlotMarker {
    double x = 0.0;
    QString label;
    QColor colour; // invalid: the palette's text colour
};

class TimeSeriesPlot : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;

    virtual void setTitle(const QString& title) = 0;
    virtual void setAxisTitles(const QString& xTitle, const QString& yTitle) = 0;

    // Adds a series drawn as a line; returns its index (0, 1, ... in the order added). An invalid
    // colour takes the next colour of a colour-blind-safe sequence readable on dark and light.
    virtual int addSeries(
        const QString& name, QColor colour = {}, Qt::PenStyle style = Qt::SolidLine) = 0;
    // Adds an uncertainty band (a filled area between a lower and an upper curve); returns its
    // index.
    virtual int addBand(const QString& name, QColor colour = {}) = 0;
    virtual int seriesCount() const = 0;
    // Removes every series and band: the next added is index 0 again, with the first colour. The
    // axes, ranges, limit lines and markers stay (a page showing another signal in the same plot).
    virtual void clearSeries() = 0;

    // Replaces a series' points (copied; x increasing unless XOrder::Unordered). Call once per
    // frame for each series, then flush(); without flush() the plot redraws at the next event loop
    // turn.
    virtual void setData(int series, std::span<const QPointF> points) = 0;
    // Replaces a band: lower and upper each x increasing (they need not share x values).
    virtual void setBandData(
        int band, std::span<const QPointF> lower, std::span<const QPointF> upper) = 0;
    virtual void setLimitLines(
        std::vector<LimitLine> lines, LimitsInRange inRange = LimitsInRange::Included) = 0;
    virtual void setMarkers(std::vector<PlotMarker> markers) = 0;
    // Decimates what changed and hands it to the chart library (one replace() per changed series).
    virtual void flush() = 0;

    virtual void setXOrder(XOrder order) = 0;
    virtual void followLatest(double windowWidth) = 0;  // XAxisMode::FollowLatest
    virtual void setXRange(double min, double max) = 0; // XAxisMode::Fixed
    virtual void fitX() = 0;                            // XAxisMode::FitData
    virtual void setYRange(double min, double max) = 0; // YAxisMode::Fixed
    virtual void setYAuto() = 0;                        // YAxisMode::Auto
    virtual void setInteraction(PlotInteraction interaction) = 0;
    // One unit of x takes as many pixels as one unit of y (a path in the plane keeps its shape):
    // the shorter of the two ranges widens about its centre.
    virtual void setEqualAspect(bool equal) = 0;

    virtual XAxisMode xAxisMode() const = 0;
    virtual std::pair<double, double> xRange() const = 0; // what is shown now
    virtual std::pair<double, double> yRange() const = 0;
    // The pixel columns the data is decimated to (device pixels of the plot area, at least 1).
    virtual int columns() const = 0;
    // What the chart library draws for a series after the last flush (decimated, visible range).
    virtual QList<QPointF> drawnPoints(int series) const = 0;

signals:
    // The shown x range changed by zoom or pan (not by followLatest): linked plots follow it.
    void xRangeChanged(double min, double max);
};

// How often a plot's data changes, which decides what draws it (both behave the same through this
// interface; tests/ui/time_series_plot_test.cpp runs its checks on both).
enum class PlotRefresh {
    OnChange, // when the user acts (review, history, preview): Qt Charts, with its layout and
              // legend
    PerFrame, // about 30 times a second (the live view): painted directly, a few ms per frame for
              // five plots where Qt Charts strokes every series' hover shape on each replace()
};

// A plot owned by parent like any widget.
TimeSeriesPlot* createTimeSeriesPlot(
    QWidget* parent = nullptr, PlotRefresh refresh = PlotRefresh::OnChange);

} // namespace genu::ui
