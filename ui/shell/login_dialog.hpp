#pragma once

// Signing in, and opening the screen again after the inactivity lock (the same user types the
// password again, or signs out so that someone else can sign in). The messages say what happened
// in the user's language: a wrong name or password (the same answer for both, so that the dialog
// does not reveal which names exist), a locked account with the time it opens again, a
// deactivated account.

#include "ui/services/account_service.hpp"

#include <QDialog>

#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace genu::ui {

class LoginDialog : public QDialog {
    Q_OBJECT
public:
    enum class Mode { SignIn, Unlock };

    // Unlock: USER is fixed (the one signed in when the screen locked).
    LoginDialog(
        AccountService& accounts, Mode mode, const QString& user = {}, QWidget* parent = nullptr);

    const std::optional<SignedInUser>& user() const noexcept { return user_; }
    // Unlock mode: the user chose to sign out instead.
    bool signOutChosen() const noexcept { return signOutChosen_; }

    QLineEdit* nameEdit() const noexcept { return name_; }
    QLineEdit* passwordEdit() const noexcept { return password_; }
    QPushButton* signInButton() const noexcept { return signIn_; }
    QString message() const;

    // The message for a refused sign-in, in the user's language.
    static QString refusalMessage(const SignInError& error);

public slots:
    void attemptSignIn();

private:
    AccountService& accounts_;
    Mode mode_;
    QLineEdit* name_ = nullptr;
    QLineEdit* password_ = nullptr;
    QLabel* message_ = nullptr;
    QPushButton* signIn_ = nullptr;
    std::optional<SignedInUser> user_;
    bool signOutChosen_ = false;
};

} // namespace genu::ui
