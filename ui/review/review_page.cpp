#include "ui/review/review_page.hpp"

#include "ui/charts/time_series_plot.hpp"
#include "ui/reports/session_summary.hpp"
#include "ui/review/reanalysis_panel.hpp"
#include "ui/review/review_widgets.hpp"
#include "ui/review/session_list_panel.hpp"
#include "ui/review/session_summary_tab.hpp"
#include "ui/services/service_error.hpp"
#include "ui/widgets/event_labels.hpp"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMouseEvent>
#include <QPushButton>
#include <QRubberBand>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace genu::ui {

ReviewPage::ReviewPage(SessionHistoryService& history, QWidget* parent)
    : QWidget(parent), history_(history)
{
    setObjectName(QStringLiteral("reviewPage"));
    auto* splitter = new QSplitter(Qt::Horizontal);
    list_ = new SessionListPanel;
    connect(list_, &SessionListPanel::sessionChosen, this, &ReviewPage::showSession);
    connect(list_, &SessionListPanel::refreshRequested, this, &ReviewPage::refresh);
    QWidget* list = list_;
    // The list's own size hint is a few columns wide: keep room for the patient, protocol and
    // status.
    list->setMinimumWidth(fontMetrics().averageCharWidth() * 62);
    splitter->addWidget(list);

    auto* detail = new QWidget;
    auto* detailLayout = new QVBoxLayout(detail);
    title_ = new QLabel(tr("Choose a session from the list."));
    title_->setObjectName(QStringLiteral("reviewTitle"));
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.2);
    title_->setFont(titleFont);
    title_->setWordWrap(true);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("reviewMessage"));
    message_->setWordWrap(true);
    message_->hide();
    tabs_ = new QTabWidget;
    summaryTab_ = new SessionSummaryTab;
    tabs_->addTab(summaryTab_, tr("S&ummary"));
    tabs_->addTab(buildSignalsTab(), tr("Si&gnals"));
    tabs_->addTab(buildEventsTab(), tr("E&vents and notes"));
    reanalysis_ = new ReanalysisPanel(history_);
    tabs_->addTab(reanalysis_, tr("Re-a&nalysis"));
    // The signal and the re-analysis show the same span of the session.
    connect(&reanalysis_->plot(), &TimeSeriesPlot::xRangeChanged, plot_,
        [this](double min, double max) {
            plot_->setXRange(min, max);
            plot_->flush();
        });
    connect(plot_, &TimeSeriesPlot::xRangeChanged, &reanalysis_->plot(),
        [this](double min, double max) {
            reanalysis_->plot().setXRange(min, max);
            reanalysis_->plot().flush();
        });
    tabs_->setEnabled(false);
    detailLayout->addWidget(title_);
    detailLayout->addWidget(message_);
    detailLayout->addWidget(tabs_, 1);
    splitter->addWidget(detail);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 5);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(splitter);
}

