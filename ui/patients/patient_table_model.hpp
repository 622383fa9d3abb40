#pragma once

#include "core/clinical/patient_record.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace genu::ui {

// The patients list: one row per record, as the service returned them (already filtered).
class PatientTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        RecordNumber,
        Name,
        BirthDate,
        Sex,
        Side,
        Category,
        Diagnosis,
        Status,
        ColumnCount
    };

    explicit PatientTableModel(QObject* parent = nullptr);

    void setPatients(std::vector<clinical::PatientRecord> patients);
    const std::vector<clinical::PatientRecord>& patients() const noexcept { return patients_; }
    // The record of ROW, or nullptr outside the list.
    const clinical::PatientRecord* patientAt(int row) const noexcept;
    int rowOf(std::int64_t id) const noexcept; // -1 when absent

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    std::vector<clinical::PatientRecord> patients_;
};

} // namespace genu::ui
