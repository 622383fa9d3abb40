#pragma once

#include "core/clinical/patient_record.hpp"
#include "core/clinical/session_record.hpp"
#include "ui/patients/session_trends.hpp"

#include <QWidget>

#include <vector>

class QLabel;
class QPushButton;
class QTableView;

namespace genu::ui {

class SessionHistoryService;
class SessionTableModel;
class TimeSeriesPlot;

// One patient at a glance (clinical.md "Patients", "Trends"): the record's summary, the recorded
// sessions (double click opens one in the review) and trend charts over the sessions: estimated
// leg mass, tracking error, range of motion and, where recorded, the Lachman displacement.
class PatientHistoryView : public QWidget {
    Q_OBJECT

public:
    explicit PatientHistoryView(SessionHistoryService& history, QWidget* parent = nullptr);

    // Loads PATIENT's sessions; returns false (and says why in the view) when they cannot be read.
    bool showPatient(const clinical::PatientRecord& patient, bool mayStartSession);
    const clinical::PatientRecord& patient() const noexcept { return patient_; }
    const std::vector<SessionTrendPoint>& trend() const noexcept { return trend_; }
    QTableView* sessionsTable() const noexcept { return table_; }
    TimeSeriesPlot* legMassPlot() const noexcept { return legMassPlot_; }
    TimeSeriesPlot* effortPlot() const noexcept { return effortPlot_; }
    TimeSeriesPlot* isokineticPlot() const noexcept { return isokineticPlot_; }

signals:
    void reviewSessionRequested(qint64 sessionId);
    void startSessionRequested(qint64 patientId);
    void editRequested(qint64 patientId);
    void backRequested();

private:
    void measureFromRecordings(const std::vector<clinical::SessionRecord>& sessions);
    void plotTrends();

    static constexpr std::size_t kMaxSessionsMeasured = 12;

    SessionHistoryService& history_;
    clinical::PatientRecord patient_;
    std::vector<SessionTrendPoint> trend_;

    QLabel* title_ = nullptr;
    QLabel* details_ = nullptr;
    QLabel* message_ = nullptr;
    QTableView* table_ = nullptr;
    SessionTableModel* model_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* edit_ = nullptr;
    TimeSeriesPlot* legMassPlot_ = nullptr;
    TimeSeriesPlot* trackingPlot_ = nullptr;
    TimeSeriesPlot* rangePlot_ = nullptr;
    TimeSeriesPlot* lachmanPlot_ = nullptr;
    TimeSeriesPlot* effortPlot_ = nullptr;
    TimeSeriesPlot* isokineticPlot_ = nullptr;
};

} // namespace genu::ui
