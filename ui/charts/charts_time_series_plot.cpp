#include "ui/charts/charts_time_series_plot.hpp"

#include "ui/charts/axis_ticks.hpp"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QGraphicsLayout>
#include <QLineSeries>
#include <QPainter>
#include <QVBoxLayout>
#include <QValueAxis>

namespace genu::ui {

// Paints the limit lines and markers over the chart: one pass per repaint, no series, no layout.
class ChartsPlotView final : public QChartView {
public:
    ChartsPlotView(QChart* chart, const DecimatingPlot& plot, QWidget* parent)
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
            if (at.y() < chart->mapToScene(area.topLeft()).y() ||
                at.y() > chart->mapToScene(area.bottomLeft()).y()) {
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
                painter->drawText(
                    QPointF(at.x() + 3.0, top.y() + metrics.ascent() + 2.0), marker.label);
            }
        }
        painter->restore();
    }

private:
    const DecimatingPlot& plot_;
};

namespace {

// Sets the range with ticks at multiples of a nice step (anchored at 0), so that labels read 0,
// 0.5, 1 and not 0.0317. Qt lays the ticks out on every change: the larger of the old and new steps
// goes first, so that no intermediate state asks for thousands of ticks (or, with dynamic ticks at
// their default interval of 0, for ever).
void setRangeWithNiceTicks(QValueAxis* axis, std::pair<double, double> range)
{
    const auto [min, max] = range;
    const double step = niceTickStep(max - min, 5);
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

ChartsTimeSeriesPlot::ChartsTimeSeriesPlot(QWidget* parent) : DecimatingPlot(parent)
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
    setRangeWithNiceTicks(xAxis_, xRange());
    setRangeWithNiceTicks(yAxis_, yRange());

    view_ = new ChartsPlotView(chart_, *this, this);
    view_->setRenderHint(QPainter::Antialiasing, true);
    view_->setFrameShape(QFrame::NoFrame);
    view_->setFocusPolicy(Qt::NoFocus);
    handleInputOf(view_, view_->viewport());

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_);
    setMinimumHeight(fontMetrics().height() * 8);
    applyPalette();
}

ChartsTimeSeriesPlot::~ChartsTimeSeriesPlot() = default;

void ChartsTimeSeriesPlot::titlesChanged()
{
    chart_->setTitle(title());
    xAxis_->setTitleText(xTitle());
    yAxis_->setTitleText(yTitle());
}

void ChartsTimeSeriesPlot::lineAdded(int line)
{
    const PlotLine& added = lines().at(static_cast<std::size_t>(line));
    auto* series = new QLineSeries(chart_);
    series->setName(added.name);
    QPen pen = added.pen;
    pen.setWidthF(2.0); // these plots repaint rarely: the wider, antialiased line reads better
    series->setPen(pen);
    chart_->addSeries(series);
    series->attachAxis(xAxis_);
    series->attachAxis(yAxis_);
    series_.push_back(series);
    chart_->legend()->setVisible(lines().size() + bands().size() > 1);
    applyPalette(); // legend labels of the new series
}

void ChartsTimeSeriesPlot::bandAdded(int band)
{
    const PlotBand& added = bands().at(static_cast<std::size_t>(band));
    Band b;
    b.area = new QAreaSeries(chart_);
    b.lower = new QLineSeries(b.area);
    b.upper = new QLineSeries(b.area);
    b.area->setLowerSeries(b.lower);
    b.area->setUpperSeries(b.upper);
    b.area->setName(added.name);
    QColor fill = added.colour;
    QPen edge(fill, 1.0);
    edge.setCosmetic(true);
    b.area->setPen(edge);
    fill.setAlpha(70);
    b.area->setBrush(fill);
    chart_->addSeries(b.area);
    b.area->attachAxis(xAxis_);
    b.area->attachAxis(yAxis_);
    bandSeries_.push_back(b);
    chart_->legend()->setVisible(lines().size() + bands().size() > 1);
    applyPalette();
}

void ChartsTimeSeriesPlot::seriesCleared()
{
    for (QLineSeries* s : series_) {
        chart_->removeSeries(s);
        delete s;
    }
    for (const Band& b : bandSeries_) {
        chart_->removeSeries(b.area);
        delete b.area; // and its lower and upper series, its children
    }
    series_.clear();
    bandSeries_.clear();
    chart_->legend()->setVisible(false);
}

void ChartsTimeSeriesPlot::lineRedrawn(int line)
{
    series_.at(static_cast<std::size_t>(line))
        ->replace(lines().at(static_cast<std::size_t>(line)).drawn);
}

void ChartsTimeSeriesPlot::bandRedrawn(int band)
{
    const PlotBand& b = bands().at(static_cast<std::size_t>(band));
    bandSeries_.at(static_cast<std::size_t>(band)).lower->replace(b.lower.drawn);
    bandSeries_.at(static_cast<std::size_t>(band)).upper->replace(b.upper.drawn);
}

void ChartsTimeSeriesPlot::rangesShown(bool xMoved, bool yMoved)
{
    if (xMoved) {
        setRangeWithNiceTicks(xAxis_, xRange());
    }
    if (yMoved) {
        setRangeWithNiceTicks(yAxis_, yRange());
    }
}

void ChartsTimeSeriesPlot::overlayChanged() { view_->viewport()->update(); }

QRectF ChartsTimeSeriesPlot::plotArea() const
{
    const QRectF area = chart_->plotArea();
    if (!(area.width() > 1.0)) {
        return {};
    }
    return view_->mapFromScene(chart_->mapToScene(area)).boundingRect();
}

void ChartsTimeSeriesPlot::changeEvent(QEvent* event)
{
    DecimatingPlot::changeEvent(event);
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

} // namespace genu::ui
