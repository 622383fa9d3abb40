#include "ui/review/reanalysis_panel.hpp"

#include "ui/charts/time_series_plot.hpp"
#include "ui/review/review_widgets.hpp"
#include "ui/services/service_error.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace genu::ui {

ReanalysisPanel::ReanalysisPanel(SessionHistoryService& history, QWidget* parent)
    : QWidget(parent), history_(history)
{
    auto* layout = new QVBoxLayout(this);
    auto* box = new QGroupBox(tr("Replay the recording through"));
    auto* form = new QFormLayout(box);
    method_ = new QComboBox;
    method_->setObjectName(QStringLiteral("reviewMethod"));
    method_->addItem(tr("RLS (recursive least squares, Algorithm 2)"),
        static_cast<int>(control::EstimatorKind::RecursiveLeastSquares));
    method_->addItem(tr("WLS (window least squares, Algorithm 1)"),
        static_cast<int>(control::EstimatorKind::WindowLeastSquares));
    const control::RecursiveLeastSquaresOptions rls;
    const control::WindowLeastSquaresOptions wls;
    lambda_ = reviewSpin(0.5, 1.0, rls.forgettingFactor, 5);
    varianceThreshold_ = reviewSpin(0.0, 1e3, rls.varianceThreshold, 5);
    noise_ = reviewSpin(1e-6, 1e6, 0.01, 5, tr(" N^2"));
    sigma0_ = reviewSpin(1e-9, 1e6, 1e-5, 9);
    windowSize_ = new QSpinBox;
    windowSize_->setRange(1, 10000000);
    windowSize_->setValue(wls.windowSize);
    errorThreshold_ = reviewSpin(0.0, 1.0, wls.errorThreshold, 5, tr(" m"));
    convergenceThreshold_ = reviewSpin(0.0, 1e3, wls.convergenceThreshold, 5);
    conditionThreshold_ = reviewSpin(1.0, 1e12, wls.conditionThreshold, 1);
    velocityThreshold_ = reviewSpin(0.0, 10.0, wls.velocityThreshold, 5, tr(" m/s"));
    auto addField = [&](const QString& label, QWidget* field, QList<QWidget*>& group) {
        auto* l = new QLabel(label);
        l->setBuddy(field);
        form->addRow(l, field);
        group << l << field;
    };
    QList<QWidget*> none;
    addField(tr("&Method:"), method_, none);
    addField(tr("Forgetting factor &lambda:"), lambda_, rlsFields_);
    addField(tr("&Variance threshold vt:"), varianceThreshold_, rlsFields_);
    addField(tr("&Noise covariance V = v I:"), noise_, rlsFields_);
    addField(tr("&Initial covariance Sigma0 = s I:"), sigma0_, rlsFields_);
    addField(tr("&Window size S:"), windowSize_, wlsFields_);
    addField(tr("&Error threshold et:"), errorThreshold_, wlsFields_);
    addField(tr("&Convergence threshold ct:"), convergenceThreshold_, wlsFields_);
    addField(tr("Con&dition threshold nt:"), conditionThreshold_, wlsFields_);
    addField(tr("Velocity threshold &qpt:"), velocityThreshold_, wlsFields_);
    auto* run = new QPushButton(tr("&Replay"));
    run->setObjectName(QStringLiteral("reviewReplay"));
    form->addRow(run);
    reanalysisResult_ = new QLabel;
    reanalysisResult_->setObjectName(QStringLiteral("reviewReanalysisResult"));
    reanalysisResult_->setWordWrap(true);
    comparison_ = createTimeSeriesPlot();
    comparison_->setObjectName(QStringLiteral("reviewComparisonPlot"));
    comparison_->setTitle(tr("Leg mass: recorded estimate and re-analysis"));
    comparison_->setAxisTitles(tr("t (s)"), tr("kg"));
    comparison_->setInteraction(PlotInteraction::ZoomPan);
    comparison_->setMinimumHeight(comparison_->fontMetrics().height() * 14);
    comparison_->addSeries(tr("recorded"));
    comparison_->addSeries(tr("re-analysis"));
    comparison_->addBand(tr("re-analysis +- sigma"));
    auto* top = new QHBoxLayout;
    top->addWidget(box);
    top->addWidget(reanalysisResult_, 1);
    layout->addLayout(top);
    layout->addWidget(comparison_, 1);
    connect(method_, &QComboBox::currentIndexChanged, this, [this] { updateReanalysisControls(); });
    connect(run, &QPushButton::clicked, this, [this] { reanalyse(settings()); });
    updateReanalysisControls();
}

