#include "ui/session/session_page.hpp"

#include "ui/services/patient_service.hpp"
#include "ui/services/service_error.hpp"
#include "ui/session/alarm_banner.hpp"
#include "ui/session/live_charts.hpp"
#include "ui/session/session_setup_panel.hpp"
#include "ui/shell/main_window.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QShortcut>
#include <QStackedWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace genu::ui {

namespace {

constexpr double kChartWindowS = 10.0;

QString stateName(LiveState state)
{
    switch (state) {
    case LiveState::Idle:
        return SessionPage::tr("ready");
    case LiveState::Running:
        return SessionPage::tr("running");
    case LiveState::Paused:
        return SessionPage::tr("paused (holding)");
    case LiveState::Stopping:
        return SessionPage::tr("stopping");
    case LiveState::Holding:
        return SessionPage::tr("emergency stop: holding; acknowledge the alarm");
    case LiveState::Faulted:
        return SessionPage::tr("fault: holding; acknowledge the alarm");
    case LiveState::Held:
        return SessionPage::tr("held: resume re-plans from here, or end the session");
    case LiveState::Finished:
        return SessionPage::tr("finished");
    }
    return {};
}

// What the session knows of the leg's mass: being weighed, weighed, or (after it) not measured.
QString legMassStatus(const LiveStatus& s)
{
    if (s.legMassKg) {
        return SessionPage::tr("leg %1 kg +- %2 kg (weighed)")
            .arg(*s.legMassKg, 0, 'f', 2)
            .arg(s.legMassBandKg.value_or(0.0), 0, 'f', 2);
    }
    if (s.weighing) {
        return SessionPage::tr("weighing the leg");
    }
    if (!s.legMassNote.empty()) {
        return SessionPage::tr("leg mass not measured: %1")
            .arg(QString::fromStdString(s.legMassNote));
    }
    return SessionPage::tr("leg mass not measured");
}

QString priorityName(AlarmPriority priority)
{
    switch (priority) {
    case AlarmPriority::High:
        return SessionPage::tr("HIGH");
    case AlarmPriority::Medium:
        return SessionPage::tr("MEDIUM");
    case AlarmPriority::Low:
        return SessionPage::tr("LOW");
    case AlarmPriority::None:
        break;
    }
    return {};
}

} // namespace

SessionPage::SessionPage(
    LiveSession& live, PatientService& patients, ProtocolService& protocols, QWidget* parent)
    : QWidget(parent), live_(live), patients_(patients), protocols_(protocols),
      buffer_(kFrameSamples)
{
    emergencyButton_ = new QPushButton(tr("EMERGENCY STOP"), this);
    emergencyButton_->setObjectName(QStringLiteral("emergencyStop"));
    emergencyButton_->setToolTip(tr("Stops the robot at once and holds it (%1)")
                                     .arg(MainWindow::emergencyStopKeys().join(tr(" or "))));
    emergencyButton_->setAccessibleName(tr("Emergency stop"));
    emergencyButton_->setFocusPolicy(Qt::StrongFocus);
    emergencyButton_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
    // IEC red whatever the palette: the one control that must look the same on every screen.
    emergencyButton_->setStyleSheet(
        QStringLiteral("QPushButton#emergencyStop { background-color: #c00000; color: white; "
                       "font-weight: bold; font-size: x-large; padding: 0.5em 1.5em; "
                       "border: 2px solid #600000; border-radius: 6px; }"
                       "QPushButton#emergencyStop:pressed { background-color: #800000; }"
                       "QPushButton#emergencyStop:focus { border: 3px solid #ffd400; }"));
    connect(emergencyButton_, &QPushButton::clicked, this, &SessionPage::emergencyStop);
    for (const QKeySequence& keys :
        {QKeySequence(Qt::Key_F12), QKeySequence(Qt::CTRL | Qt::Key_Space)}) {
        auto* shortcut = new QShortcut(keys, this);
        shortcut->setContext(Qt::ApplicationShortcut);
        connect(shortcut, &QShortcut::activated, this, &SessionPage::emergencyStop);
    }

    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setVisible(false);
    message_->setForegroundRole(QPalette::BrightText);

    auto* header = new QHBoxLayout;
    auto* title = new QLabel(tr("<b>Therapy session</b>"), this);
    header->addWidget(title);
    header->addWidget(message_, 1);
    header->addStretch(0);
    header->addWidget(emergencyButton_);

    stack_ = new QStackedWidget(this);
    setup_ = new SessionSetupPanel(live_, patients_, protocols_, this);
    connect(setup_, &SessionSetupPanel::startRequested, this, &SessionPage::start);
    connect(setup_, &SessionSetupPanel::message, this, &SessionPage::showMessage);
    stack_->addWidget(setup_);
    stack_->addWidget(buildLive());
    stack_->addWidget(buildSummary());

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(header);
    layout->addWidget(stack_, 1);

    frameTimer_.setInterval(kFrameIntervalMs);
    frameTimer_.setTimerType(Qt::PreciseTimer);
    connect(&frameTimer_, &QTimer::timeout, this, &SessionPage::takeFrame);
}

