#include "ui/charts/decimating_plot.hpp"

#include "ui/charts/axis_ticks.hpp"
#include "ui/charts/decimator.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace genu::ui {

namespace {

// Okabe and Ito's colour-blind-safe sequence, legible on dark and light backgrounds.
constexpr std::array<QRgb, 6> kSeriesColours{
    0xff0072b2, 0xffd55e00, 0xff009e73, 0xffcc79a7, 0xffe69f00, 0xff56b4e9};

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

} // namespace

QColor DecimatingPlot::nextColour()
{
    const QColor colour = QColor::fromRgb(
        kSeriesColours[static_cast<std::size_t>(colourIndex_) % kSeriesColours.size()]);
    ++colourIndex_;
    return colour;
}

void DecimatingPlot::setTitle(const QString& title)
{
    title_ = title;
    titlesChanged();
}

void DecimatingPlot::setAxisTitles(const QString& xTitle, const QString& yTitle)
{
    xTitle_ = xTitle;
    yTitle_ = yTitle;
    titlesChanged();
}

int DecimatingPlot::addSeries(const QString& name, QColor colour, Qt::PenStyle style)
{
    PlotLine line;
    line.name = name;
    line.pen = QPen(colour.isValid() ? colour : nextColour(), 1.0, style);
    line.pen.setCosmetic(true);
    lines_.push_back(std::move(line));
    lineAdded(static_cast<int>(lines_.size()) - 1);
    return static_cast<int>(lines_.size()) - 1;
}

int DecimatingPlot::addBand(const QString& name, QColor colour)
{
    PlotBand band;
    band.name = name;
    band.colour = colour.isValid() ? colour : nextColour();
    bands_.push_back(std::move(band));
    bandAdded(static_cast<int>(bands_.size()) - 1);
    return static_cast<int>(bands_.size()) - 1;
}

void DecimatingPlot::clearSeries()
{
    lines_.clear();
    bands_.clear();
    colourIndex_ = 0;
    seriesCleared();
}

void DecimatingPlot::setData(int series, std::span<const QPointF> points)
{
    PlotLine& line = lines_.at(static_cast<std::size_t>(series));
    line.data.assign(points.begin(), points.end());
    line.dirty = true;
    scheduleFlush();
}

void DecimatingPlot::setBandData(
    int band, std::span<const QPointF> lower, std::span<const QPointF> upper)
{
    PlotBand& b = bands_.at(static_cast<std::size_t>(band));
    b.lower.data.assign(lower.begin(), lower.end());
    b.upper.data.assign(upper.begin(), upper.end());
    b.lower.dirty = true;
    b.upper.dirty = true;
    scheduleFlush();
}

void DecimatingPlot::setLimitLines(std::vector<LimitLine> lines, LimitsInRange inRange)
{
    limits_ = std::move(lines);
    limitsInRange_ = inRange;
    shownColumns_ = 0; // the y range may change
    overlayChanged();
    scheduleFlush();
}

void DecimatingPlot::setMarkers(std::vector<PlotMarker> markers)
{
    markers_ = std::move(markers);
    overlayChanged();
}

void DecimatingPlot::scheduleFlush()
{
    if (flushPending_) {
        return;
    }
    flushPending_ = true;
    QMetaObject::invokeMethod(
        this, [this] { flush(); }, Qt::QueuedConnection);
}

