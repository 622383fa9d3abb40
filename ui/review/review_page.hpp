#pragma once

// The review of recorded sessions (clinical.md "After the session", issue 7 item 5): the list of
// every session (filter by patient and status); one session's summary (duration, repetitions,
// tracking MAE per stage and actuator, RV of the control action, final leg mass +- sigma, alarms);
// zoomable, pannable plots of any recorded signal (wheel or +/-, drag or arrows, Shift+drag zooms
// to the dragged span, double click or Home shows all) with the events as markers and as a list; a
// time window to export (CSV, JSON, PDF report); notes added afterwards; and, for research, the
// recording replayed offline through another estimator with the two estimates plotted together.

#include "core/clinical/session_record.hpp"
#include "core/control/estimator_replay.hpp"
#include "core/telemetry/sample.hpp"
#include "ui/review/reanalysis_panel.hpp"
#include "ui/review/session_list_panel.hpp"
#include "ui/review/session_summary_tab.hpp"
#include "ui/services/session_history_service.hpp"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRubberBand;
class QSpinBox;
class QTabWidget;
class QTableWidget;

namespace genu::ui {

class TimeSeriesPlot;

class ReviewPage : public QWidget {
    Q_OBJECT
public:
    // The signals the plot can show.
    enum class Signal { TrackingError, Force, Length, Velocity, Position, Angles, LegMass };

    explicit ReviewPage(SessionHistoryService& history, QWidget* parent = nullptr);

    // What the page holds (also for the tests).
    std::optional<qint64> shownSession() const noexcept { return sessionId_; }
    const std::vector<telemetry::Sample>& samples() const noexcept { return samples_; }
    const std::vector<clinical::SessionEvent>& sessionEvents() const noexcept { return events_; }
    TimeSeriesPlot& plot() const noexcept { return *plot_; }
    TimeSeriesPlot& comparisonPlot() const noexcept { return reanalysis_->plot(); }
    QTableWidget& sessionTable() const noexcept { return list_->table(); }
    QTableWidget& eventTable() const noexcept { return *eventList_; }
    QTableWidget& summaryTable() const noexcept { return summaryTab_->table(); }
    const std::optional<control::EstimateSeries>& reanalysis() const noexcept
    {
        return reanalysis_->result();
    }

    void showSignal(Signal signal);
    // The export window (s); open ends by default.
    void setExportWindow(const clinical::TimeWindow& window);
    clinical::TimeWindow exportWindow() const;
    // Writes the shown session's export window to PATH; returns rows (CSV, JSON) or pages (PDF).
    // Throws ServiceError (the page also shows it).
    std::size_t exportWindowTo(ExportFormat format, const QString& path);
    // Replays the shown session through SETTINGS' estimator and plots it against the recorded one.
    void reanalyse(const control::ReplayEstimatorSettings& settings);
    void addNote(double t, const QString& text);

public slots:
    void showSession(qint64 sessionId);
    // Reloads the session list (e.g. after a session finished).
    void refresh();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    QWidget* buildSignalsTab();
    QWidget* buildEventsTab();
    void fillEvents();
    void plotSignal();
    void chooseExport(ExportFormat format);
    enum class Message { Information, Error };
    void showMessage(const QString& text, Message kind);
    void installRubberBand();
    double plotX(int viewportX) const;

    SessionHistoryService& history_;
    std::optional<qint64> sessionId_;
    clinical::SessionRecord session_;
    std::vector<telemetry::Sample> samples_;
    std::vector<clinical::SessionEvent> events_;
    clinical::LegMassScale scale_;
    Signal signal_ = Signal::TrackingError;

    QLabel* title_ = nullptr;
    QLabel* message_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QComboBox* signalChoice_ = nullptr;
    TimeSeriesPlot* plot_ = nullptr;
    QDoubleSpinBox* windowFrom_ = nullptr;
    QDoubleSpinBox* windowTo_ = nullptr;
    QTableWidget* eventList_ = nullptr;
    QDoubleSpinBox* noteTime_ = nullptr;
    QLineEdit* noteText_ = nullptr;
    SessionListPanel* list_ = nullptr;
    SessionSummaryTab* summaryTab_ = nullptr;
    ReanalysisPanel* reanalysis_ = nullptr;
    QWidget* plotViewport_ = nullptr;
    QRubberBand* rubberBand_ = nullptr;
    int rubberFrom_ = 0;
    bool listLoaded_ = false;
};

} // namespace genu::ui
