#include "ui/charts/painter_time_series_plot.hpp"

#include "ui/charts/axis_ticks.hpp"

#include <QEvent>
#include <QPaintEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace genu::ui {

namespace {

constexpr int kTickIntervals = 5;
constexpr int kBandAlpha = 70;

QString tickLabel(double value) { return QString::number(value, 'g', 6); }

// An opaque colour a fraction of the way from one to the other. Grid lines drawn in a translucent
// colour go through Qt's blending fills, which hand each line to a thread pool: most of a frame's
// time went into waking and waiting for it.
QColor mixed(const QColor& from, const QColor& to, double fraction)
{
    const auto channel = [&](int a, int b) {
        return static_cast<int>(std::lround(a + (b - a) * fraction));
    };
    return QColor(channel(from.red(), to.red()), channel(from.green(), to.green()),
        channel(from.blue(), to.blue()));
}

} // namespace

PainterTimeSeriesPlot::PainterTimeSeriesPlot(QWidget* parent) : DecimatingPlot(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent); // paintEvent fills every pixel: Qt need not clear first
    setFocusPolicy(Qt::NoFocus);
    setMinimumHeight(fontMetrics().height() * 8);
    handleInputOf(this, this);
    layOut();
}

QSize PainterTimeSeriesPlot::sizeHint() const
{
    const int line = fontMetrics().height();
    return {line * 28, line * 16};
}

QSize PainterTimeSeriesPlot::minimumSizeHint() const
{
    const int line = fontMetrics().height();
    return {line * 12, line * 8};
}

void PainterTimeSeriesPlot::titlesChanged()
{
    layOut();
    update();
}

void PainterTimeSeriesPlot::lineAdded(int)
{
    layOut();
    update();
}

void PainterTimeSeriesPlot::bandAdded(int)
{
    layOut();
    update();
}

void PainterTimeSeriesPlot::seriesCleared()
{
    layOut();
    update();
}

void PainterTimeSeriesPlot::lineRedrawn(int) { }

void PainterTimeSeriesPlot::bandRedrawn(int) { }

void PainterTimeSeriesPlot::rangesShown(bool xMoved, bool yMoved)
{
    if (xMoved || yMoved) {
        layOut();
    }
    update();
}

void PainterTimeSeriesPlot::overlayChanged() { update(); }

QRectF PainterTimeSeriesPlot::plotArea() const { return area_; }

void PainterTimeSeriesPlot::resizeEvent(QResizeEvent* event)
{
    layOut();
    DecimatingPlot::resizeEvent(event);
}

void PainterTimeSeriesPlot::changeEvent(QEvent* event)
{
    DecimatingPlot::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        layOut();
    }
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange) {
        update();
    }
}

bool PainterTimeSeriesPlot::hasLegend() const { return lines().size() + bands().size() > 1; }

void PainterTimeSeriesPlot::layOut()
{
    const QFontMetricsF metrics(font());
    const double line = metrics.height();
    const double gap = std::ceil(line * 0.4);
    const auto [x0, x1] = xRange();
    const auto [y0, y1] = yRange();
    xTicks_ = tickValues(x0, x1, niceTickStep(x1 - x0, kTickIntervals));
    yTicks_ = tickValues(y0, y1, niceTickStep(y1 - y0, kTickIntervals));
    yLabelWidth_ = 0.0;
    for (const double y : yTicks_) {
        yLabelWidth_ = std::max(yLabelWidth_, metrics.horizontalAdvance(tickLabel(y)));
    }
    const double top = gap + (title().isEmpty() ? 0.0 : line + gap);
    double bottom = gap + line; // x tick labels
    bottom += xTitle().isEmpty() ? 0.0 : line;
    bottom += hasLegend() ? line + gap : 0.0;
    const double left = gap + (yTitle().isEmpty() ? 0.0 : line + gap) + yLabelWidth_ + gap;
    const double right = gap + metrics.horizontalAdvance(tickLabel(x1)) / 2.0;
    area_ = QRectF(
        left, top, std::max(1.0, width() - left - right), std::max(1.0, height() - top - bottom));
}

