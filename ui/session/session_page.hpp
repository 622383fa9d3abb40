#pragma once

// The session page (clinical.md "Running a session"): set up (patient, protocol, side, estimator
// with the reason for the automatic choice, rehearsal on the twin with the patient's last leg-mass
// estimate), pre-flight checklist, then the live view and its controls, then the summary.
//
// Frames: a ~30 Hz timer takes the samples that arrived (LiveSession::takeSamples into a buffer
// allocated once), the events and the status, and replaces each chart's series once (LiveCharts).
// Nothing here waits for the worker: a frame the GUI misses loses display samples (counted in the
// loop health), never recorded ones.
//
// The emergency stop is a button above the setup, the live view and the summary alike, with the
// keys of MainWindow::emergencyStopKeys() (the main window also catches them on every page and
// emits emergencyStopRequested(), which the composition root connects to emergencyStop()).

#include "core/telemetry/sample.hpp"
#include "ui/services/live_session.hpp"
#include "ui/services/protocol_service.hpp"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QSpinBox;
class QPushButton;
class QStackedWidget;
class QTreeWidget;

namespace genu::ui {

class AlarmBanner;
class LiveCharts;
class PatientService;
class SessionSetupPanel;

class SessionPage : public QWidget {
    Q_OBJECT
public:
    static constexpr int kFrameIntervalMs = 33;        // ~30 Hz
    static constexpr std::size_t kFrameSamples = 8192; // a frame takes at most this many per call

    SessionPage(LiveSession& live, PatientService& patients, ProtocolService& protocols,
        QWidget* parent = nullptr);
    ~SessionPage() override;

    // How sessions started here run (the application's settings; tests and demonstrations: fast).
    void setClockMode(ClockMode clock) noexcept;
    void setRateHz(double rateHz) noexcept;

    enum class View { Setup, Live, Summary };
    View view() const;
    bool sessionActive() const noexcept { return active_; }
    LiveSetup currentSetup() const;

    // One frame: what the timer runs (public for the tests and the GUI load benchmark).
    void takeFrame();

    // For the tests and the benchmark: what the page holds and shows.
    std::uint64_t samplesTaken() const noexcept { return samplesTaken_; }
    std::uint64_t framesTaken() const noexcept { return frames_; }
    std::optional<std::int64_t> finishedSessionId() const noexcept { return finishedId_; }
    LiveCharts* charts() const noexcept { return charts_; }
    AlarmBanner* alarms() const noexcept { return alarm_; }
    QLineEdit* patientSearch() const noexcept;
    QListWidget* patientList() const noexcept;
    QComboBox* protocolBox() const noexcept;
    QComboBox* estimatorBox() const noexcept;
    QLabel* estimatorReason() const noexcept;
    QCheckBox* rehearsalBox() const noexcept;
    QDoubleSpinBox* rehearsalMass() const noexcept;
    QPushButton* preflightButton() const noexcept;
    QTreeWidget* preflightList() const noexcept;
    QPushButton* startButton() const noexcept;
    QPushButton* pauseButton() const noexcept { return pauseButton_; }
    QPushButton* resumeButton() const noexcept { return resumeButton_; }
    QPushButton* resetEstimateButton() const noexcept { return resetEstimateButton_; }
    // A guided exercise's guidance (%), shown only then; a new value goes to the session.
    QSpinBox* guidanceSpin() const noexcept { return guidanceSpin_; }
    QPushButton* stopButton() const noexcept { return stopButton_; }
    QPushButton* endButton() const noexcept { return endButton_; }
    QPushButton* emergencyStopButton() const noexcept { return emergencyButton_; }
    QLineEdit* noteEdit() const noexcept { return noteEdit_; }
    QPushButton* noteButton() const noexcept { return noteButton_; }
    QListWidget* eventLog() const noexcept { return eventLog_; }
    QLabel* loopHealthLabel() const noexcept { return loopLabel_; }
    QLabel* stateLabel() const noexcept { return stateLabel_; }
    QLabel* summaryLabel() const noexcept { return summary_; }
    QLabel* messageLabel() const noexcept { return message_; }

public slots:
    // Selects the patient (from the patients page's "start session") and shows the setup.
    void prepareFor(qint64 patientId);
    void emergencyStop();

signals:
    // finish() returned the recorded session's id (not for a rehearsal).
    void sessionFinished(qint64 sessionId);
    // True from start until the session is finished (the main window inhibits its lock).
    void sessionActiveChanged(bool active);

protected:
    void showEvent(QShowEvent* event) override;

private:
    QWidget* buildLive();
    QWidget* buildSummary();
    void start();
    void endSession();
    void updateStatus(const LiveStatus& status);
    void updateControls(LiveState state);
    void logLine(double t, AlarmPriority priority, const QString& text);
    void showMessage(const QString& text);
    void showSummary(const LiveStatus& status);

    LiveSession& live_;
    PatientService& patients_;
    ProtocolService& protocols_;

    QStackedWidget* stack_ = nullptr;
    QPushButton* emergencyButton_ = nullptr;
    QLabel* message_ = nullptr;
    SessionSetupPanel* setup_ = nullptr;
    // Live.
    QLabel* stateLabel_ = nullptr;
    QLabel* progressLabel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* estimatorLabel_ = nullptr;
    QLabel* legMassLabel_ = nullptr;
    QLabel* recordingLabel_ = nullptr;
    QLabel* loopLabel_ = nullptr;
    AlarmBanner* alarm_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QPushButton* resumeButton_ = nullptr;
    QPushButton* resetEstimateButton_ = nullptr;
    QLabel* guidanceLabel_ = nullptr;
    QSpinBox* guidanceSpin_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QPushButton* endButton_ = nullptr;
    QLineEdit* noteEdit_ = nullptr;
    QPushButton* noteButton_ = nullptr;
    QListWidget* eventLog_ = nullptr;
    LiveCharts* charts_ = nullptr;
    // Summary.
    QLabel* summary_ = nullptr;
    QPushButton* newSessionButton_ = nullptr;

    bool active_ = false;
    bool emergencyLogged_ = false;
    LiveSetup running_;
    QTimer frameTimer_;
    std::vector<telemetry::Sample> buffer_;
    std::uint64_t samplesTaken_ = 0;
    std::uint64_t frames_ = 0;
    std::optional<std::int64_t> finishedId_;
    int alarmCount_ = 0;
    int noteCount_ = 0;
    LiveStatus lastStatus_;
};

} // namespace genu::ui
