#include "ui/charts/charts_time_series_plot.hpp"

#include "ui/charts/decimator.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLayout>
#include <QKeyEvent>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace genu::ui {

// Paints the limit lines and markers over the chart: one pass per repaint, no series, no layout.
class ChartsPlotView final : public QChartView {
public:
    ChartsPlotView(QChart* chart, const ChartsTimeSeriesPlot& plot, QWidget* parent)
        : QChartView(chart, parent), plot_(plot)
    {
    }

protected:
    void drawForeground(QPainter* painter, const QRectF& rect) override
    {
        QChartView::drawForeground(painter, rect);
        if (plot_.limitLines().empty() && plot_.markers().empty()) {
            return;
        }
        QChart* chart = this->chart();
        const QRectF area = chart->plotArea();
        const QColor text = palette().color(QPalette::Text);
        const QFontMetricsF metrics(font());
        painter->save();
        painter->setClipRect(chart->mapRectToScene(area));
        for (const LimitLine& line : plot_.limitLines()) {
            const QPointF at = chart->mapToScene(chart->mapToPosition(QPointF(0.0, line.y)));
            if (at.y() < chart->mapToScene(area.topLeft()).y() || at.y() > chart->mapToScene(area.bottomLeft()).y()) {
                continue;
            }
            const QColor colour = line.colour.isValid() ? line.colour : text;
            painter->setPen(QPen(colour, 1.5, Qt::DashLine));
            const QPointF left = chart->mapToScene(QPointF(area.left(), 0.0));
            const QPointF right = chart->mapToScene(QPointF(area.right(), 0.0));
            painter->drawLine(QPointF(left.x(), at.y()), QPointF(right.x(), at.y()));
            if (!line.label.isEmpty()) {
                const double width = metrics.horizontalAdvance(line.label);
                painter->drawText(QPointF(right.x() - width - 4.0, at.y() - 3.0), line.label);
            }
        }
        for (const PlotMarker& marker : plot_.markers()) {
            const QPointF at = chart->mapToScene(chart->mapToPosition(QPointF(marker.x, 0.0)));
            const QPointF top = chart->mapToScene(QPointF(0.0, area.top()));
            const QPointF bottom = chart->mapToScene(QPointF(0.0, area.bottom()));
            const QColor colour = marker.colour.isValid() ? marker.colour : text;
            painter->setPen(QPen(colour, 1.0, Qt::DotLine));
            painter->drawLine(QPointF(at.x(), top.y()), QPointF(at.x(), bottom.y()));
            if (!marker.label.isEmpty()) {
                painter->drawText(QPointF(at.x() + 3.0, top.y() + metrics.ascent() + 2.0), marker.label);
            }
        }
        painter->restore();
    }

private:
    const ChartsTimeSeriesPlot& plot_;
};