QPointF PainterTimeSeriesPlot::toPixel(const QPointF& point) const
{
    const auto [x0, x1] = xRange();
    const auto [y0, y1] = yRange();
    const double fx = x1 > x0 ? (point.x() - x0) / (x1 - x0) : 0.5;
    const double fy = y1 > y0 ? (point.y() - y0) / (y1 - y0) : 0.5;
    return {area_.left() + fx * area_.width(), area_.bottom() - fy * area_.height()};
}

void PainterTimeSeriesPlot::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Base));
    drawAxes(painter);
    painter.save();
    painter.setClipRect(area_.adjusted(-1.0, -1.0, 1.0, 1.0));
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawBands(painter);
    drawLines(painter);
    drawOverlay(painter);
    painter.restore();
    drawLegend(painter);
}

void PainterTimeSeriesPlot::drawAxes(QPainter& painter) const
{
    const QColor text = palette().color(QPalette::Text);
    const QColor base = palette().color(QPalette::Base);
    const QColor grid = mixed(base, text, 40.0 / 255.0);
    const QColor axisLine = mixed(base, text, 120.0 / 255.0);
    const QFontMetricsF metrics(font());
    const double line = metrics.height();
    const double gap = std::ceil(line * 0.4);

    painter.setPen(text);
    // Titles longer than the room they have (a narrow plot, a longer language) end in an ellipsis
    // rather than running off both edges.
    if (!title().isEmpty()) {
        painter.drawText(QRectF(0.0, gap, width(), line), Qt::AlignHCenter | Qt::AlignVCenter,
            metrics.elidedText(title(), Qt::ElideRight, width() - 2.0 * gap));
    }
    QPen gridPen(grid, 1.0);
    gridPen.setCosmetic(true);
    for (const double x : xTicks_) {
        const double px = toPixel({x, 0.0}).x();
        painter.setPen(gridPen);
        painter.drawLine(QPointF(px, area_.top()), QPointF(px, area_.bottom()));
        painter.setPen(text);
        const QString label = tickLabel(x);
        const double w = metrics.horizontalAdvance(label);
        painter.drawText(QPointF(px - w / 2.0, area_.bottom() + metrics.ascent() + 2.0), label);
    }
    for (const double y : yTicks_) {
        const double py = toPixel({0.0, y}).y();
        painter.setPen(gridPen);
        painter.drawLine(QPointF(area_.left(), py), QPointF(area_.right(), py));
        painter.setPen(text);
        const QString label = tickLabel(y);
        const double w = metrics.horizontalAdvance(label);
        painter.drawText(QPointF(area_.left() - gap - w, py + metrics.ascent() / 2.0 - 1.0), label);
    }
    QPen axisPen(axisLine, 1.0);
    axisPen.setCosmetic(true);
    painter.setPen(axisPen);
    painter.drawLine(area_.bottomLeft(), area_.bottomRight());
    painter.drawLine(area_.bottomLeft(), area_.topLeft());

    painter.setPen(text);
    if (!xTitle().isEmpty()) {
        painter.drawText(QRectF(area_.left(), area_.bottom() + line + 2.0, area_.width(), line),
            Qt::AlignHCenter | Qt::AlignVCenter,
            metrics.elidedText(xTitle(), Qt::ElideRight, area_.width()));
    }
    if (!yTitle().isEmpty()) {
        painter.save();
        painter.translate(gap, area_.center().y());
        painter.rotate(-90.0);
        painter.drawText(QRectF(-area_.height() / 2.0, 0.0, area_.height(), line),
            Qt::AlignHCenter | Qt::AlignVCenter,
            metrics.elidedText(yTitle(), Qt::ElideRight, area_.height()));
        painter.restore();
    }
}

