#include "ui/protocols/protocol_preview.hpp"

#include "ui/charts/time_series_plot.hpp"

#include <QHBoxLayout>

#include <numbers>

namespace genu::ui {

ProtocolPreview::ProtocolPreview(QWidget* parent) : QWidget(parent)
{
    pathPlot_ = createTimeSeriesPlot();
    pathPlot_->setObjectName(QStringLiteral("pathPreview"));
    pathPlot_->setTitle(tr("Platform centre, sagittal plane"));
    pathPlot_->setAxisTitles(tr("x (mm)"), tr("z (mm)"));
    pathPlot_->setXOrder(XOrder::Unordered);
    pathPlot_->setEqualAspect(true);
    pathPlot_->addSeries(tr("planned path"));
    anglePlot_ = createTimeSeriesPlot();
    anglePlot_->setObjectName(QStringLiteral("anglePreview"));
    anglePlot_->setTitle(tr("Rotations over time"));
    anglePlot_->setAxisTitles(tr("t (s)"), tr("deg"));
    anglePlot_->addSeries(tr("\u03B8 ankle"));
    anglePlot_->addSeries(tr("\u03C8 tibial"), QColor(), Qt::DashLine);
    for (TimeSeriesPlot* plot : {pathPlot_, anglePlot_}) {
        plot->setMinimumHeight(plot->fontMetrics().height() * 14);
        plot->setMinimumWidth(plot->fontMetrics().averageCharWidth() * 40);
    }
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(pathPlot_, 1);
    layout->addWidget(anglePlot_, 1);
}

void ProtocolPreview::setPath(const std::vector<PlannedPoint>& path)
{
    constexpr double kDeg = 180.0 / std::numbers::pi;
    std::vector<QPointF> xz;
    std::vector<QPointF> theta;
    std::vector<QPointF> psi;
    xz.reserve(path.size());
    theta.reserve(path.size());
    psi.reserve(path.size());
    for (const PlannedPoint& p : path) {
        xz.emplace_back(p.x * 1000.0, p.z * 1000.0);
        theta.emplace_back(p.t, p.theta * kDeg);
        psi.emplace_back(p.t, p.psi * kDeg);
    }
    points_ = path.size();
    pathPlot_->setData(0, xz);
    anglePlot_->setData(0, theta);
    anglePlot_->setData(1, psi);
    for (TimeSeriesPlot* plot : {pathPlot_, anglePlot_}) {
        plot->fitX();
        plot->setYAuto();
        plot->flush();
    }
}

} // namespace genu::ui