QWidget* ReviewPage::buildSignalsTab()
{
    auto* tab = new QWidget;
    auto* layout = new QVBoxLayout(tab);
    signalChoice_ = new QComboBox;
    signalChoice_->setObjectName(QStringLiteral("reviewSignalChoice"));
    signalChoice_->addItem(
        tr("Tracking error e = q - q_ref (mm)"), static_cast<int>(Signal::TrackingError));
    signalChoice_->addItem(tr("Actuator force tau (N)"), static_cast<int>(Signal::Force));
    signalChoice_->addItem(
        tr("Actuator length q and reference (m)"), static_cast<int>(Signal::Length));
    signalChoice_->addItem(tr("Actuator velocity (m/s)"), static_cast<int>(Signal::Velocity));
    signalChoice_->addItem(tr("Platform position x, z (m)"), static_cast<int>(Signal::Position));
    signalChoice_->addItem(
        tr("Platform angles theta, psi (deg)"), static_cast<int>(Signal::Angles));
    signalChoice_->addItem(tr("Estimated leg mass (kg)"), static_cast<int>(Signal::LegMass));
    auto* signalLabel = new QLabel(tr("&Signal:"));
    signalLabel->setBuddy(signalChoice_);
    auto* reset = new QPushButton(tr("Show &all"));
    reset->setObjectName(QStringLiteral("reviewResetZoom"));
    reset->setToolTip(tr(
        "Wheel or +/- zooms, drag or arrows pans, Shift+drag zooms to the span, Home shows all"));
    auto* top = new QHBoxLayout;
    top->addWidget(signalLabel);
    top->addWidget(signalChoice_, 1);
    top->addWidget(reset);

    plot_ = createTimeSeriesPlot();
    plot_->setObjectName(QStringLiteral("reviewPlot"));
    plot_->setInteraction(PlotInteraction::ZoomPan);
    plot_->setMinimumHeight(plot_->fontMetrics().height() * 16);

    windowFrom_ = reviewSpin(0.0, 1e6, 0.0, 2, tr(" s"));
    windowFrom_->setObjectName(QStringLiteral("reviewWindowFrom"));
    windowTo_ = reviewSpin(0.0, 1e6, 0.0, 2, tr(" s"));
    windowTo_->setObjectName(QStringLiteral("reviewWindowTo"));
    auto* fromLabel = new QLabel(tr("Window &from:"));
    fromLabel->setBuddy(windowFrom_);
    auto* toLabel = new QLabel(tr("&to:"));
    toLabel->setBuddy(windowTo_);
    auto* useShown = new QPushButton(tr("Use s&hown range"));
    useShown->setObjectName(QStringLiteral("reviewUseShown"));
    auto* zoomToWindow = new QPushButton(tr("&Zoom to window"));
    auto* csv = new QPushButton(tr("Export &CSV..."));
    csv->setObjectName(QStringLiteral("reviewExportCsv"));
    auto* json = new QPushButton(tr("Export &JSON..."));
    json->setObjectName(QStringLiteral("reviewExportJson"));
    auto* pdf = new QPushButton(tr("&Report (PDF)..."));
    pdf->setObjectName(QStringLiteral("reviewExportPdf"));
    // The window on one row, its exports on the next: in one row they made the page wider than a
    // 1440 px screen leaves beside the session list.
    auto* window = new QHBoxLayout;
    window->addWidget(fromLabel);
    window->addWidget(windowFrom_);
    window->addWidget(toLabel);
    window->addWidget(windowTo_);
    window->addWidget(useShown);
    window->addWidget(zoomToWindow);
    window->addStretch(1);
    auto* exports = new QHBoxLayout;
    exports->addStretch(1);
    exports->addWidget(csv);
    exports->addWidget(json);
    exports->addWidget(pdf);

    layout->addLayout(top);
    layout->addWidget(plot_, 1);
    layout->addLayout(window);
    layout->addLayout(exports);

    connect(signalChoice_, &QComboBox::currentIndexChanged, this,
        [this] { showSignal(static_cast<Signal>(signalChoice_->currentData().toInt())); });
    connect(reset, &QPushButton::clicked, this, [this] {
        plot_->fitX();
        plot_->flush();
        reanalysis_->plot().fitX();
        reanalysis_->plot().flush();
    });
    connect(useShown, &QPushButton::clicked, this, [this] {
        const auto [from, to] = plot_->xRange();
        setExportWindow({from, to});
    });
    connect(zoomToWindow, &QPushButton::clicked, this, [this] {
        if (windowTo_->value() > windowFrom_->value()) {
            plot_->setXRange(windowFrom_->value(), windowTo_->value());
            plot_->flush();
        }
    });
    connect(csv, &QPushButton::clicked, this, [this] { chooseExport(ExportFormat::Csv); });
    connect(json, &QPushButton::clicked, this, [this] { chooseExport(ExportFormat::Json); });
    connect(pdf, &QPushButton::clicked, this, [this] { chooseExport(ExportFormat::Pdf); });
    installRubberBand();
    return tab;
}

QWidget* ReviewPage::buildEventsTab()
{
    auto* tab = new QWidget;
    auto* layout = new QVBoxLayout(tab);
    eventList_ = makeReviewTable(QStringLiteral("reviewEventTable"),
        {tr("t (s)"), tr("Kind"), tr("Priority"), tr("Text"), tr("By")});
    noteTime_ = reviewSpin(0.0, 1e6, 0.0, 2, tr(" s"));
    noteTime_->setObjectName(QStringLiteral("reviewNoteTime"));
    noteText_ = new QLineEdit;
    noteText_->setObjectName(QStringLiteral("reviewNoteText"));
    noteText_->setPlaceholderText(tr("What the therapist observed"));
    auto* add = new QPushButton(tr("&Add note"));
    add->setObjectName(QStringLiteral("reviewAddNote"));
    auto* timeLabel = new QLabel(tr("Note &at:"));
    timeLabel->setBuddy(noteTime_);
    auto* row = new QHBoxLayout;
    row->addWidget(timeLabel);
    row->addWidget(noteTime_);
    row->addWidget(noteText_, 1);
    row->addWidget(add);
    layout->addWidget(eventList_, 1);
    layout->addLayout(row);
    connect(add, &QPushButton::clicked, this,
        [this] { addNote(noteTime_->value(), noteText_->text()); });
    connect(noteText_, &QLineEdit::returnPressed, add, &QPushButton::click);
    // Double click: the plot centred on the event, 10 s wide.
    connect(eventList_, &QTableWidget::cellDoubleClicked, this, [this](int r, int) {
        const double t = eventList_->item(r, 0)->data(Qt::UserRole).toDouble();
        plot_->setXRange(t - 5.0, t + 5.0);
        plot_->flush();
        tabs_->setCurrentIndex(1);
    });
    return tab;
}

void ReviewPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (!listLoaded_) {
        refresh();
    }
}

void ReviewPage::refresh()
{
    try {
        list_->setSessions(history_.allSessions());
        listLoaded_ = true;
    } catch (const ServiceError& e) {
        showMessage(QString::fromUtf8(e.what()), Message::Error);
    }
}

void ReviewPage::showSession(qint64 sessionId)
{
    try {
        session_ = history_.session(sessionId);
        samples_ = history_.samples(sessionId, {});
        events_ = history_.events(sessionId);
        scale_ = history_.legMassScale(sessionId);
        const std::string note = history_.legMassScaleNote(sessionId);
        sessionId_ = sessionId;
        message_->hide();
        if (!note.empty()) {
            showMessage(
                tr("Leg-mass scale %1").arg(QString::fromStdString(note)), Message::Information);
        }
    } catch (const ServiceError& e) {
        showMessage(QString::fromUtf8(e.what()), Message::Error);
        return;
    }
    title_->setText(tr("Session %1: %2, %3 v%4, %5, %6")
                        .arg(sessionId)
                        .arg(QString::fromStdString(session_.patient),
                            QString::fromStdString(session_.protocol))
                        .arg(session_.protocolVersion)
                        .arg(QString::fromStdString(clinical::statusName(session_.status)),
                            QString::fromStdString(session_.startedAt)));
    tabs_->setEnabled(true);
    const double end = samples_.empty() ? 0.0 : samples_.back().t;
    const double start = samples_.empty() ? 0.0 : samples_.front().t;
    for (QDoubleSpinBox* s : {windowFrom_, windowTo_, noteTime_}) {
        s->setRange(start, std::max(end, start));
    }
    windowFrom_->setValue(start);
    windowTo_->setValue(end);
    noteTime_->setValue(start);
    summaryTab_->show(session_, summariseSession(session_, events_, samples_, scale_));
    fillEvents();
    plotSignal();
    reanalysis_->setSession(*sessionId_, samples_, scale_);
    // A session recorded since the list was read (sessionFinished from the session page) is not in
    // it yet: read the list again so that it shows and is selected.
    list_->setCurrent(sessionId_);
    if (!listLoaded_ || !list_->lists(sessionId)) {
        refresh();
    }
}

void ReviewPage::fillEvents()
{
    eventList_->setRowCount(static_cast<int>(events_.size()));
    for (std::size_t r = 0; r < events_.size(); ++r) {
        const clinical::SessionEvent& e = events_[r];
        const int row = static_cast<int>(r);
        setReviewRow(eventList_, row,
            {reviewNumber(e.t, 2), EventLabels::kind(e.kind), EventLabels::priority(e.priority),
                QString::fromStdString(e.text), QString::fromStdString(e.user)});
        eventList_->item(row, 0)->setData(Qt::UserRole, e.t);
    }
    eventList_->resizeColumnsToContents();
    plot_->setMarkers(eventMarkers(events_));
    reanalysis_->plot().setMarkers(eventMarkers(events_));
}

void ReviewPage::showSignal(Signal signal)
{
    signal_ = signal;
    const int index = signalChoice_->findData(static_cast<int>(signal));
    if (index != signalChoice_->currentIndex()) {
        const QSignalBlocker block(signalChoice_);
        signalChoice_->setCurrentIndex(index);
    }
    plotSignal();
}

