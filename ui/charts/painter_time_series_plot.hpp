#pragma once

// A DecimatingPlot that paints itself with QPainter: title, axes with nice ticks and grid, one
// polyline per series, filled bands, limit lines, markers and a legend row. Everything a frame
// needs is in the decimated points; a repaint maps them to pixels into buffers kept between
// frames and draws them with one-pixel cosmetic pens, which the raster engine draws without
// stroking a path. The live view uses it: its five plots repaint 30 times a second.

#include "ui/charts/decimating_plot.hpp"

#include <QPolygonF>

#include <vector>

namespace genu::ui {

class PainterTimeSeriesPlot final : public DecimatingPlot {
public:
    explicit PainterTimeSeriesPlot(QWidget* parent = nullptr);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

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
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    // The plot area and the tick labels' room, from the font and the y labels' width.
    void layOut();
    QPointF toPixel(const QPointF& point) const;
    void drawAxes(QPainter& painter) const;
    void drawBands(QPainter& painter);
    void drawLines(QPainter& painter);
    void drawOverlay(QPainter& painter) const;
    void drawLegend(QPainter& painter) const;
    bool hasLegend() const;

    QRectF area_;
    double yLabelWidth_ = 0.0;
    std::vector<double> xTicks_;
    std::vector<double> yTicks_;
    QPolygonF polyline_; // reused by every repaint: no allocation once it has grown
};

} // namespace genu::ui
