#pragma once

#include "core/clinical/protocol_version.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace genu::ui {

// The protocol library: the newest version of every template and clinic protocol.
class ProtocolTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Name, Origin, Version, Exercise, Mode, Estimator, Created, ColumnCount };

    explicit ProtocolTableModel(QObject* parent = nullptr);

    void setProtocols(std::vector<clinical::ProtocolVersion> protocols);
    const clinical::ProtocolVersion* protocolAt(int row) const noexcept;
    int rowOfName(const std::string& name) const noexcept; // -1 when absent

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    static QString originText(clinical::ProtocolOrigin origin);
    static QString estimatorText(const std::string& estimator);

private:
    std::vector<clinical::ProtocolVersion> protocols_;
};

} // namespace genu::ui