std::pair<double, double> DecimatingPlot::wantedXRange() const
{
    if (xMode_ == XAxisMode::Fixed) {
        return fixedX_;
    }
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    const auto include = [&](const PlotLine& line) {
        const auto [a, b] = extentOf(line.data, xOrder_);
        low = std::min(low, a);
        high = std::max(high, b);
    };
    for (const PlotLine& line : lines_) {
        include(line);
    }
    for (const PlotBand& band : bands_) {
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

void DecimatingPlot::decimate(PlotLine& line, double xMin, double xMax, int columnCount) const
{
    if (xOrder_ == XOrder::Unordered) {
        decimateStride(line.data, 2 * columnCount, line.drawn);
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
        decimateMinMax(std::span<const QPointF>(first, last), columnCount, line.drawn);
    }
    line.dirty = false;
}

void DecimatingPlot::flush()
{
    flushPending_ = false;
    const std::pair<double, double> range = wantedXRange();
    const int columnCount = columns();
    const bool moved = range != decimatedX_ || columnCount != shownColumns_;
    decimatedX_ = range;
    shownColumns_ = columnCount;
    bool changed = moved;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
        if (lines_[i].dirty || moved) {
            decimate(lines_[i], range.first, range.second, columnCount);
            lineRedrawn(static_cast<int>(i));
            changed = true;
        }
    }
    for (std::size_t i = 0; i < bands_.size(); ++i) {
        PlotBand& band = bands_[i];
        if (band.lower.dirty || band.upper.dirty || moved) {
            decimate(band.lower, range.first, range.second, columnCount);
            decimate(band.upper, range.first, range.second, columnCount);
            bandRedrawn(static_cast<int>(i));
            changed = true;
        }
    }
    if (!changed) {
        return;
    }
    const std::pair<double, double> xBefore = shownX_;
    const std::pair<double, double> yBefore = shownY_;
    shownX_ = range;
    updateYRange();
    if (equalAspect_) {
        equaliseAspect();
    }
    rangesShown(shownX_ != xBefore, shownY_ != yBefore);
}

void DecimatingPlot::equaliseAspect()
{
    const QRectF area = plotArea();
    const double xSpan = shownX_.second - shownX_.first;
    const double ySpan = shownY_.second - shownY_.first;
    if (!(area.width() > 1.0) || !(area.height() > 1.0) || !(xSpan > 0.0) || !(ySpan > 0.0)) {
        return;
    }
    const double xPerPixel = xSpan / area.width();
    const double yPerPixel = ySpan / area.height();
    const auto widen = [](std::pair<double, double>& range, double span) {
        const double centre = 0.5 * (range.first + range.second);
        range = {centre - 0.5 * span, centre + 0.5 * span};
    };
    if (xPerPixel > yPerPixel) {
        widen(shownY_, xPerPixel * area.height());
    } else if (yPerPixel > xPerPixel) {
        widen(shownX_, yPerPixel * area.width());
    }
}

void DecimatingPlot::updateYRange()
{
    if (yMode_ == YAxisMode::Fixed) {
        shownY_ = fixedY_;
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
    for (const PlotLine& line : lines_) {
        include(line.drawn);
    }
    for (const PlotBand& band : bands_) {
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
    const double step = niceTickStep(high - low + 2.0 * margin, 5);
    const double wantedLow = std::floor((low - margin) / step) * step;
    const double wantedHigh = std::ceil((high + margin) / step) * step;
    // Hysteresis: the axis grows at once and shrinks only when the data fills less than half of it,
    // so that the labels do not jump every frame.
    const bool inside = wantedLow >= shownY_.first && wantedHigh <= shownY_.second;
    if (inside && (wantedHigh - wantedLow) > 0.5 * (shownY_.second - shownY_.first)) {
        return;
    }
    shownY_ = {wantedLow, wantedHigh};
}

void DecimatingPlot::setXOrder(XOrder order)
{
    xOrder_ = order;
    shownColumns_ = 0;
    scheduleFlush();
}

void DecimatingPlot::followLatest(double windowWidth)
{
    window_ = windowWidth > 0.0 ? windowWidth : window_;
    xMode_ = XAxisMode::FollowLatest;
    scheduleFlush();
}

void DecimatingPlot::setXRange(double min, double max)
{
    if (!(max > min)) {
        return;
    }
    fixedX_ = {min, max};
    xMode_ = XAxisMode::Fixed;
    scheduleFlush();
}

void DecimatingPlot::fitX()
{
    xMode_ = XAxisMode::FitData;
    scheduleFlush();
}

void DecimatingPlot::setYRange(double min, double max)
{
    if (!(max > min)) {
        return;
    }
    fixedY_ = {min, max};
    yMode_ = YAxisMode::Fixed;
    shownColumns_ = 0;
    scheduleFlush();
}

void DecimatingPlot::setYAuto()
{
    yMode_ = YAxisMode::Auto;
    shownColumns_ = 0;
    scheduleFlush();
}

void DecimatingPlot::setEqualAspect(bool equal)
{
    equalAspect_ = equal;
    shownColumns_ = 0;
    scheduleFlush();
}

void DecimatingPlot::handleInputOf(QWidget* focusWidget, QWidget* canvas)
{
    focusWidget_ = focusWidget;
    canvas_ = canvas;
    focusWidget->installEventFilter(this);
    canvas->installEventFilter(this);
    installEventFilter(this); // keys sent to the plot itself while the focus widget is its proxy
}

void DecimatingPlot::setInteraction(PlotInteraction interaction)
{
    interaction_ = interaction;
    if (focusWidget_ == nullptr) {
        return;
    }
    focusWidget_->setFocusPolicy(
        interaction == PlotInteraction::ZoomPan ? Qt::StrongFocus : Qt::NoFocus);
    if (focusWidget_ != this) {
        setFocusProxy(interaction == PlotInteraction::ZoomPan ? focusWidget_ : nullptr);
    }
}

int DecimatingPlot::columns() const
{
    double width = plotArea().width();
    if (!(width > 1.0)) {
        width =
            std::max(static_cast<double>(this->width()) * 0.85, 320.0); // before the first layout
    }
    return std::max(1, static_cast<int>(std::ceil(width * devicePixelRatioF())));
}

QList<QPointF> DecimatingPlot::drawnPoints(int series) const
{
    return lines_.at(static_cast<std::size_t>(series)).drawn;
}

void DecimatingPlot::resizeEvent(QResizeEvent* event)
{
    TimeSeriesPlot::resizeEvent(event);
    scheduleFlush(); // the plot area has a new number of columns once laid out
}

double DecimatingPlot::plotFraction(QPoint canvasPosition) const
{
    const QRectF area = plotArea();
    if (!(area.width() > 0.0)) {
        return 0.5;
    }
    return std::clamp((canvasPosition.x() - area.left()) / area.width(), 0.0, 1.0);
}

void DecimatingPlot::userXRange(double min, double max)
{
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) {
        return;
    }
    fixedX_ = {min, max};
    xMode_ = XAxisMode::Fixed;
    flush();
    emit xRangeChanged(min, max);
}

void DecimatingPlot::zoomAround(double centreFraction, double factor)
{
    const auto [min, max] = shownX_;
    const double centre = min + centreFraction * (max - min);
    userXRange(centre - (centre - min) * factor, centre + (max - centre) * factor);
}

void DecimatingPlot::pan(double fraction)
{
    const auto [min, max] = shownX_;
    const double shift = fraction * (max - min);
    userXRange(min + shift, max + shift);
}

bool DecimatingPlot::eventFilter(QObject* watched, QEvent* event)
{
    if (interaction_ != PlotInteraction::ZoomPan) {
        return TimeSeriesPlot::eventFilter(watched, event);
    }
    const bool fromCanvas = watched == canvas_;
    switch (event->type()) {
    case QEvent::Wheel: {
        if (!fromCanvas) {
            break;
        }
        const auto* wheel = static_cast<QWheelEvent*>(event);
        const double steps = wheel->angleDelta().y() / 120.0;
        if (steps != 0.0) {
            zoomAround(plotFraction(wheel->position().toPoint()), std::pow(1.25, -steps));
        }
        return true;
    }
    case QEvent::MouseButtonPress: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (fromCanvas && mouse->button() == Qt::LeftButton) {
            panning_ = true;
            panFrom_ = mouse->position().toPoint();
            return true;
        }
        break;
    }
    case QEvent::MouseMove: {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        if (fromCanvas && panning_) {
            const QPoint now = mouse->position().toPoint();
            const double width = plotArea().width();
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
        if (!fromCanvas) {
            break;
        }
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