void ReviewPage::plotSignal()
{
    // The same plot for every signal: its series replaced, its zoom kept when the user set one.
    const auto range = plot_->xRange();
    const bool keepRange = plot_->xAxisMode() == XAxisMode::Fixed;
    plot_->clearSeries();

    const QStringList actuators{tr("q13"), tr("q23"), tr("q33"), tr("q42")};
    std::vector<QPointF> points(samples_.size());
    auto series = [&](const QString& name, auto value, Qt::PenStyle style = Qt::SolidLine) {
        const int s = plot_->addSeries(name, QColor(), style);
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            points[k] = QPointF(samples_[k].t, value(samples_[k]));
        }
        plot_->setData(s, points);
    };
    QString unit;
    switch (signal_) {
    case Signal::TrackingError:
        unit = tr("mm");
        for (std::size_t j = 0; j < 4; ++j) {
            series(actuators[static_cast<int>(j)],
                [j](const telemetry::Sample& s) { return 1000.0 * s.e[j]; });
        }
        break;
    case Signal::Force:
        unit = tr("N");
        for (std::size_t j = 0; j < 4; ++j) {
            series(actuators[static_cast<int>(j)],
                [j](const telemetry::Sample& s) { return s.tau[j]; });
        }
        break;
    case Signal::Length:
        unit = tr("m");
        for (std::size_t j = 0; j < 4; ++j) {
            series(
                actuators[static_cast<int>(j)], [j](const telemetry::Sample& s) { return s.q[j]; });
        }
        for (std::size_t j = 0; j < 4; ++j) {
            series(
                tr("%1 reference").arg(actuators[static_cast<int>(j)]),
                [j](const telemetry::Sample& s) { return s.qRef[j]; }, Qt::DashLine);
        }
        break;
    case Signal::Velocity:
        unit = tr("m/s");
        for (std::size_t j = 0; j < 4; ++j) {
            series(actuators[static_cast<int>(j)],
                [j](const telemetry::Sample& s) { return s.qDot[j]; });
        }
        break;
    case Signal::Position:
        unit = tr("m");
        series(tr("x"), [](const telemetry::Sample& s) { return s.pose[0]; });
        series(tr("z"), [](const telemetry::Sample& s) { return s.pose[1]; });
        break;
    case Signal::Angles:
        unit = tr("deg");
        series(tr("theta"), [](const telemetry::Sample& s) { return s.pose[2] * 180.0 / M_PI; });
        series(tr("psi"), [](const telemetry::Sample& s) { return s.pose[3] * 180.0 / M_PI; });
        break;
    case Signal::LegMass: {
        unit = tr("kg");
        series(tr("leg mass"),
            [this](const telemetry::Sample& s) { return scale_.kilograms(s.thetaHat[0]); });
        const int band = plot_->addBand(tr("+- sigma"));
        std::vector<QPointF> lower(samples_.size()), upper(samples_.size());
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const double m = scale_.kilograms(samples_[k].thetaHat[0]);
            const double d = scale_.kilogramsSigma(samples_[k].sigma[0]);
            lower[k] = QPointF(samples_[k].t, m - d);
            upper[k] = QPointF(samples_[k].t, m + d);
        }
        plot_->setBandData(band, lower, upper);
        break;
    }
    }
    plot_->setTitle(signalChoice_->itemText(signalChoice_->findData(static_cast<int>(signal_))));
    plot_->setAxisTitles(tr("t (s)"), unit);
    plot_->setMarkers(eventMarkers(events_));
    if (keepRange && range.second > range.first) {
        plot_->setXRange(range.first, range.second);
    } else {
        plot_->fitX();
    }
    plot_->flush();
}

void ReviewPage::reanalyse(const control::ReplayEstimatorSettings& settings)
{
    reanalysis_->reanalyse(settings);
}

void ReviewPage::addNote(double t, const QString& text)
{
    if (!sessionId_ || text.trimmed().isEmpty()) {
        showMessage(tr("Write the note first."), Message::Error);
        return;
    }
    try {
        history_.annotate(*sessionId_, t, text.trimmed().toStdString());
        events_ = history_.events(*sessionId_);
    } catch (const ServiceError& e) {
        showMessage(QString::fromUtf8(e.what()), Message::Error);
        return;
    }
    noteText_->clear();
    fillEvents();
    summaryTab_->show(session_, summariseSession(session_, events_, samples_, scale_));
    showMessage(tr("Note added at %1 s.").arg(reviewNumber(t, 2)), Message::Information);
}

void ReviewPage::setExportWindow(const clinical::TimeWindow& window)
{
    windowFrom_->setValue(window.from.value_or(windowFrom_->minimum()));
    windowTo_->setValue(window.to.value_or(windowTo_->maximum()));
}