SessionPage::~SessionPage() = default;

QWidget* SessionPage::buildLive()
{
    auto* view = new QWidget(this);
    stateLabel_ = new QLabel(view);
    QFont bold = stateLabel_->font();
    bold.setBold(true);
    stateLabel_->setFont(bold);
    progressLabel_ = new QLabel(view);
    progress_ = new QProgressBar(view);
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);
    estimatorLabel_ = new QLabel(view);
    legMassLabel_ = new QLabel(view);
    legMassLabel_->setObjectName(QStringLiteral("legMassLabel"));
    recordingLabel_ = new QLabel(view);
    loopLabel_ = new QLabel(view);

    auto* statusRow = new QHBoxLayout;
    statusRow->addWidget(stateLabel_);
    statusRow->addWidget(progressLabel_);
    statusRow->addWidget(progress_, 1);
    statusRow->addWidget(estimatorLabel_);
    statusRow->addWidget(legMassLabel_);
    statusRow->addWidget(recordingLabel_);

    alarm_ = new AlarmBanner(view);
    connect(alarm_, &AlarmBanner::acknowledged, this, [this](const LiveEvent& event) {
        try {
            live_.acknowledge(event.sequence);
        } catch (const ServiceError& error) {
            showMessage(QString::fromUtf8(error.what()));
        }
        logLine(lastStatus_.elapsedS, AlarmPriority::None,
            tr("acknowledged: %1").arg(QString::fromStdString(event.text)));
    });

    pauseButton_ = new QPushButton(tr("&Pause"), view);
    pauseButton_->setToolTip(tr("Controlled hold where the robot is"));
    resumeButton_ = new QPushButton(tr("&Resume"), view);
    resetEstimateButton_ = new QPushButton(tr("Reset leg &estimate"), view);
    resetEstimateButton_->setToolTip(
        tr("Back to the expected leg mass (while paused or held); the estimator learns again"));
    guidanceSpin_ = new QSpinBox(view);
    guidanceSpin_->setRange(0, 100);
    guidanceSpin_->setSingleStep(10);
    guidanceSpin_->setSuffix(tr(" %"));
    guidanceSpin_->setKeyboardTracking(false); // one change per value typed, not per digit
    guidanceSpin_->setToolTip(
        tr("How much the robot does: at 100 % it carries the leg along the path at the "
           "protocol's pace, at 0 % the patient leads and the robot only follows and compensates "
           "gravity. A change reaches the robot over about a second."));
    guidanceLabel_ = new QLabel(tr("&Guidance:"), view);
    guidanceLabel_->setBuddy(guidanceSpin_);
    guidanceLabel_->setVisible(false);
    guidanceSpin_->setVisible(false);
    stopButton_ = new QPushButton(tr("&Stop"), view);
    stopButton_->setToolTip(tr("Decelerates along the path, holds, and ends the session"));
    endButton_ = new QPushButton(tr("&End session"), view);
    endButton_->setToolTip(tr("Ends a session that holds after a fault, and saves it"));
    noteEdit_ = new QLineEdit(view);
    noteEdit_->setPlaceholderText(tr("Annotation at the current time"));
    noteButton_ = new QPushButton(tr("Add &note"), view);
    auto* noteLabel = new QLabel(tr("N&ote:"), view);
    noteLabel->setBuddy(noteEdit_);
    connect(pauseButton_, &QPushButton::clicked, this, [this] {
        live_.pause();
        logLine(lastStatus_.elapsedS, AlarmPriority::None, tr("paused by the therapist"));
    });
    connect(resumeButton_, &QPushButton::clicked, this, [this] {
        live_.resume();
        logLine(lastStatus_.elapsedS, AlarmPriority::None, tr("resumed by the therapist"));
    });
    connect(resetEstimateButton_, &QPushButton::clicked, this, [this] {
        try {
            live_.resetEstimate();
        } catch (const ServiceError& error) {
            showMessage(QString::fromUtf8(error.what()));
            return;
        }
        logLine(
            lastStatus_.elapsedS, AlarmPriority::None, tr("leg estimate reset by the therapist"));
    });
    connect(guidanceSpin_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int percent) {
        if (!lastStatus_.guidancePercent || std::lround(*lastStatus_.guidancePercent) == percent) {
            return; // the status showing the session's own value
        }
        try {
            live_.setGuidance(percent);
        } catch (const ServiceError& error) {
            showMessage(QString::fromUtf8(error.what()));
            return;
        }
        lastStatus_.guidancePercent = percent;
        logLine(lastStatus_.elapsedS, AlarmPriority::None,
            tr("guidance set to %1 % by the therapist").arg(percent));
    });
    connect(stopButton_, &QPushButton::clicked, this, [this] {
        live_.stop();
        logLine(lastStatus_.elapsedS, AlarmPriority::None, tr("stop requested by the therapist"));
    });
    connect(endButton_, &QPushButton::clicked, this, &SessionPage::endSession);
    const auto annotate = [this] {
        const QString text = noteEdit_->text().trimmed();
        if (text.isEmpty()) {
            return;
        }
        live_.annotate(text.toStdString());
        ++noteCount_;
        logLine(lastStatus_.elapsedS, AlarmPriority::None, tr("note: %1").arg(text));
        noteEdit_->clear();
    };
    connect(noteButton_, &QPushButton::clicked, this, annotate);
    connect(noteEdit_, &QLineEdit::returnPressed, this, annotate);

    auto* controls = new QHBoxLayout;
    controls->addWidget(pauseButton_);
    controls->addWidget(resumeButton_);
    controls->addWidget(resetEstimateButton_);
    controls->addWidget(guidanceLabel_);
    controls->addWidget(guidanceSpin_);
    controls->addWidget(stopButton_);
    controls->addWidget(endButton_);
    controls->addSpacing(fontMetrics().averageCharWidth() * 4);
    controls->addWidget(noteLabel);
    controls->addWidget(noteEdit_, 1);
    controls->addWidget(noteButton_);

    charts_ = new LiveCharts(view);
    eventLog_ = new QListWidget(view);
    eventLog_->setAccessibleName(tr("Session events"));
    auto* side = new QWidget(view);
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    auto* healthTitle = new QLabel(tr("<b>Loop health</b>"), side);
    sideLayout->addWidget(healthTitle);
    sideLayout->addWidget(loopLabel_);
    sideLayout->addWidget(new QLabel(tr("<b>Events</b>"), side));
    sideLayout->addWidget(eventLog_, 1);
    loopLabel_->setWordWrap(true);
    // One line per event, the whole text in its tooltip: wrapped items keep the height measured
    // when they were added, and overprinted their neighbours once the page had been resized.
    eventLog_->setWordWrap(false);
    eventLog_->setTextElideMode(Qt::ElideRight);
    eventLog_->setUniformItemSizes(true);
    charts_->setSidePanel(side);

    auto* layout = new QVBoxLayout(view);
    layout->addLayout(statusRow);
    layout->addWidget(alarm_);
    layout->addLayout(controls);
    layout->addWidget(charts_, 1);
    return view;
}

