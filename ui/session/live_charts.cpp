#include "ui/session/live_charts.hpp"

#include "ui/charts/time_series_plot.hpp"

#include <QGridLayout>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace genu::ui {

namespace {

constexpr double kMillimetres = 1000.0;
constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kBand =
    1.96; // the band spans the estimate +- 1.96 sigma: 95 % under a normal error
constexpr double kTraceS = 5.0; // the x-z trace shows the last seconds only: the current excursion

std::span<const QPointF> upTo(const std::vector<QPointF>& points, double x)
{
    const auto end = std::upper_bound(points.begin(), points.end(), x,
        [](double value, const QPointF& p) { return value < p.x(); });
    return {points.data(), static_cast<std::size_t>(end - points.begin())};
}

} // namespace

LiveCharts::LiveCharts(QWidget* parent) : QWidget(parent)
{
    tracking_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    tracking_->setTitle(tr("Tracking error per actuator"));
    tracking_->setAxisTitles(tr("time (s)"), tr("error (mm)"));
    for (int i = 0; i < 4; ++i) {
        tracking_->addSeries(tr("actuator %1").arg(i + 1));
    }

    legMassPlot_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    legMassPlot_->setTitle(tr("Estimated leg mass"));
    legMassPlot_->setAxisTitles(tr("time (s)"), tr("mass (kg)"));
    legMassBand_ = legMassPlot_->addBand(tr("95 % band"), QColor::fromRgb(0x56b4e9));
    legMassPlot_->addSeries(tr("estimate"), QColor::fromRgb(0x0072b2));

    force_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    force_->setTitle(tr("Actuator forces against the drive limits"));
    for (int i = 0; i < 4; ++i) {
        force_->addSeries(tr("actuator %1").arg(i + 1));
    }

    path_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    path_->setTitle(tr("Platform centre: measured and planned"));
    path_->setAxisTitles(tr("x (mm)"), tr("z (mm)"));
    path_->setXOrder(XOrder::Unordered);
    path_->setEqualAspect(true);
    path_->fitX();
    path_->addSeries(tr("planned"), {}, Qt::DashLine);
    path_->addSeries(tr("measured"));

    angle_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    angle_->setTitle(tr("Angles: measured and planned"));
    angle_->setAxisTitles(tr("time (s)"), tr("angle (deg)"));
    angle_->addSeries(tr("theta"), QColor::fromRgb(0x0072b2));
    angle_->addSeries(tr("psi"), QColor::fromRgb(0xd55e00));
    angle_->addSeries(tr("theta planned"), QColor::fromRgb(0x0072b2), Qt::DashLine);
    angle_->addSeries(tr("psi planned"), QColor::fromRgb(0xd55e00), Qt::DashLine);

    effort_ = createTimeSeriesPlot(this, PlotRefresh::PerFrame);
    effort_->setTitle(tr("Patient effort along the path"));
    effort_->setAxisTitles(tr("time (s)"), tr("force (N; > 0 helps the motion)"));
    effortBand_ = effort_->addBand(tr("95 % band"), QColor::fromRgb(0xe69f00));
    effort_->addSeries(tr("estimate"), QColor::fromRgb(0xd55e00));
    effort_->hide();

    grid_ = new QGridLayout(this);
    auto* grid = grid_;
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(tracking_, 0, 0);
    grid->addWidget(legMassPlot_, 0, 1);
    grid->addWidget(force_, 0, 2);
    grid->addWidget(path_, 1, 0);
    grid->addWidget(angle_, 1, 1);
    grid->addWidget(effort_, 1, 1);
    configure(100.0, windowS_, {}, {}, {});
}

void LiveCharts::configure(double rateHz, double windowS, const std::array<double, 4>& forceLimitN,
    clinical::LegMassScale legMass, std::vector<PlannedPoint> planned)
{
    windowS_ = windowS;
    legMass_ = legMass;
    const auto capacity = static_cast<std::size_t>(std::ceil(std::max(rateHz, 1.0) * windowS)) + 16;
    for (auto* window :
        {&error_[0], &error_[1], &error_[2], &error_[3], &tau_[0], &tau_[1], &tau_[2], &tau_[3],
            &mass_, &massLow_, &massHigh_, &theta_, &psi_, &effortN_, &effortLow_, &effortHigh_}) {
        window->setCapacity(capacity);
    }
    trace_.setCapacity(static_cast<std::size_t>(std::ceil(std::max(rateHz, 1.0) * kTraceS)) + 16);
    for (TimeSeriesPlot* plot : {tracking_, legMassPlot_, force_, angle_, effort_}) {
        plot->followLatest(windowS);
    }
    planned_ = std::move(planned);
    plannedTrace_.clear();
    plannedTheta_.clear();
    plannedPsi_.clear();
    for (const PlannedPoint& point : planned_) {
        plannedTrace_.emplace_back(point.x * kMillimetres, point.z * kMillimetres);
        plannedTheta_.emplace_back(point.t, point.theta * kDegrees);
        plannedPsi_.emplace_back(point.t, point.psi * kDegrees);
    }
    path_->setData(0, plannedTrace_);
    setForceLimits(forceLimitN);
    clear();
}

