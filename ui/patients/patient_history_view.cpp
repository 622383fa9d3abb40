#include "ui/patients/patient_history_view.hpp"

#include "ui/charts/time_series_plot.hpp"
#include "ui/patients/patient_labels.hpp"
#include "ui/patients/session_table_model.hpp"
#include "ui/services/service_error.hpp"
#include "ui/services/session_history_service.hpp"
#include "ui/widgets/record_table.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <optional>

namespace genu::ui {

namespace {

TimeSeriesPlot* trendPlot(const QString& objectName, const QString& title, const QString& yTitle)
{
    TimeSeriesPlot* plot = createTimeSeriesPlot();
    plot->setObjectName(objectName);
    plot->setTitle(title);
    plot->setAxisTitles(PatientHistoryView::tr("Session (oldest first)"), yTitle);
    plot->setMinimumHeight(plot->fontMetrics().height() * 12);
    return plot;
}

// Series x = the session's place in the history (1 = oldest); sessions without the value are
// skipped.
std::vector<QPointF> pointsOf(
    const std::vector<SessionTrendPoint>& trend, std::optional<double> SessionTrendPoint::*value)
{
    std::vector<QPointF> points;
    for (std::size_t i = 0; i < trend.size(); ++i) {
        if (const auto& v = trend[i].*value) {
            points.emplace_back(static_cast<double>(i + 1), *v);
        }
    }
    return points;
}

QString optionalNumber(const std::optional<double>& value, double scale, const QString& unit)
{
    return value ? QLocale().toString(*value * scale, 'f', 1) + unit
                 : PatientHistoryView::tr("not recorded");
}

} // namespace

PatientHistoryView::PatientHistoryView(SessionHistoryService& history, QWidget* parent)
    : QWidget(parent), history_(history)
{
    title_ = new QLabel;
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.3);
    title_->setFont(titleFont);
    details_ = new QLabel;
    details_->setWordWrap(true);
    details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("historyMessage"));
    message_->setWordWrap(true);
    message_->hide();

    auto* back = new QPushButton(tr("&Back to the list"));
    back->setObjectName(QStringLiteral("backButton"));
    edit_ = new QPushButton(tr("&Edit record"));
    edit_->setObjectName(QStringLiteral("editRecordButton"));
    start_ = new QPushButton(tr("&Start session"));
    start_->setObjectName(QStringLiteral("historyStartButton"));
    auto* review = new QPushButton(tr("&Review session"));
    review->setObjectName(QStringLiteral("reviewButton"));
    connect(back, &QPushButton::clicked, this, &PatientHistoryView::backRequested);
    connect(edit_, &QPushButton::clicked, this,
        [this] { emit editRequested(static_cast<qint64>(patient_.id)); });
    connect(start_, &QPushButton::clicked, this,
        [this] { emit startSessionRequested(static_cast<qint64>(patient_.id)); });

    model_ = new SessionTableModel(this);
    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("sessionsTable"));
    table_->setModel(model_);
    configureRecordTable(table_);
    auto reviewRow = [this](const QModelIndex& index) {
        if (const clinical::SessionRecord* s = model_->sessionAt(index.row())) {
            emit reviewSessionRequested(static_cast<qint64>(s->id));
        }
    };
    connect(table_, &QTableView::doubleClicked, this, reviewRow);
    connect(table_, &QTableView::activated, this, reviewRow);
    connect(review, &QPushButton::clicked, this,
        [this, reviewRow] { reviewRow(table_->currentIndex()); });

    legMassPlot_ = trendPlot(QStringLiteral("legMassTrend"), tr("Estimated leg mass"), tr("kg"));
    trackingPlot_ = trendPlot(
        QStringLiteral("trackingTrend"), tr("Tracking error (largest actuator MAE)"), tr("mm"));
    rangePlot_ = trendPlot(QStringLiteral("rangeTrend"), tr("Range of motion"), tr("mm, deg"));
    lachmanPlot_ =
        trendPlot(QStringLiteral("lachmanTrend"), tr("Lachman anterior displacement"), tr("mm"));
    legMassPlot_->addSeries(tr("leg mass (kg)"));
    trackingPlot_->addSeries(tr("tracking MAE (mm)"));
    rangePlot_->addSeries(tr("x (mm)"));
    rangePlot_->addSeries(tr("z (mm)"));
    rangePlot_->addSeries(tr("\u03B8 ankle (deg)"), QColor(), Qt::DashLine);
    rangePlot_->addSeries(tr("\u03C8 tibial (deg)"), QColor(), Qt::DashLine);
    lachmanPlot_->addSeries(tr("displacement (mm)"));
    effortPlot_ = trendPlot(QStringLiteral("effortTrend"),
        tr("Patient effort in active exercises (peak along the path)"), tr("N"));
    effortPlot_->addSeries(tr("against the motion (N)"));
    effortPlot_->addSeries(tr("with the motion (N)"), QColor(), Qt::DashLine);
    // Strength as a dynamometer trends it: the peak at the set speed, beside the speed (a peak
    // means little without the speed it was pressed at).
    isokineticPlot_ = trendPlot(QStringLiteral("isokineticTrend"),
        tr("Isokinetic strength (peak over the load range)"), tr("N, mm/s"));
    isokineticPlot_->addSeries(tr("peak at the set speed (N)"));
    isokineticPlot_->addSeries(tr("set speed (mm/s)"), QColor(), Qt::DashLine);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(back);
    buttons->addStretch(1);
    buttons->addWidget(review);
    buttons->addWidget(edit_);
    buttons->addWidget(start_);

    auto* charts = new QWidget;
    auto* grid = new QGridLayout(charts);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(legMassPlot_, 0, 0);
    grid->addWidget(trackingPlot_, 0, 1);
    grid->addWidget(rangePlot_, 1, 0);
    grid->addWidget(lachmanPlot_, 1, 1);
    grid->addWidget(effortPlot_, 2, 0, 1, 2);
    grid->addWidget(isokineticPlot_, 3, 0, 1, 2);

    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(table_);
    split->addWidget(charts);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 2);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(details_);
    layout->addWidget(message_);
    layout->addWidget(split, 1);
    layout->addLayout(buttons);
}

