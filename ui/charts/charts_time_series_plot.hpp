#pragma once

// A DecimatingPlot drawn by Qt Charts (Qt 6.4): one QChartView, a QLineSeries per series, a
// QAreaSeries per band; limit lines and markers are painted over the chart, so that they cost no
// series. A flush hands each redrawn series to replace() once. Qt Charts lays out the axes and
// legend and strokes each series' hover shape on every replace(): fine for plots that change when
// the user acts (review, history, preview), too slow for the live view's 30 frames per second.

#include "ui/charts/decimating_plot.hpp"

#include <vector>

class QAreaSeries;
class QChart;
class QLineSeries;
class QValueAxis;

namespace genu::ui {

class ChartsPlotView;

class ChartsTimeSeriesPlot final : public DecimatingPlot {
public:
    explicit ChartsTimeSeriesPlot(QWidget* parent = nullptr);
    ~ChartsTimeSeriesPlot() override;

protected:
    void titlesChanged() override;
    void lineAdded(int line) override;
    void bandAdded(int band) override;
    void seriesCleared() override;
    void lineRedrawn(int line) override;
    void bandRedrawn(int band) override;
    void rangesShown(bool xMoved, bool yMoved) override;
    void overlayChanged() override;
    QRectF plotArea() const override;
    void changeEvent(QEvent* event) override;

private:
    struct Band {
        QAreaSeries* area = nullptr;
        QLineSeries* lower = nullptr;
        QLineSeries* upper = nullptr;
    };

    void applyPalette();

    ChartsPlotView* view_ = nullptr;
    QChart* chart_ = nullptr;
    QValueAxis* xAxis_ = nullptr;
    QValueAxis* yAxis_ = nullptr;
    std::vector<QLineSeries*> series_;
    std::vector<Band> bandSeries_;
};

} // namespace genu::ui
