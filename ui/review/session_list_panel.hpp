#pragma once

// The review's list of recorded sessions, filtered by patient (record number or pseudonym) and
// status; choosing one shows it.

#include "core/clinical/session_record.hpp"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLineEdit;
class QTableWidget;

namespace genu::ui {

class SessionListPanel : public QWidget {
    Q_OBJECT
public:
    explicit SessionListPanel(QWidget* parent = nullptr);

    void setSessions(std::vector<clinical::SessionRecord> sessions);
    // The session shown (selected in the list when it is listed).
    void setCurrent(std::optional<qint64> sessionId);
    bool lists(qint64 sessionId) const;
    QTableWidget& table() const noexcept { return *table_; }

signals:
    void sessionChosen(qint64 sessionId);
    void refreshRequested();

private:
    void fillTable();

    std::vector<clinical::SessionRecord> sessions_;
    std::optional<qint64> current_;
    QLineEdit* patientFilter_ = nullptr;
    QComboBox* statusFilter_ = nullptr;
    QTableWidget* table_ = nullptr;
};

} // namespace genu::ui
