#pragma once

// The administrator's view of the audit trail (clinical.md): every entry, filtered by text, user
// and action; the hash chain verified on request with a clear verdict (intact, or where it
// breaks); the shown entries exported as CSV.

#include "ui/services/account_service.hpp"

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace genu::ui {

class AuditPage : public QWidget {
    Q_OBJECT
public:
    explicit AuditPage(AccountService& accounts, QWidget* parent = nullptr);

    QTableWidget* table() const noexcept { return table_; }
    QLineEdit* filterEdit() const noexcept { return filter_; }
    QComboBox* actionBox() const noexcept { return action_; }
    QComboBox* userBox() const noexcept { return user_; }
    QPushButton* verifyButton() const noexcept { return verify_; }
    QLabel* verdictLabel() const noexcept { return verdict_; }
    // The entries the filters let through, newest first.
    const std::vector<AuditRecord>& shown() const noexcept { return shown_; }

public slots:
    void refresh();
    void applyFilter();
    void verifyChain();
    // Asks for a file and exports the shown entries.
    void exportShown();
    // Exports the shown entries to PATH; returns whether it succeeded (the message says).
    bool exportTo(const QString& path);

protected:
    void showEvent(QShowEvent* event) override;

private:
    AccountService& accounts_;
    std::vector<AuditRecord> entries_; // oldest first, as read
    std::vector<AuditRecord> shown_;
    QTableWidget* table_ = nullptr;
    QLineEdit* filter_ = nullptr;
    QComboBox* action_ = nullptr;
    QComboBox* user_ = nullptr;
    QPushButton* verify_ = nullptr;
    QPushButton* export_ = nullptr;
    QLabel* verdict_ = nullptr;
    QLabel* count_ = nullptr;
};

} // namespace genu::ui