QWidget* SessionPage::buildSummary()
{
    auto* view = new QWidget(this);
    summary_ = new QLabel(view);
    summary_->setWordWrap(true);
    summary_->setTextFormat(Qt::RichText);
    summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    newSessionButton_ = new QPushButton(tr("&New session"), view);
    connect(newSessionButton_, &QPushButton::clicked, this, [this] {
        stack_->setCurrentIndex(static_cast<int>(View::Setup));
        setup_->invalidatePreflight();
    });
    auto* layout = new QVBoxLayout(view);
    layout->addWidget(summary_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(newSessionButton_);
    layout->addLayout(buttons);
    return view;
}

void SessionPage::setClockMode(ClockMode clock) noexcept { setup_->setClockMode(clock); }
void SessionPage::setRateHz(double rateHz) noexcept { setup_->setRateHz(rateHz); }
QLineEdit* SessionPage::patientSearch() const noexcept { return setup_->patientSearch(); }
QListWidget* SessionPage::patientList() const noexcept { return setup_->patientList(); }
QComboBox* SessionPage::protocolBox() const noexcept { return setup_->protocolBox(); }
QComboBox* SessionPage::estimatorBox() const noexcept { return setup_->estimatorBox(); }
QLabel* SessionPage::estimatorReason() const noexcept { return setup_->estimatorReason(); }
QCheckBox* SessionPage::rehearsalBox() const noexcept { return setup_->rehearsalBox(); }
QDoubleSpinBox* SessionPage::rehearsalMass() const noexcept { return setup_->rehearsalMass(); }
QPushButton* SessionPage::preflightButton() const noexcept { return setup_->preflightButton(); }
QTreeWidget* SessionPage::preflightList() const noexcept { return setup_->preflightList(); }
QPushButton* SessionPage::startButton() const noexcept { return setup_->startButton(); }

SessionPage::View SessionPage::view() const { return static_cast<View>(stack_->currentIndex()); }

void SessionPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (!active_ && view() == View::Setup) {
        setup_->refresh();
    }
}