clinical::TimeWindow ReviewPage::exportWindow() const
{
    clinical::TimeWindow w;
    if (windowFrom_->value() > windowFrom_->minimum()) {
        w.from = windowFrom_->value();
    }
    if (windowTo_->value() < windowTo_->maximum()) {
        w.to = windowTo_->value();
    }
    return w;
}

std::size_t ReviewPage::exportWindowTo(ExportFormat format, const QString& path)
{
    if (!sessionId_) {
        throw ServiceError(tr("Choose a session first.").toStdString());
    }
    try {
        const std::size_t n =
            history_.exportSession(*sessionId_, format, exportWindow(), path.toStdString());
        showMessage(format == ExportFormat::Pdf
                ? tr("Report of %1 pages written to %2.").arg(n).arg(path)
                : tr("%1 samples written to %2.").arg(n).arg(path),
            Message::Information);
        return n;
    } catch (const ServiceError& e) {
        showMessage(QString::fromUtf8(e.what()), Message::Error);
        throw;
    }
}

void ReviewPage::chooseExport(ExportFormat format)
{
    const QString filter = format == ExportFormat::Csv ? tr("CSV (*.csv)")
        : format == ExportFormat::Json                 ? tr("JSON (*.json)")
                                                       : tr("PDF (*.pdf)");
    const QString suffix = format == ExportFormat::Csv ? QStringLiteral(".csv")
        : format == ExportFormat::Json                 ? QStringLiteral(".json")
                                                       : QStringLiteral(".pdf");
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export session %1").arg(sessionId_.value_or(0)),
            tr("session-%1%2").arg(sessionId_.value_or(0)).arg(suffix), filter);
    if (path.isEmpty()) {
        return;
    }
    try {
        exportWindowTo(format, path);
    } catch (const ServiceError&) {
        // Shown in the message bar by exportWindowTo.
        return;
    }
}

void ReviewPage::showMessage(const QString& text, Message kind)
{
    const bool error = kind == Message::Error;
    message_->setText(text);
    message_->setForegroundRole(error ? QPalette::BrightText : QPalette::WindowText);
    message_->setBackgroundRole(error ? QPalette::Highlight : QPalette::Window);
    message_->setAutoFillBackground(error);
    message_->show();
}

// Shift+drag zooms to the dragged span. The plot's chart view is a Qt Charts QChartView (the one
// implementation of TimeSeriesPlot); without one the rubber band is simply not offered.
void ReviewPage::installRubberBand()
{
    auto* view = plot_->findChild<QChartView*>();
    plotViewport_ = view ? view->viewport() : nullptr;
    rubberBand_ = nullptr;
    if (plotViewport_) {
        plotViewport_->installEventFilter(this);
        rubberBand_ = new QRubberBand(QRubberBand::Rectangle, plotViewport_);
    }
}

double ReviewPage::plotX(int viewportX) const
{
    auto* view = plot_->findChild<QChartView*>();
    const QRectF area = view->chart()->plotArea();
    const auto [min, max] = plot_->xRange();
    const double fraction = std::clamp((viewportX - area.left()) / area.width(), 0.0, 1.0);
    return min + fraction * (max - min);
}

bool ReviewPage::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != plotViewport_ || !rubberBand_) {
        return QWidget::eventFilter(watched, event);
    }
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (!mouse || mouse->button() == Qt::RightButton) {
        return QWidget::eventFilter(watched, event);
    }
    const bool shift = mouse->modifiers().testFlag(Qt::ShiftModifier);
    const int x = static_cast<int>(mouse->position().x());
    switch (event->type()) {
    case QEvent::MouseButtonPress:
        if (shift && mouse->button() == Qt::LeftButton) {
            rubberFrom_ = x;
            rubberBand_->setGeometry(QRect(x, 0, 1, plotViewport_->height()));
            rubberBand_->show();
            return true;
        }
        break;
    case QEvent::MouseMove:
        if (rubberBand_->isVisible()) {
            rubberBand_->setGeometry(QRect(std::min(rubberFrom_, x), 0,
                std::abs(x - rubberFrom_) + 1, plotViewport_->height()));
            return true;
        }
        break;
    case QEvent::MouseButtonRelease:
        if (rubberBand_->isVisible()) {
            rubberBand_->hide();
            if (std::abs(x - rubberFrom_) > 2) {
                const double a = plotX(rubberFrom_);
                const double b = plotX(x);
                plot_->setXRange(std::min(a, b), std::max(a, b));
                plot_->flush();
                reanalysis_->plot().setXRange(std::min(a, b), std::max(a, b));
                reanalysis_->plot().flush();
            }
            return true;
        }
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace genu::ui
