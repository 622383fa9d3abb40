#include "ui/patients/patient_table_model.hpp"

#include "ui/patients/patient_labels.hpp"

namespace genu::ui {

PatientTableModel::PatientTableModel(QObject* parent) : QAbstractTableModel(parent) { }

void PatientTableModel::setPatients(std::vector<clinical::PatientRecord> patients)
{
    beginResetModel();
    patients_ = std::move(patients);
    endResetModel();
}

const clinical::PatientRecord* PatientTableModel::patientAt(int row) const noexcept
{
    if (row < 0 || static_cast<std::size_t>(row) >= patients_.size()) {
        return nullptr;
    }
    return &patients_[static_cast<std::size_t>(row)];
}

int PatientTableModel::rowOf(std::int64_t id) const noexcept
{
    for (std::size_t i = 0; i < patients_.size(); ++i) {
        if (patients_[i].id == id) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int PatientTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(patients_.size());
}

int PatientTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant PatientTableModel::data(const QModelIndex& index, int role) const
{
    const clinical::PatientRecord* p = patientAt(index.row());
    if (p == nullptr) {
        return {};
    }
    if (role == Qt::UserRole) {
        return QVariant::fromValue<qint64>(p->id);
    }
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole) {
        return {};
    }
    switch (index.column()) {
    case RecordNumber:
        return QString::fromStdString(p->mrn);
    case Name:
        if (p->familyName.empty() && p->givenName.empty()) {
            return tr("(pseudonymised)");
        }
        return QString::fromStdString(p->familyName) + QStringLiteral(", ") +
            QString::fromStdString(p->givenName);
    case BirthDate:
        return QString::fromStdString(p->birthDate);
    case Sex:
        return PatientLabels::sex(p->sex);
    case Side:
        return PatientLabels::side(p->affectedSide);
    case Category:
        return PatientLabels::diagnosisCategory(p->diagnosisCategory);
    case Diagnosis:
        return QString::fromStdString(p->diagnosis);
    case Status:
        return p->archived ? tr("Archived") : tr("Active");
    default:
        return {};
    }
}

QVariant PatientTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case RecordNumber:
        return tr("Record no.");
    case Name:
        return tr("Name");
    case BirthDate:
        return tr("Born");
    case Sex:
        return tr("Sex");
    case Side:
        return tr("Affected side");
    case Category:
        return tr("Diagnosis category");
    case Diagnosis:
        return tr("Diagnosis");
    case Status:
        return tr("Status");
    default:
        return {};
    }
}

} // namespace genu::ui
