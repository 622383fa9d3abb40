#pragma once

// The administrator's accounts page: every account with its role and state (active, deactivated,
// locked until when), a form to add an account with its role, and for the selected account:
// a new password, deactivate or activate, unlock. The repositories audit each change.

#include "ui/services/account_service.hpp"

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace genu::ui {

class UsersPage : public QWidget {
    Q_OBJECT
public:
    explicit UsersPage(AccountService& accounts, QWidget* parent = nullptr);

    QTableWidget* table() const noexcept { return table_; }
    QLineEdit* newNameEdit() const noexcept { return newName_; }
    QComboBox* newRoleBox() const noexcept { return newRole_; }
    QLineEdit* newPasswordEdit() const noexcept { return newPassword_; }
    QLineEdit* newConfirmationEdit() const noexcept { return newConfirmation_; }
    QPushButton* addButton() const noexcept { return add_; }
    QLineEdit* resetPasswordEdit() const noexcept { return resetPassword_; }
    QLineEdit* resetConfirmationEdit() const noexcept { return resetConfirmation_; }
    QPushButton* resetButton() const noexcept { return reset_; }
    QPushButton* activeButton() const noexcept { return active_; }
    QPushButton* unlockButton() const noexcept { return unlock_; }
    QString message() const;

    // Selects the account NAME in the table; false when there is none.
    bool selectUser(const QString& name);

public slots:
    void refresh();
    void addUser();
    void resetSelectedPassword();
    void toggleSelectedActive();
    void unlockSelected();

protected:
    void showEvent(QShowEvent* event) override;

private:
    const clinical::UserRecord* selected() const;
    void updateSelection();
    void report(const ServiceError& error);

    AccountService& accounts_;
    std::vector<clinical::UserRecord> users_;
    QTableWidget* table_ = nullptr;
    QLineEdit* newName_ = nullptr;
    QComboBox* newRole_ = nullptr;
    QLineEdit* newPassword_ = nullptr;
    QLineEdit* newConfirmation_ = nullptr;
    QPushButton* add_ = nullptr;
    QLabel* selectedTitle_ = nullptr;
    QLineEdit* resetPassword_ = nullptr;
    QLineEdit* resetConfirmation_ = nullptr;
    QPushButton* reset_ = nullptr;
    QPushButton* active_ = nullptr;
    QPushButton* unlock_ = nullptr;
    QLabel* message_ = nullptr;
};

// "until 14:05" for a lock that has not run out, empty otherwise; lockedUntilUtc is ISO 8601 UTC.
QString lockText(const std::string& lockedUntilUtc);

} // namespace genu::ui