void LiveCharts::showEffort(bool show)
{
    effort_->setVisible(show);
    angle_->setVisible(!show);
}

void LiveCharts::setSidePanel(QWidget* panel)
{
    panel->setParent(this);
    grid_->addWidget(panel, 1, 2);
}

void LiveCharts::setForceLimits(const std::array<double, 4>& forceLimitN)
{
    // Each force as a share of its own drive's limit: CF1's central drive may push ten times what
    // the external ones may, so in newtons the external traces would lie flat under its limit line.
    const bool known = std::all_of(
        forceLimitN.begin(), forceLimitN.end(), [](double limit) { return limit > 0.0; });
    for (std::size_t i = 0; i < forceLimitN.size(); ++i) {
        forceScale_[i] = known ? 100.0 / forceLimitN[i] : 1.0;
    }
    force_->setAxisTitles(tr("time (s)"), known ? tr("load (% of drive limit)") : tr("force (N)"));
    std::vector<LimitLine> lines;
    if (known) {
        lines.push_back({100.0, tr("drive limit"), QColor::fromRgb(0xd55e00)});
        lines.push_back({-100.0, tr("drive limit"), QColor::fromRgb(0xd55e00)});
    }
    force_->setLimitLines(std::move(lines));
}

void LiveCharts::clear()
{
    for (auto* window : {&error_[0], &error_[1], &error_[2], &error_[3], &tau_[0], &tau_[1],
             &tau_[2], &tau_[3], &mass_, &massLow_, &massHigh_, &trace_, &theta_, &psi_, &effortN_,
             &effortLow_, &effortHigh_}) {
        window->clear();
    }
    latestT_ = 0.0;
    pending_ = true;
    flush();
}

// Thread: GUI.
void LiveCharts::push(std::span<const telemetry::Sample> samples) noexcept
{
    for (const telemetry::Sample& sample : samples) {
        const double t = sample.t;
        for (std::size_t i = 0; i < 4; ++i) {
            error_[i].push(QPointF(t, sample.e[i] * kMillimetres));
            tau_[i].push(QPointF(t, sample.tau[i] * forceScale_[i]));
        }
        if (sample.estimatedCount > 0) {
            const double kg = legMass_.kilograms(sample.thetaHat[0]);
            const double sigmaKg = legMass_.kilogramsSigma(sample.sigma[0]);
            mass_.push(QPointF(t, kg));
            massLow_.push(QPointF(t, kg - kBand * sigmaKg));
            massHigh_.push(QPointF(t, kg + kBand * sigmaKg));
        }
        trace_.push(QPointF(sample.pose[0] * kMillimetres, sample.pose[1] * kMillimetres));
        theta_.push(QPointF(t, sample.pose[2] * kDegrees));
        const bool defined = (sample.flags & telemetry::kFlagEffortAlongPath) != 0;
        const double effort =
            defined ? sample.effortAlongPath : std::numeric_limits<double>::quiet_NaN();
        const double band = kBand * sample.effortAlongPathSigma;
        effortN_.push(QPointF(t, effort));
        effortLow_.push(QPointF(t, effort - band));
        effortHigh_.push(QPointF(t, effort + band));
        psi_.push(QPointF(t, sample.pose[3] * kDegrees));
        latestT_ = t;
    }
    pending_ = pending_ || !samples.empty();
}

void LiveCharts::setReferenceUpTo(double t)
{
    angle_->setData(2, upTo(plannedTheta_, t));
    angle_->setData(3, upTo(plannedPsi_, t));
}

void LiveCharts::flush()
{
    if (!pending_) {
        return;
    }
    pending_ = false;
    for (int i = 0; i < 4; ++i) {
        tracking_->setData(i, error_[static_cast<std::size_t>(i)].points());
        force_->setData(i, tau_[static_cast<std::size_t>(i)].points());
    }
    legMassPlot_->setBandData(legMassBand_, massLow_.points(), massHigh_.points());
    legMassPlot_->setData(0, mass_.points());
    path_->setData(1, trace_.points());
    angle_->setData(0, theta_.points());
    angle_->setData(1, psi_.points());
    effort_->setBandData(effortBand_, effortLow_.points(), effortHigh_.points());
    effort_->setData(0, effortN_.points());
    setReferenceUpTo(latestT_);
    for (TimeSeriesPlot* plot : {tracking_, legMassPlot_, force_, path_, angle_, effort_}) {
        plot->flush();
    }
}

} // namespace genu::ui