void ReanalysisPanel::updateReanalysisControls()
{
    const bool rls = method_->currentData().toInt() ==
        static_cast<int>(control::EstimatorKind::RecursiveLeastSquares);
    for (QWidget* w : rlsFields_) {
        w->setVisible(rls);
    }
    for (QWidget* w : wlsFields_) {
        w->setVisible(!rls);
    }
}

control::ReplayEstimatorSettings ReanalysisPanel::settings() const
{
    control::ReplayEstimatorSettings s;
    s.kind = static_cast<control::EstimatorKind>(method_->currentData().toInt());
    s.recursiveLeastSquares.forgettingFactor = lambda_->value();
    s.recursiveLeastSquares.varianceThreshold = varianceThreshold_->value();
    s.recursiveLeastSquares.noiseCovariance = noise_->value() * Eigen::Matrix4d::Identity();
    const int ep = samples_ == nullptr || samples_->empty() || samples_->front().estimatedCount < 1
        ? 1
        : samples_->front().estimatedCount;
    s.recursiveLeastSquares.initialCovariance =
        sigma0_->value() * Eigen::MatrixXd::Identity(ep, ep);
    s.windowLeastSquares.windowSize = windowSize_->value();
    s.windowLeastSquares.errorThreshold = errorThreshold_->value();
    s.windowLeastSquares.convergenceThreshold = convergenceThreshold_->value();
    s.windowLeastSquares.conditionThreshold = conditionThreshold_->value();
    s.windowLeastSquares.velocityThreshold = velocityThreshold_->value();
    return s;
}

void ReanalysisPanel::setSession(qint64 sessionId, const std::vector<telemetry::Sample>& samples,
    const clinical::LegMassScale& scale)
{
    sessionId_ = sessionId;
    samples_ = &samples;
    scale_ = scale;
    result_.reset();
    reanalysisResult_->clear();
    plotComparison();
}

void ReanalysisPanel::plotComparison()
{
    const std::size_t n = samples_ != nullptr ? samples_->size() : 0;
    std::vector<QPointF> recorded(n);
    for (std::size_t k = 0; k < n; ++k) {
        recorded[k] = QPointF((*samples_)[k].t, scale_.kilograms((*samples_)[k].thetaHat[0]));
    }
    comparison_->setData(0, recorded);
    std::vector<QPointF> replayed, lower, upper;
    if (result_) {
        const control::EstimateSeries& r = *result_;
        for (std::size_t k = 0; k < r.t.size(); ++k) {
            const double m = scale_.kilograms(r.theta[k][0]);
            const double d = scale_.kilogramsSigma(r.sigma[k][0]);
            replayed.emplace_back(r.t[k], m);
            lower.emplace_back(r.t[k], m - d);
            upper.emplace_back(r.t[k], m + d);
        }
    }
    comparison_->setData(1, replayed);
    comparison_->setBandData(0, lower, upper);
    comparison_->fitX();
    comparison_->flush();
}

void ReanalysisPanel::reanalyse(const control::ReplayEstimatorSettings& settings)
{
    if (!sessionId_) {
        return;
    }
    try {
        result_ = history_.reanalyse(*sessionId_, settings);
    } catch (const ServiceError& e) {
        result_.reset();
        reanalysisResult_->setText(tr("The replay failed: %1").arg(QString::fromUtf8(e.what())));
        plotComparison();
        return;
    }
    const control::EstimateSeries& r = *result_;
    QString text = tr("%1 ticks replayed through %2: %3 accepted, %4 rejected, %5 solves.")
                       .arg(r.t.size())
                       .arg(QString::fromLatin1(control::estimatorKindName(settings.kind)))
                       .arg(r.counters.accepted)
                       .arg(r.counters.rejected)
                       .arg(r.counters.solves);
    if (!r.theta.empty() && samples_ != nullptr && !samples_->empty()) {
        text += QLatin1Char(' ') +
            tr("Final leg mass: re-analysis %1 kg, recorded %2 kg.")
                .arg(reviewNumber(scale_.kilograms(r.theta.back()[0]), 2),
                    reviewNumber(scale_.kilograms(samples_->back().thetaHat[0]), 2));
    }
    reanalysisResult_->setText(text);
    plotComparison();
}

} // namespace genu::ui
