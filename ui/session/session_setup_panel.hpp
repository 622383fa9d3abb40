#pragma once

// The session page's set-up (clinical.md "Running a session"): the patient (searched by record
// number or name), the protocol checked for this patient, the side, the estimator with the reason
// for the automatic choice, a rehearsal on the twin with the patient's expected leg, and the
// pre-flight checklist; the start button is enabled only once every check has passed.

#include "ui/services/live_session.hpp"
#include "ui/services/protocol_service.hpp"

#include <QWidget>

#include <cstdint>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTreeWidget;

namespace genu::ui {

class PatientService;

class SessionSetupPanel : public QWidget {
    Q_OBJECT
public:
    SessionSetupPanel(LiveSession& live, PatientService& patients, ProtocolService& protocols,
        QWidget* parent = nullptr);

    // How the session will run (the application's settings; tests and demonstrations: fast).
    void setClockMode(ClockMode clock) noexcept { clock_ = clock; }
    void setRateHz(double rateHz) noexcept { rateHz_ = rateHz; }

    // The patients and protocols again from their services, keeping the selection.
    void refresh();
    // Clears the search and selects this patient (the patients page's "start session").
    void selectPatient(qint64 patientId);
    // What the form says now.
    LiveSetup setup() const;
    // The protocol's check for the selected patient (its planned path for the live view).
    const std::optional<ProtocolCheck>& check() const noexcept { return check_; }
    bool preflightPassed() const noexcept { return preflightPassed_; }
    // Anything changed: the checklist must run again before a start.
    void invalidatePreflight();

    QLineEdit* patientSearch() const noexcept { return patientSearch_; }
    QListWidget* patientList() const noexcept { return patientList_; }
    QComboBox* protocolBox() const noexcept { return protocolBox_; }
    QComboBox* estimatorBox() const noexcept { return estimatorBox_; }
    QLabel* estimatorReason() const noexcept { return estimatorReason_; }
    QCheckBox* rehearsalBox() const noexcept { return rehearsal_; }
    QDoubleSpinBox* rehearsalMass() const noexcept { return rehearsalMass_; }
    QPushButton* preflightButton() const noexcept { return preflightButton_; }
    QTreeWidget* preflightList() const noexcept { return preflightList_; }
    QPushButton* startButton() const noexcept { return startButton_; }

signals:
    // The therapist pressed start after a passed checklist.
    void startRequested();
    // A service's error to show (empty: clear the message).
    void message(const QString& text);

private:
    void searchPatients();
    void patientChosen();
    void refreshProtocols();
    void checkProtocol();
    void runPreflight();
    std::optional<std::int64_t> selectedPatientId() const;
    std::optional<std::int64_t> selectedProtocolId() const;

    LiveSession& live_;
    PatientService& patients_;
    ProtocolService& protocols_;
    ClockMode clock_ = ClockMode::RealTime;
    double rateHz_ = 100.0;

    QLineEdit* patientSearch_ = nullptr;
    QListWidget* patientList_ = nullptr;
    QComboBox* protocolBox_ = nullptr;
    QComboBox* sideBox_ = nullptr;
    QComboBox* estimatorBox_ = nullptr;
    QLabel* estimatorReason_ = nullptr;
    QLabel* checkLabel_ = nullptr;
    QCheckBox* rehearsal_ = nullptr;
    QDoubleSpinBox* rehearsalMass_ = nullptr;
    QLabel* massSource_ = nullptr;
    QPushButton* preflightButton_ = nullptr;
    QTreeWidget* preflightList_ = nullptr;
    QPushButton* startButton_ = nullptr;

    std::optional<ProtocolCheck> check_;
    bool preflightPassed_ = false;
};

} // namespace genu::ui
