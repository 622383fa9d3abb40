#include "ui/patients/session_table_model.hpp"

#include "ui/patients/patient_labels.hpp"
#include "ui/patients/session_trends.hpp"

#include <QDateTime>
#include <QLocale>

namespace genu::ui {

namespace {

QString statusText(clinical::SessionStatus status)
{
    switch (status) {
    case clinical::SessionStatus::Running:
        return SessionTableModel::tr("Running");
    case clinical::SessionStatus::Completed:
        return SessionTableModel::tr("Completed");
    case clinical::SessionStatus::Stopped:
        return SessionTableModel::tr("Stopped");
    case clinical::SessionStatus::Aborted:
        return SessionTableModel::tr("Aborted");
    case clinical::SessionStatus::Interrupted:
        return SessionTableModel::tr("Interrupted");
    }
    return {};
}

QString duration(const std::optional<double>& seconds)
{
    if (!seconds) {
        return {};
    }
    const int s = static_cast<int>(*seconds + 0.5);
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

SessionTableModel::SessionTableModel(QObject* parent) : QAbstractTableModel(parent) { }

void SessionTableModel::setSessions(std::vector<clinical::SessionRecord> sessions)
{
    beginResetModel();
    sessions_ = std::move(sessions);
    endResetModel();
}

const clinical::SessionRecord* SessionTableModel::sessionAt(int row) const noexcept
{
    if (row < 0 || static_cast<std::size_t>(row) >= sessions_.size()) {
        return nullptr;
    }
    return &sessions_[static_cast<std::size_t>(row)];
}

int SessionTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(sessions_.size());
}

int SessionTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SessionTableModel::data(const QModelIndex& index, int role) const
{
    const clinical::SessionRecord* s = sessionAt(index.row());
    if (s == nullptr) {
        return {};
    }
    if (role == Qt::UserRole) {
        return QVariant::fromValue<qint64>(s->id);
    }
    if (role == Qt::TextAlignmentRole &&
        (index.column() == LegMass || index.column() == TrackingError ||
            index.column() == Duration)) {
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    const QLocale locale;
    switch (index.column()) {
    case Started: {
        const QDateTime t = trendPointOf(*s).startedAt;
        return t.isValid() ? locale.toString(t.toLocalTime(), QLocale::ShortFormat)
                           : QString::fromStdString(s->startedAt);
    }
    case Protocol:
        return tr("%1 (v%2)").arg(QString::fromStdString(s->protocol)).arg(s->protocolVersion);
    case Side:
        return PatientLabels::side(s->side);
    case Status:
        return statusText(s->status);
    case Duration:
        return duration(s->lastT);
    case Therapist:
        return QString::fromStdString(s->therapist);
    case Estimator:
        return QString::fromStdString(s->estimator).toUpper();
    case LegMass:
        return s->legMassKg ? locale.toString(*s->legMassKg, 'f', 2) : tr("not measured");
    case TrackingError: {
        const auto e = trendPointOf(*s).trackingErrorMm;
        return e ? locale.toString(*e, 'f', 2) : QString();
    }
    default:
        return {};
    }
}

QVariant SessionTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case Started:
        return tr("Started");
    case Protocol:
        return tr("Protocol");
    case Side:
        return tr("Side");
    case Status:
        return tr("Status");
    case Duration:
        return tr("Duration (min:s)");
    case Therapist:
        return tr("Therapist");
    case Estimator:
        return tr("Estimator");
    case LegMass:
        return tr("Leg mass (kg)");
    case TrackingError:
        return tr("Tracking MAE (mm)");
    default:
        return {};
    }
}

} // namespace genu::ui
