#pragma once

#include "core/clinical/patient_record.hpp"

#include <QString>
#include <QWidget>

#include <cstdint>
#include <map>
#include <string>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace genu::ui {

class PatientService;

// The patient record form (clinical.md "Patients"): every field with its unit. Save hands the
// record to the service, which validates it; a refused field shows the service's message next to
// it and nothing is saved. Lengths are entered in cm and stored in m; an empty number is "not
// recorded".
class PatientForm : public QWidget {
    Q_OBJECT

public:
    explicit PatientForm(PatientService& patients, QWidget* parent = nullptr);

    // An empty form for a new patient.
    void startNew();
    // The form filled with RECORD, saving changes to it.
    void startEdit(const clinical::PatientRecord& record);

    // The record as the fields hold it now.
    clinical::PatientRecord record() const;
    // The message shown next to FIELD (the service's field names), empty when none.
    QString fieldError(const std::string& field) const;
    QString formError() const;
    bool editing() const noexcept { return record_.id != 0; }

public slots:
    // Validates through the service and saves; emits saved() on success.
    bool save();

signals:
    void saved(qint64 patientId);
    void cancelled();

private:
    QWidget* withError(const std::string& field, QWidget* input);
    void clearErrors();
    void showError(const std::string& field, const QString& message);

    PatientService& patients_;
    clinical::PatientRecord record_; // what is being edited (id 0: a new record)

    QLabel* title_ = nullptr;
    QLabel* formError_ = nullptr;
    QLineEdit* mrn_ = nullptr;
    QLineEdit* given_ = nullptr;
    QLineEdit* family_ = nullptr;
    QDateEdit* birth_ = nullptr;
    QComboBox* sex_ = nullptr;
    QComboBox* side_ = nullptr;
    QLineEdit* diagnosis_ = nullptr;
    QComboBox* category_ = nullptr;
    QDoubleSpinBox* bodyMass_ = nullptr;
    QDoubleSpinBox* height_ = nullptr;
    QDoubleSpinBox* tibia_ = nullptr;
    QDoubleSpinBox* foot_ = nullptr;
    QPlainTextEdit* notes_ = nullptr;
    QCheckBox* consent_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* cancel_ = nullptr;
    std::map<std::string, QLabel*> errors_;  // by field
    std::map<std::string, QWidget*> inputs_; // by field, to focus the first refused one
};

} // namespace genu::ui