void SessionPage::showMessage(const QString& text)
{
    message_->setText(text);
    message_->setVisible(!text.isEmpty());
}

void SessionPage::prepareFor(qint64 patientId)
{
    if (active_) {
        return; // a live session keeps the page; the patient waits until it is finished
    }
    stack_->setCurrentIndex(static_cast<int>(View::Setup));
    setup_->selectPatient(patientId);
}

LiveSetup SessionPage::currentSetup() const { return setup_->setup(); }

void SessionPage::start()
{
    if (!setup_->preflightPassed() || active_) {
        return;
    }
    running_ = currentSetup();
    try {
        live_.start(running_);
    } catch (const ServiceError& error) {
        showMessage(QString::fromUtf8(error.what()));
        setup_->invalidatePreflight();
        return;
    }
    showMessage({});
    const LiveStatus status = live_.status();
    // The windows hold 10 s at the rate the worker runs (its period, else what was asked for).
    const double rateHz =
        std::max(running_.rateHz, status.loop.periodMs > 0.0 ? 1000.0 / status.loop.periodMs : 0.0);
    charts_->configure(rateHz, kChartWindowS, status.forceLimitN, status.legMass,
        setup_->check() ? setup_->check()->path : std::vector<PlannedPoint>{});
    charts_->showEffort(status.activeExercise);
    eventLog_->clear();
    alarm_->clear();
    samplesTaken_ = 0;
    frames_ = 0;
    alarmCount_ = 0;
    noteCount_ = 0;
    finishedId_.reset();
    emergencyLogged_ = false;
    active_ = true;
    lastStatus_ = status;
    logLine(0.0, AlarmPriority::None,
        running_.rehearsal ? tr("rehearsal started on the digital twin") : tr("session started"));
    updateStatus(status);
    stack_->setCurrentIndex(static_cast<int>(View::Live));
    stopButton_->setFocus();
    emit sessionActiveChanged(true);
    frameTimer_.start();
}

void SessionPage::emergencyStop()
{
    live_.emergencyStop();
    if (active_ && !emergencyLogged_) {
        emergencyLogged_ = true;
        logLine(lastStatus_.elapsedS, AlarmPriority::High, tr("EMERGENCY STOP by the therapist"));
    }
}

