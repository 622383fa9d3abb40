#pragma once

#include "core/clinical/patient_record.hpp"

#include <QWidget>

#include <cstdint>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QStackedWidget;
class QTableView;
class QTimer;

namespace genu::ui {

class PatientForm;
class PatientHistoryView;
class PatientService;
class PatientTableModel;
class SessionHistoryService;

// The "patients" page (clinical.md "Patients"): the list with search and filters (side, diagnosis
// category, archived), the record form (new, edit), archive, and one patient's history. The list
// reloads when the page is shown, so that it follows sign-in and other pages' changes.
class PatientsPage : public QWidget {
    Q_OBJECT

public:
    PatientsPage(
        PatientService& patients, SessionHistoryService& history, QWidget* parent = nullptr);

    PatientTableModel* model() const noexcept { return model_; }
    QTableView* table() const noexcept { return table_; }
    PatientForm* form() const noexcept { return form_; }
    PatientHistoryView* historyView() const noexcept { return history_; }
    // The id of the selected patient, 0 when none.
    std::int64_t selectedPatientId() const;
    QString message() const;

public slots:
    // Reads the list again with the current search and filters.
    void refresh();
    void showList();
    void newPatient();
    void editSelected();
    void editPatient(qint64 patientId);
    // Asks for confirmation in the page (archive is reversible only by an administrator's SQL).
    void archiveSelected();
    void confirmArchive();
    void openHistory(qint64 patientId);
    void openSelectedHistory();
    void selectPatient(qint64 patientId);

signals:
    void startSessionRequested(qint64 patientId);
    void reviewSessionRequested(qint64 sessionId);

protected:
    void showEvent(QShowEvent* event) override;

private:
    void updateButtons();
    void showMessage(const QString& text);

    PatientService& patients_;
    PatientTableModel* model_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    QWidget* listPage_ = nullptr;
    QLineEdit* search_ = nullptr;
    QComboBox* side_ = nullptr;
    QComboBox* category_ = nullptr;
    QCheckBox* archived_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* count_ = nullptr;
    QWidget* confirmBar_ = nullptr;
    QLabel* confirmText_ = nullptr;
    QPushButton* new_ = nullptr;
    QPushButton* edit_ = nullptr;
    QPushButton* archive_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* open_ = nullptr;
    QTimer* searchDelay_ = nullptr;
    PatientForm* form_ = nullptr;
    PatientHistoryView* history_ = nullptr;
    std::int64_t archiveId_ = 0;
};

} // namespace genu::ui
