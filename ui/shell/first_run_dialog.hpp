#pragma once

// The first start of Genu (clinical.md "Accounts and access"): there is no account and no built-in
// default password, so the clinic creates its administrator here: a name and a password typed
// twice, with the password rule shown before it is broken.

#include "ui/services/account_service.hpp"

#include <QDialog>

#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace genu::ui {

class FirstRunDialog : public QDialog {
    Q_OBJECT
public:
    explicit FirstRunDialog(AccountService& accounts, QWidget* parent = nullptr);

    // The administrator created and signed in, once the dialog was accepted.
    const std::optional<SignedInUser>& administrator() const noexcept { return administrator_; }

    QLineEdit* nameEdit() const noexcept { return name_; }
    QLineEdit* passwordEdit() const noexcept { return password_; }
    QLineEdit* confirmationEdit() const noexcept { return confirmation_; }
    QPushButton* createButton() const noexcept { return create_; }
    QString message() const; // the error shown, empty when none

public slots:
    void createAdministrator();

private:
    void showError(QLabel* where, const QString& text);
    void updateRule();

    AccountService& accounts_;
    QLineEdit* name_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLineEdit* confirmation_ = nullptr;
    QLabel* nameError_ = nullptr;
    QLabel* passwordError_ = nullptr;
    QLabel* confirmationError_ = nullptr;
    QLabel* rule_ = nullptr;
    QLabel* message_ = nullptr;
    QPushButton* create_ = nullptr;
    std::optional<SignedInUser> administrator_;
};

// The minimum length of a password (the repositories' rule, shown before it is broken).
inline constexpr int kMinimumPasswordLength = 10;

} // namespace genu::ui