bool PatientHistoryView::showPatient(const clinical::PatientRecord& patient, bool mayStartSession)
{
    patient_ = patient;
    const bool named = !patient.familyName.empty() || !patient.givenName.empty();
    title_->setText(named ? tr("%1, %2 (%3)")
                                .arg(QString::fromStdString(patient.familyName),
                                    QString::fromStdString(patient.givenName),
                                    QString::fromStdString(patient.mrn))
                          : QString::fromStdString(patient.mrn));
    details_->setText(
        tr("Born %1 \u00B7 %2 \u00B7 affected side %3 \u00B7 %4%5 \u00B7 body mass %6 \u00B7 tibia "
           "%7 \u00B7 foot %8%9")
            .arg(QString::fromStdString(patient.birthDate), PatientLabels::sex(patient.sex),
                PatientLabels::side(patient.affectedSide).toLower(),
                PatientLabels::diagnosisCategory(patient.diagnosisCategory),
                patient.diagnosis.empty()
                    ? QString()
                    : QStringLiteral(": ") + QString::fromStdString(patient.diagnosis),
                optionalNumber(patient.bodyMassKg, 1.0, tr(" kg")),
                optionalNumber(patient.tibiaLengthM, 100.0, tr(" cm")),
                optionalNumber(patient.footLengthM, 100.0, tr(" cm")),
                patient.archived ? tr(" \u00B7 archived") : QString()));
    start_->setEnabled(mayStartSession && !patient.archived);
    edit_->setEnabled(named);
    message_->hide();
    std::vector<clinical::SessionRecord> sessions;
    bool ok = true;
    try {
        sessions = history_.sessionsOfPatient(patient.mrn);
    } catch (const ServiceError& error) {
        message_->setText(QString::fromStdString(error.what()));
        message_->show();
        ok = false;
    }
    if (ok && sessions.empty()) {
        message_->setText(tr("No sessions recorded yet."));
        message_->show();
    }
    trend_ = trendOf(sessions);
    measureFromRecordings(sessions);
    model_->setSessions(std::move(sessions));
    table_->resizeColumnsToContents();
    plotTrends();
    return ok;
}

void PatientHistoryView::measureFromRecordings(const std::vector<clinical::SessionRecord>& sessions)
{
    // Newest first, and a bound on how many recordings are read, so that a long history opens
    // quickly.
    std::size_t read = 0;
    for (auto point = trend_.rbegin(); point != trend_.rend() && read < kMaxSessionsMeasured;
         ++point) {
        const auto session = std::find_if(sessions.begin(), sessions.end(),
            [&](const clinical::SessionRecord& s) { return s.id == point->sessionId; });
        if (!needsSamples(*point) || session == sessions.end() || session->samples == 0) {
            continue;
        }
        ++read;
        try {
            const std::vector<telemetry::Sample> samples = history_.samples(point->sessionId, {});
            measure(*point, samples);
        } catch (const ServiceError&) {
            // A session whose signals cannot be read has no range in the trend; the table still
            // lists it.
        }
    }
}

void PatientHistoryView::plotTrends()
{
    auto set = [this](TimeSeriesPlot* plot, int series,
                   std::optional<double> SessionTrendPoint::*value) {
        const std::vector<QPointF> points = pointsOf(trend_, value);
        plot->setData(series, points);
    };
    set(legMassPlot_, 0, &SessionTrendPoint::legMassKg);
    set(trackingPlot_, 0, &SessionTrendPoint::trackingErrorMm);
    set(rangePlot_, 0, &SessionTrendPoint::rangeXMm);
    set(rangePlot_, 1, &SessionTrendPoint::rangeZMm);
    set(rangePlot_, 2, &SessionTrendPoint::rangeThetaDeg);
    set(rangePlot_, 3, &SessionTrendPoint::rangePsiDeg);
    set(lachmanPlot_, 0, &SessionTrendPoint::lachmanMm);
    set(effortPlot_, 0, &SessionTrendPoint::effortResistingN);
    set(effortPlot_, 1, &SessionTrendPoint::effortAssistingN);
    set(isokineticPlot_, 0, &SessionTrendPoint::isokineticPeakN);
    set(isokineticPlot_, 1, &SessionTrendPoint::isokineticSpeedMmS);
    const double last = static_cast<double>(std::max<std::size_t>(trend_.size(), 1));
    for (TimeSeriesPlot* plot :
        {legMassPlot_, trackingPlot_, rangePlot_, lachmanPlot_, effortPlot_, isokineticPlot_}) {
        plot->setXRange(0.5, last + 0.5);
        plot->setYAuto();
        plot->flush();
    }
    lachmanPlot_->setVisible(std::any_of(trend_.begin(), trend_.end(),
        [](const SessionTrendPoint& p) { return p.lachmanMm.has_value(); }));
    effortPlot_->setVisible(std::any_of(trend_.begin(), trend_.end(),
        [](const SessionTrendPoint& p) { return p.effortResistingN.has_value(); }));
    isokineticPlot_->setVisible(std::any_of(trend_.begin(), trend_.end(),
        [](const SessionTrendPoint& p) { return p.isokineticPeakN.has_value(); }));
}

} // namespace genu::ui