void SessionPage::takeFrame()
{
    if (!active_) {
        return;
    }
    ++frames_;
    const LiveStatus status = live_.status();
    charts_->setLegMassScale(status.legMass);
    // A full buffer means more may wait: take again (bounded, so that a flood cannot hold the
    // frame).
    for (int round = 0; round < 4; ++round) {
        const std::size_t count = live_.takeSamples(buffer_);
        samplesTaken_ += count;
        charts_->push(std::span<const telemetry::Sample>(buffer_.data(), count));
        if (count < buffer_.size()) {
            break;
        }
    }
    for (const LiveEvent& event : live_.takeEvents()) {
        logLine(event.t, event.priority, QString::fromStdString(event.text));
        if (event.priority != AlarmPriority::None) {
            ++alarmCount_;
            alarm_->add(event);
        }
    }
    updateStatus(status);
    charts_->flush();
    alarm_->animate();
    if (status.state == LiveState::Finished) {
        endSession();
    }
}

void SessionPage::updateControls(LiveState state)
{
    pauseButton_->setEnabled(state == LiveState::Running);
    // After a fault or an emergency stop the alarm's acknowledgement comes first (it never moves
    // the robot); only then does resume move it again.
    resumeButton_->setEnabled(state == LiveState::Paused || state == LiveState::Held);
    resetEstimateButton_->setEnabled(state == LiveState::Paused || state == LiveState::Held);
    stopButton_->setEnabled(
        state == LiveState::Running || state == LiveState::Paused || state == LiveState::Held);
    // Idle while a session is active: the worker is no longer running (at rest): end it from here.
    endButton_->setEnabled(state == LiveState::Faulted || state == LiveState::Holding ||
        state == LiveState::Held || state == LiveState::Finished || state == LiveState::Idle);
}

void SessionPage::updateStatus(const LiveStatus& status)
{
    lastStatus_ = status;
    guidanceLabel_->setVisible(status.guidancePercent.has_value());
    guidanceSpin_->setVisible(status.guidancePercent.has_value());
    if (status.guidancePercent && !guidanceSpin_->hasFocus()) {
        const QSignalBlocker quiet(guidanceSpin_); // the session's value, not a new one
        guidanceSpin_->setValue(static_cast<int>(std::lround(*status.guidancePercent)));
    }
    stateLabel_->setText(status.brakes && status.state != LiveState::Finished
            ? tr("%1; brakes on").arg(stateName(status.state))
            : stateName(status.state));
    progressLabel_->setText(tr("stage %1/%2, repetition %3/%4, %5 s left")
                                .arg(status.stage + (status.stageCount > 0 ? 1 : 0))
                                .arg(status.stageCount)
                                .arg(status.repetition)
                                .arg(status.repetitions)
                                .arg(status.remainingS, 0, 'f', 0));
    const double total = status.elapsedS + status.remainingS;
    progress_->setValue(
        total > 0.0 ? static_cast<int>(std::lround(1000.0 * status.elapsedS / total)) : 0);
    estimatorLabel_->setText(
        tr("estimator %1").arg(QString::fromStdString(status.estimator).toUpper()));
    estimatorLabel_->setToolTip(QString::fromStdString(status.estimatorReason));
    legMassLabel_->setText(legMassStatus(status));
    if (running_.rehearsal) {
        recordingLabel_->setText(tr("rehearsal (not recorded)"));
    } else if (!status.recorderAlarm.empty()) {
        recordingLabel_->setText(
            tr("recording: %1").arg(QString::fromStdString(status.recorderAlarm)));
    } else {
        recordingLabel_->setText(status.recording ? tr("recording") : tr("not recording"));
    }
    loopLabel_->setText(
        tr("period %1 ms<br/>jitter (p99) %2 ms<br/>missed deadlines %3<br/>display drops %4")
            .arg(status.loop.periodMs, 0, 'f', 2)
            .arg(status.loop.jitterP99Ms, 0, 'f', 3)
            .arg(status.loop.missedDeadlines)
            .arg(status.loop.displayDropped));
    updateControls(status.state);
}