namespace {

// Okabe and Ito's colour-blind-safe sequence, legible on dark and light backgrounds.
constexpr std::array<QRgb, 6> kSeriesColours{0xff0072b2, 0xffd55e00, 0xff009e73, 0xffcc79a7, 0xffe69f00, 0xff56b4e9};

std::pair<double, double> extentOf(std::span<const QPointF> points, XOrder order)
{
    if (points.empty()) {
        return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    }
    if (order == XOrder::Increasing) {
        return {points.front().x(), points.back().x()};
    }
    const auto [low, high] = std::minmax_element(points.begin(), points.end(),
                                                 [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
    return {low->x(), high->x()};
}

// A step of 1, 2 or 5 times a power of ten near span / intervals: the tick interval people read.
double niceStep(double span, int intervals)
{
    if (!(span > 0.0) || !std::isfinite(span)) {
        return 1.0;
    }
    const double raw = span / intervals;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
    return nice * magnitude;
}

// Sets the range with ticks at multiples of a nice step (anchored at 0), so that labels read 0, 0.5,
// 1 and not 0.0317. Qt lays the ticks out on every change: the larger of the old and new steps goes
// first, so that no intermediate state asks for thousands of ticks (or, with dynamic ticks at their
// default interval of 0, for ever).
void setRangeWithNiceTicks(QValueAxis* axis, double min, double max)
{
    const double step = niceStep(max - min, 5);
    if (axis->tickType() != QValueAxis::TicksDynamic) {
        axis->setTickInterval(step);
        axis->setTickAnchor(0.0);
        axis->setTickType(QValueAxis::TicksDynamic);
    }
    if (step >= axis->tickInterval()) {
        axis->setTickInterval(step);
        axis->setRange(min, max);
    } else {
        axis->setRange(min, max);
        axis->setTickInterval(step);
    }
}

} // namespace

ChartsTimeSeriesPlot::ChartsTimeSeriesPlot(QWidget* parent) : TimeSeriesPlot(parent)
{
    chart_ = new QChart();
    chart_->setAnimationOptions(QChart::NoAnimation);
    chart_->setBackgroundRoundness(0.0);
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->layout()->setContentsMargins(0.0, 0.0, 0.0, 0.0);
    chart_->legend()->setAlignment(Qt::AlignBottom);
    chart_->legend()->setVisible(false);

    xAxis_ = new QValueAxis(chart_);
    yAxis_ = new QValueAxis(chart_);
    xAxis_->setLabelFormat("%g");
    yAxis_->setLabelFormat("%g");
    chart_->addAxis(xAxis_, Qt::AlignBottom);
    chart_->addAxis(yAxis_, Qt::AlignLeft);
    setRangeWithNiceTicks(xAxis_, 0.0, window_);
    setRangeWithNiceTicks(yAxis_, 0.0, 1.0);

    view_ = new ChartsPlotView(chart_, *this, this);
    view_->setRenderHint(QPainter::Antialiasing, true);
    view_->setFrameShape(QFrame::NoFrame);
    view_->setFocusPolicy(Qt::NoFocus);
    view_->viewport()->installEventFilter(this);
    view_->installEventFilter(this);
    installEventFilter(this); // keys sent to the plot itself while the view is its focus proxy

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
    setMinimumHeight(fontMetrics().height() * 8);
    applyPalette();
}

ChartsTimeSeriesPlot::~ChartsTimeSeriesPlot() = default;

QColor ChartsTimeSeriesPlot::nextColour()
{
    const QColor colour = QColor::fromRgb(kSeriesColours[static_cast<std::size_t>(colourIndex_) % kSeriesColours.size()]);
    ++colourIndex_;
    return colour;
}

void ChartsTimeSeriesPlot::setTitle(const QString& title)
{
    chart_->setTitle(title);
}

void ChartsTimeSeriesPlot::setAxisTitles(const QString& xTitle, const QString& yTitle)
{
    xAxis_->setTitleText(xTitle);
    yAxis_->setTitleText(yTitle);
}

int ChartsTimeSeriesPlot::addSeries(const QString& name, QColor colour, Qt::PenStyle style)
{
    Line line;
    line.series = new QLineSeries(chart_);
    line.series->setName(name);
    QPen pen(colour.isValid() ? colour : nextColour(), 2.0, style);
    pen.setCosmetic(true);
    line.series->setPen(pen);
    chart_->addSeries(line.series);
    line.series->attachAxis(xAxis_);
    line.series->attachAxis(yAxis_);
    series_.push_back(std::move(line));
    chart_->legend()->setVisible(series_.size() + bands_.size() > 1);
    applyPalette(); // legend labels of the new series
    return static_cast<int>(series_.size()) - 1;
}

int ChartsTimeSeriesPlot::addBand(const QString& name, QColor colour)
{
    Band band;
    band.area = new QAreaSeries(chart_);
    band.lower.series = new QLineSeries(band.area);
    band.upper.series = new QLineSeries(band.area);
    band.area->setLowerSeries(band.lower.series);
    band.area->setUpperSeries(band.upper.series);
    band.area->setName(name);
    QColor fill = colour.isValid() ? colour : nextColour();
    QPen edge(fill, 1.0);
    edge.setCosmetic(true);
    band.area->setPen(edge);
    fill.setAlpha(70);
    band.area->setBrush(fill);
    chart_->addSeries(band.area);
    band.area->attachAxis(xAxis_);
    band.area->attachAxis(yAxis_);
    bands_.push_back(std::move(band));
    chart_->legend()->setVisible(series_.size() + bands_.size() > 1);
    applyPalette();
    return static_cast<int>(bands_.size()) - 1;
}

void ChartsTimeSeriesPlot::setData(int series, std::span<const QPointF> points)
{
    Line& line = series_.at(static_cast<std::size_t>(series));
    line.data.assign(points.begin(), points.end());
    line.dirty = true;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setBandData(int band, std::span<const QPointF> lower, std::span<const QPointF> upper)
{
    Band& b = bands_.at(static_cast<std::size_t>(band));
    b.lower.data.assign(lower.begin(), lower.end());
    b.upper.data.assign(upper.begin(), upper.end());
    b.lower.dirty = true;
    b.upper.dirty = true;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setLimitLines(std::vector<LimitLine> lines, LimitsInRange inRange)
{
    limits_ = std::move(lines);
    limitsInRange_ = inRange;
    shownColumns_ = 0; // the y range may change
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setMarkers(std::vector<PlotMarker> markers)
{
    markers_ = std::move(markers);
    view_->viewport()->update();
}

void ChartsTimeSeriesPlot::scheduleFlush()
{
    if (flushPending_) {
        return;
    }
    flushPending_ = true;
    QMetaObject::invokeMethod(this, [this] { flush(); }, Qt::QueuedConnection);
}

std::pair<double, double> ChartsTimeSeriesPlot::wantedXRange() const
{
    if (xMode_ == XAxisMode::Fixed) {
        return fixedX_;
    }
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    const auto include = [&](const Line& line) {
        const auto [a, b] = extentOf(line.data, xOrder_);
        low = std::min(low, a);
        high = std::max(high, b);
    };
    for (const Line& line : series_) {
        include(line);
    }
    for (const Band& band : bands_) {
        include(band.lower);
        include(band.upper);
    }
    if (!(low <= high)) {
        return xMode_ == XAxisMode::FollowLatest ? std::pair{0.0, window_} : shownX_;
    }
    if (xMode_ == XAxisMode::FollowLatest && xOrder_ == XOrder::Increasing) {
        // The window starts at 0 until it is full, so that the trace grows from the left.
        return high <= window_ ? std::pair{0.0, window_} : std::pair{high - window_, high};
    }
    if (high - low <= 0.0) {
        const double half = std::max(std::abs(high) * 0.05, 0.5);
        return {low - half, high + half};
    }
    return {low, high};
}

void ChartsTimeSeriesPlot::decimate(Line& line, double xMin, double xMax, int columns)
{
    if (xOrder_ == XOrder::Unordered) {
        decimateStride(line.data, 2 * columns, line.drawn);
    } else {
        // The visible slice and one point either side, so that the line reaches the plot's edges.
        const auto byX = [](const QPointF& point, double x) { return point.x() < x; };
        const auto byXUpper = [](double x, const QPointF& point) { return x < point.x(); };
        auto first = std::lower_bound(line.data.begin(), line.data.end(), xMin, byX);
        auto last = std::upper_bound(first, line.data.end(), xMax, byXUpper);
        if (first != line.data.begin()) {
            --first;
        }
        if (last != line.data.end()) {
            ++last;
        }
        decimateMinMax(std::span<const QPointF>(first, last), columns, line.drawn);
    }
    line.series->replace(line.drawn);
    line.dirty = false;
}

void ChartsTimeSeriesPlot::flush()
{
    flushPending_ = false;
    const std::pair<double, double> range = wantedXRange();
    const int columnCount = columns();
    const bool moved = range != shownX_ || columnCount != shownColumns_;
    bool changed = moved;
    const auto refresh = [&](Line& line) {
        if (line.dirty || moved) {
            decimate(line, range.first, range.second, columnCount);
            changed = true;
        }
    };
    for (Line& line : series_) {
        refresh(line);
    }
    for (Band& band : bands_) {
        refresh(band.lower);
        refresh(band.upper);
    }
    if (range != shownX_) {
        setRangeWithNiceTicks(xAxis_, range.first, range.second);
        shownX_ = range;
    }
    shownColumns_ = columnCount;
    if (changed) {
        updateYRange();
    }
}

void ChartsTimeSeriesPlot::updateYRange()
{
    if (yMode_ == YAxisMode::Fixed) {
        if (yAxis_->min() != fixedY_.first || yAxis_->max() != fixedY_.second) {
            setRangeWithNiceTicks(yAxis_, fixedY_.first, fixedY_.second);
        }
        return;
    }
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    const auto include = [&](const QList<QPointF>& points) {
        for (const QPointF& point : points) {
            if (point.x() >= shownX_.first && point.x() <= shownX_.second) {
                low = std::min(low, point.y());
                high = std::max(high, point.y());
            }
        }
    };
    for (const Line& line : series_) {
        include(line.drawn);
    }
    for (const Band& band : bands_) {
        include(band.lower.drawn);
        include(band.upper.drawn);
    }
    if (limitsInRange_ == LimitsInRange::Included) {
        for (const LimitLine& line : limits_) {
            low = std::min(low, line.y);
            high = std::max(high, line.y);
        }
    }
    if (!(low <= high)) {
        return;
    }
    const double span = high - low;
    const double margin = span > 0.0 ? 0.06 * span : std::max(std::abs(high) * 0.1, 1e-3);
    // Rounded out to the tick step, so that the axis ends on a labelled tick.
    const double step = niceStep(high - low + 2.0 * margin, 5);
    const double wantedLow = std::floor((low - margin) / step) * step;
    const double wantedHigh = std::ceil((high + margin) / step) * step;
    // Hysteresis: the axis grows at once and shrinks only when the data fills less than half of it,
    // so that the labels do not jump every frame.
    const double shownLow = yAxis_->min();
    const double shownHigh = yAxis_->max();
    const bool inside = wantedLow >= shownLow && wantedHigh <= shownHigh;
    if (inside && (wantedHigh - wantedLow) > 0.5 * (shownHigh - shownLow)) {
        return;
    }
    setRangeWithNiceTicks(yAxis_, wantedLow, wantedHigh);
}

void ChartsTimeSeriesPlot::setXOrder(XOrder order)
{
    xOrder_ = order;
    shownColumns_ = 0;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::followLatest(double windowWidth)
{
    window_ = windowWidth > 0.0 ? windowWidth : window_;
    xMode_ = XAxisMode::FollowLatest;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setXRange(double min, double max)
{
    if (!(max > min)) {
        return;
    }
    fixedX_ = {min, max};
    xMode_ = XAxisMode::Fixed;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::fitX()
{
    xMode_ = XAxisMode::FitData;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setYRange(double min, double max)
{
    if (!(max > min)) {
        return;
    }
    fixedY_ = {min, max};
    yMode_ = YAxisMode::Fixed;
    shownColumns_ = 0;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setYAuto()
{
    yMode_ = YAxisMode::Auto;
    shownColumns_ = 0;
    scheduleFlush();
}

void ChartsTimeSeriesPlot::setInteraction(PlotInteraction interaction)
{
    interaction_ = interaction;
    view_->setFocusPolicy(interaction == PlotInteraction::ZoomPan ? Qt::StrongFocus : Qt::NoFocus);
    setFocusProxy(interaction == PlotInteraction::ZoomPan ? view_ : nullptr);
}

std::pair<double, double> ChartsTimeSeriesPlot::xRange() const
{
    return {xAxis_->min(), xAxis_->max()};
}

std::pair<double, double> ChartsTimeSeriesPlot::yRange() const
{
    return {yAxis_->min(), yAxis_->max()};
}

int ChartsTimeSeriesPlot::columns() const
{
    double width = chart_->plotArea().width();
    if (!(width > 1.0)) {
        width = std::max(static_cast<double>(this->width()) * 0.85, 320.0); // before the first layout
    }
    return std::max(1, static_cast<int>(std::ceil(width * devicePixelRatioF())));
}

QList<QPointF> ChartsTimeSeriesPlot::drawnPoints(int series) const
{
    return series_.at(static_cast<std::size_t>(series)).drawn;
}

void ChartsTimeSeriesPlot::resizeEvent(QResizeEvent* event)
{
    TimeSeriesPlot::resizeEvent(event);
    scheduleFlush(); // the plot area has a new number of columns once the chart has laid out
}

void ChartsTimeSeriesPlot::changeEvent(QEvent* event)
{
    TimeSeriesPlot::changeEvent(event);
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::FontChange) {
        applyPalette();
    }
}

void ChartsTimeSeriesPlot::applyPalette()
{
    const QPalette& colours = palette();
    const QColor text = colours.color(QPalette::Text);
    QColor grid = text;
    grid.setAlpha(40);
    QColor axisLine = text;
    axisLine.setAlpha(120);
    chart_->setBackgroundBrush(colours.color(QPalette::Base));
    chart_->setTitleBrush(text);
    chart_->setTitleFont(font());
    chart_->legend()->setLabelColor(text);
    chart_->legend()->setFont(font());
    for (QValueAxis* axis : {xAxis_, yAxis_}) {
        axis->setLabelsBrush(text);
        axis->setTitleBrush(text);
        axis->setLabelsFont(font());
        axis->setTitleFont(font());
        axis->setLinePenColor(axisLine);
        axis->setGridLineColor(grid);
    }
    view_->setBackgroundBrush(colours.color(QPalette::Base));
}

double ChartsTimeSeriesPlot::plotFraction(QPoint viewportPosition) const
{
    const QPointF inChart = chart_->mapFromScene(view_->mapToScene(viewportPosition));
    const QRectF area = chart_->plotArea();
    if (!(area.width() > 0.0)) {
        return 0.5;
    }
    return std::clamp((inChart.x() - area.left()) / area.width(), 0.0, 1.0);
}

void ChartsTimeSeriesPlot::userXRange(double min, double max)
{
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) {
        return;
    }
    fixedX_ = {min, max};
    xMode_ = XAxisMode::Fixed;
    flush();
    emit xRangeChanged(min, max);
}

void ChartsTimeSeriesPlot::zoomAround(double centreFraction, double factor)
{
    const auto [min, max] = shownX_;
    const double centre = min + centreFraction * (max - min);
    userXRange(centre - (centre - min) * factor, centre + (max - centre) * factor);
}

void ChartsTimeSeriesPlot::pan(double fraction)
{
    const auto [min, max] = shownX_;
    const double shift = fraction * (max - min);
    userXRange(min + shift, max + shift);
}

bool ChartsTimeSeriesPlot::eventFilter(QObject* watched, QEvent* event)
{
    if (interaction_ != PlotInteraction::ZoomPan) {
        return TimeSeriesPlot::eventFilter(watched, event);
    }
    switch (event->type()) {
    case QEvent::Wheel: {
        const auto* wheel = static_cast<QWheelEvent*>(event);
        const double steps = wheel->angleDelta().y() / 120.0;
        if (steps != 0.0) {
            zoomAround(plotFraction(wheel->position().toPoint()), std::pow(1.25, -steps));
        }
        return true;
    }
    case QEvent::MouseButtonPress: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton) {
            panning_ = true;
            panFrom_ = mouse->position().toPoint();
            return true;
        }
        break;
    }
    case QEvent::MouseMove: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (panning_) {
            const QPoint now = mouse->position().toPoint();
            const double width = chart_->plotArea().width();
            if (width > 0.0) {
                pan(-static_cast<double>(now.x() - panFrom_.x()) / width);
            }
            panFrom_ = now;
            return true;
        }
        break;
    }
    case QEvent::MouseButtonRelease:
        panning_ = false;
        break;
    case QEvent::MouseButtonDblClick:
        fitX();
        flush();
        emit xRangeChanged(shownX_.first, shownX_.second);
        return true;
    case QEvent::KeyPress: {
        const auto* key = static_cast<QKeyEvent*>(event);
        switch (key->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomAround(0.5, 0.8);
            return true;
        case Qt::Key_Minus:
            zoomAround(0.5, 1.25);
            return true;
        case Qt::Key_Left:
            pan(-0.1);
            return true;
        case Qt::Key_Right:
            pan(0.1);
            return true;
        case Qt::Key_Home:
            fitX();
            flush();
            emit xRangeChanged(shownX_.first, shownX_.second);
            return true;
        default:
            break;
        }
        break;
    }
    default:
        break;
    }
    return TimeSeriesPlot::eventFilter(watched, event);
}

} // namespace genu::ui
