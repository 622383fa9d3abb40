#pragma once

#include "core/clinical/session_record.hpp"

#include <QAbstractTableModel>

#include <vector>

namespace genu::ui {

// A patient's recorded sessions, newest first, as the history view lists them.
class SessionTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        Started,
        Protocol,
        Side,
        Status,
        Duration,
        Therapist,
        Estimator,
        LegMass,
        TrackingError,
        ColumnCount
    };

    explicit SessionTableModel(QObject* parent = nullptr);

    void setSessions(std::vector<clinical::SessionRecord> sessions);
    const clinical::SessionRecord* sessionAt(int row) const noexcept;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    std::vector<clinical::SessionRecord> sessions_;
};

} // namespace genu::ui