void SessionPage::logLine(double t, AlarmPriority priority, const QString& text)
{
    const QString level = priorityName(priority);
    const QString line = level.isEmpty() ? tr("%1 s  %2").arg(t, 0, 'f', 1).arg(text)
                                         : tr("%1 s  [%2] %3").arg(t, 0, 'f', 1).arg(level, text);
    auto* item = new QListWidgetItem(alarmIcon(priority, fontMetrics().height()), line, eventLog_);
    item->setToolTip(text);
    eventLog_->scrollToBottom();
}

void SessionPage::endSession()
{
    if (!active_) {
        return;
    }
    frameTimer_.stop();
    // What arrived since the last frame still belongs in the log and the summary.
    const std::size_t count = live_.takeSamples(buffer_);
    samplesTaken_ += count;
    charts_->push(std::span<const telemetry::Sample>(buffer_.data(), count));
    charts_->flush();
    for (const LiveEvent& event : live_.takeEvents()) {
        logLine(event.t, event.priority, QString::fromStdString(event.text));
    }
    LiveStatus status = live_.status();
    try {
        finishedId_ = live_.finish();
        // What the finished session says of the leg (measured, or why not) comes with its summary.
        const LiveStatus finished = live_.status();
        status.weighing = false;
        status.legMassKg = finished.legMassKg;
        status.legMassBandKg = finished.legMassBandKg;
        status.legMassNote = finished.legMassNote;
        status.tracking = finished.tracking;
    } catch (const ServiceError& error) {
        showMessage(QString::fromUtf8(error.what()));
    }
    active_ = false;
    showSummary(status);
    stack_->setCurrentIndex(static_cast<int>(View::Summary));
    newSessionButton_->setFocus();
    emit sessionActiveChanged(false);
    if (finishedId_) {
        emit sessionFinished(*finishedId_);
    }
}

void SessionPage::showSummary(const LiveStatus& status)
{
    QString rows;
    const auto row = [&rows](const QString& name, const QString& value) {
        rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(name.toHtmlEscaped(), value.toHtmlEscaped());
    };
    if (finishedId_) {
        row(tr("Session"), tr("#%1 (saved)").arg(*finishedId_));
    } else {
        row(tr("Session"),
            running_.rehearsal ? tr("rehearsal on the digital twin (not recorded)")
                               : tr("not saved"));
    }
    row(tr("Ended"), stateName(status.state));
    row(tr("Duration"), tr("%1 s").arg(status.elapsedS, 0, 'f', 1));
    row(tr("Estimator"), QString::fromStdString(status.estimator).toUpper());
    row(tr("Leg mass"), legMassStatus(status));
    if (status.tracking) {
        // The session's own figures over every tick (the tick handler's), as the review shows
        // them; the display may have dropped samples.
        const auto perActuator = [](const std::array<double, 4>& v, int decimals) {
            return QStringLiteral("%1 / %2 / %3 / %4")
                .arg(QLocale().toString(v[0], 'f', decimals),
                    QLocale().toString(v[1], 'f', decimals),
                    QLocale().toString(v[2], 'f', decimals),
                    QLocale().toString(v[3], 'f', decimals));
        };
        row(tr("Tracking MAE q13/q23/q33/q42"),
            tr("%1 mm").arg(perActuator(status.tracking->maeMm, 3)));
        if (status.tracking->peakForceN) {
            QStringList peaks;
            for (std::size_t i = 0; i < 4; ++i) {
                const double peak = (*status.tracking->peakForceN)[i];
                peaks << (status.forceLimitN[i] > 0.0
                        ? tr("%1 of %2").arg(peak, 0, 'f', 0).arg(status.forceLimitN[i], 0, 'f', 0)
                        : QString::number(peak, 'f', 0));
            }
            row(tr("Peak force per actuator (N)"), peaks.join(QStringLiteral(", ")));
        }
    }
    row(tr("Missed deadlines"), QString::number(status.loop.missedDeadlines));
    row(tr("Samples shown / dropped by the display"),
        tr("%1 / %2").arg(samplesTaken_).arg(status.loop.displayDropped));
    row(tr("Alarms"), QString::number(alarmCount_));
    row(tr("Annotations"), QString::number(noteCount_));
    summary_->setText(tr("<h2>Session summary</h2><table cellspacing='6'>%1</table>").arg(rows));
}

} // namespace genu::ui
