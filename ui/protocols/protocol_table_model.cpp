#include "ui/protocols/protocol_table_model.hpp"

#include "ui/protocols/protocol_parameters.hpp"

namespace genu::ui {

ProtocolTableModel::ProtocolTableModel(QObject* parent) : QAbstractTableModel(parent) { }

void ProtocolTableModel::setProtocols(std::vector<clinical::ProtocolVersion> protocols)
{
    beginResetModel();
    protocols_ = std::move(protocols);
    endResetModel();
}

const clinical::ProtocolVersion* ProtocolTableModel::protocolAt(int row) const noexcept
{
    if (row < 0 || static_cast<std::size_t>(row) >= protocols_.size()) {
        return nullptr;
    }
    return &protocols_[static_cast<std::size_t>(row)];
}

int ProtocolTableModel::rowOfName(const std::string& name) const noexcept
{
    for (std::size_t i = 0; i < protocols_.size(); ++i) {
        if (protocols_[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int ProtocolTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(protocols_.size());
}

int ProtocolTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString ProtocolTableModel::originText(clinical::ProtocolOrigin origin)
{
    return origin == clinical::ProtocolOrigin::Template ? tr("Template") : tr("Clinic");
}

QString ProtocolTableModel::estimatorText(const std::string& estimator)
{
    if (estimator == "wls") {
        return tr("WLS");
    }
    if (estimator == "rls") {
        return tr("RLS");
    }
    return tr("Automatic");
}

QVariant ProtocolTableModel::data(const QModelIndex& index, int role) const
{
    const clinical::ProtocolVersion* p = protocolAt(index.row());
    if (p == nullptr) {
        return {};
    }
    if (role == Qt::UserRole) {
        return QVariant::fromValue<qint64>(p->id);
    }
    if (role == Qt::TextAlignmentRole && index.column() == Version) {
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    switch (index.column()) {
    case Name:
        return QString::fromStdString(p->name);
    case Origin:
        return originText(p->origin);
    case Version:
        return p->version;
    case Exercise:
        return ProtocolParameters::exerciseLabel(p->exercise);
    case Mode:
        return p->mode == "active" ? tr("Active") : tr("Passive");
    case Estimator:
        return estimatorText(p->estimator);
    case Created:
        return QString::fromStdString(p->createdAt.substr(0, 10));
    default:
        return {};
    }
}

QVariant ProtocolTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case Name:
        return tr("Protocol");
    case Origin:
        return tr("Origin");
    case Version:
        return tr("Version");
    case Exercise:
        return tr("Exercise");
    case Mode:
        return tr("Mode");
    case Estimator:
        return tr("Estimator");
    case Created:
        return tr("Saved");
    default:
        return {};
    }
}

} // namespace genu::ui