void PainterTimeSeriesPlot::drawBands(QPainter& painter)
{
    for (const PlotBand& band : bands()) {
        if (band.lower.drawn.isEmpty() || band.upper.drawn.isEmpty()) {
            continue;
        }
        polyline_.clear();
        for (const QPointF& p : band.lower.drawn) {
            polyline_.append(toPixel(p));
        }
        for (auto p = band.upper.drawn.crbegin(); p != band.upper.drawn.crend(); ++p) {
            polyline_.append(toPixel(*p));
        }
        QColor fill = band.colour;
        fill.setAlpha(kBandAlpha);
        painter.setPen(Qt::NoPen);
        painter.setBrush(fill);
        painter.drawPolygon(polyline_);
    }
    painter.setBrush(Qt::NoBrush);
}

void PainterTimeSeriesPlot::drawLines(QPainter& painter)
{
    for (const PlotLine& line : lines()) {
        if (line.drawn.size() < 2) {
            continue;
        }
        polyline_.resize(line.drawn.size());
        for (qsizetype i = 0; i < line.drawn.size(); ++i) {
            polyline_[i] = toPixel(line.drawn[i]);
        }
        painter.setPen(line.pen);
        painter.drawPolyline(polyline_);
    }
}

void PainterTimeSeriesPlot::drawOverlay(QPainter& painter) const
{
    const QColor text = palette().color(QPalette::Text);
    const QFontMetricsF metrics(font());
    for (const LimitLine& limit : limitLines()) {
        const double py = toPixel({0.0, limit.y}).y();
        if (py < area_.top() || py > area_.bottom()) {
            continue;
        }
        const QColor colour = limit.colour.isValid() ? limit.colour : text;
        painter.setPen(QPen(colour, 1.5, Qt::DashLine));
        painter.drawLine(QPointF(area_.left(), py), QPointF(area_.right(), py));
        if (!limit.label.isEmpty()) {
            const double w = metrics.horizontalAdvance(limit.label);
            painter.drawText(QPointF(area_.right() - w - 4.0, py - 3.0), limit.label);
        }
    }
    for (const PlotMarker& marker : markers()) {
        const double px = toPixel({marker.x, 0.0}).x();
        const QColor colour = marker.colour.isValid() ? marker.colour : text;
        painter.setPen(QPen(colour, 1.0, Qt::DotLine));
        painter.drawLine(QPointF(px, area_.top()), QPointF(px, area_.bottom()));
        if (!marker.label.isEmpty()) {
            painter.drawText(QPointF(px + 3.0, area_.top() + metrics.ascent() + 2.0), marker.label);
        }
    }
}

void PainterTimeSeriesPlot::drawLegend(QPainter& painter) const
{
    if (!hasLegend()) {
        return;
    }
    const QFontMetricsF metrics(font());
    const double line = metrics.height();
    const double swatch = line * 1.2;
    const double y = height() - std::ceil(line * 0.4) - line / 2.0;
    // Entries centred in one row: bands first, as Qt Charts lists them where added.
    double total = 0.0;
    const auto advance = [&](const QString& name) {
        return swatch + 4.0 + metrics.horizontalAdvance(name) + line;
    };
    for (const PlotBand& band : bands()) {
        total += advance(band.name);
    }
    for (const PlotLine& l : lines()) {
        total += advance(l.name);
    }
    double x = std::max(0.0, (width() - total) / 2.0);
    const QColor text = palette().color(QPalette::Text);
    for (const PlotBand& band : bands()) {
        QColor fill = band.colour;
        fill.setAlpha(kBandAlpha * 2);
        painter.fillRect(QRectF(x, y - line / 4.0, swatch, line / 2.0), fill);
        painter.setPen(text);
        painter.drawText(QPointF(x + swatch + 4.0, y + metrics.ascent() / 2.0 - 1.0), band.name);
        x += advance(band.name);
    }
    for (const PlotLine& l : lines()) {
        QPen pen = l.pen;
        pen.setWidthF(2.0);
        pen.setCosmetic(true);
        painter.setPen(pen);
        painter.drawLine(QPointF(x, y), QPointF(x + swatch, y));
        painter.setPen(text);
        painter.drawText(QPointF(x + swatch + 4.0, y + metrics.ascent() / 2.0 - 1.0), l.name);
        x += advance(l.name);
    }
}

} // namespace genu::ui
