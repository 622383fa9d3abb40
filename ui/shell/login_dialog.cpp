#include "ui/shell/login_dialog.hpp"

#include "ui/shell/dialog_header.hpp"

#include <QDateTime>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace genu::ui {

LoginDialog::LoginDialog(AccountService& accounts, Mode mode, const QString& user, QWidget* parent)
    : QDialog(parent), accounts_(accounts), mode_(mode)
{
    setObjectName(
        mode == Mode::SignIn ? QStringLiteral("loginDialog") : QStringLiteral("unlockDialog"));
    setWindowTitle(mode == Mode::SignIn ? tr("Sign in to Genu") : tr("Genu is locked"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);
    layout->setSpacing(12);
    layout->addWidget(mode == Mode::SignIn
            ? dialogHeader(tr("Sign in"),
                  tr("Knee rehabilitation and laxity assessment on the UPV robot."), this)
            : dialogHeader(tr("Screen locked"),
                  tr("Genu locked the screen after a period without use. Type your password to go "
                     "on, "
                     "or sign out so that someone else can sign in."),
                  this));

    auto* form = new QFormLayout();
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    name_ = new QLineEdit(user, this);
    name_->setObjectName(QStringLiteral("userName"));
    name_->setReadOnly(mode == Mode::Unlock);
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("password"));
    password_->setEchoMode(QLineEdit::Password);
    form->addRow(tr("&User:"), name_);
    form->addRow(tr("&Password:"), password_);
    layout->addLayout(form);

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("loginMessage"));
    message_->setProperty("role", QStringLiteral("fieldError"));
    message_->setWordWrap(true);
    message_->hide();
    layout->addWidget(message_);
    layout->addStretch(1);

    auto* buttons = new QDialogButtonBox(this);
    signIn_ = buttons->addButton(
        mode == Mode::SignIn ? tr("&Sign in") : tr("&Unlock"), QDialogButtonBox::AcceptRole);
    signIn_->setProperty("role", QStringLiteral("primary"));
    signIn_->setDefault(true);
    if (mode == Mode::SignIn) {
        buttons->addButton(tr("&Quit"), QDialogButtonBox::RejectRole);
    } else {
        QPushButton* signOut = buttons->addButton(tr("Sign &out"), QDialogButtonBox::RejectRole);
        connect(signOut, &QPushButton::clicked, this, [this] { signOutChosen_ = true; });
    }
    layout->addWidget(buttons);
    connect(signIn_, &QPushButton::clicked, this, &LoginDialog::attemptSignIn);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    (mode == Mode::Unlock || !user.isEmpty() ? password_ : name_)->setFocus();
    setMinimumWidth(fontMetrics().averageCharWidth() * 64);
}

QString LoginDialog::message() const { return message_->isHidden() ? QString() : message_->text(); }

QString LoginDialog::refusalMessage(const SignInError& error)
{
    switch (error.refusal()) {
    case SignInRefusal::WrongCredentials:
        return tr("The user name or the password is wrong. Check both and try again; after several "
                  "failed attempts "
                  "the account is locked for a while.");
    case SignInRefusal::Locked: {
        const QDateTime until = QDateTime::fromString(
            QString::fromStdString(error.lockedUntilUtc()), Qt::ISODateWithMs);
        const QString when = until.isValid()
            ? QLocale().toString(until.toLocalTime().time(), QLocale::ShortFormat)
            : QString();
        return when.isEmpty()
            ? tr("This account is locked after too many failed sign-ins. An administrator can "
                 "unlock it.")
            : tr("This account is locked after too many failed sign-ins, until %1. "
                 "An administrator can unlock it sooner.")
                  .arg(when);
    }
    case SignInRefusal::Deactivated:
        return tr("This account is deactivated. Ask the administrator of the clinic.");
    }
    return QString::fromStdString(error.what());
}

void LoginDialog::attemptSignIn()
{
    message_->hide();
    const QString name = name_->text().trimmed();
    if (name.isEmpty()) {
        message_->setText(tr("Enter your user name."));
        message_->show();
        name_->setFocus();
        return;
    }
    try {
        user_ = accounts_.signIn(name.toStdString(), password_->text().toStdString());
    } catch (const SignInError& error) {
        message_->setText(refusalMessage(error));
        message_->show();
        password_->clear();
        password_->setFocus();
        return;
    } catch (const ServiceError& error) {
        message_->setText(QString::fromStdString(error.what()));
        message_->show();
        return;
    }
    password_->clear();
    accept();
}

} // namespace genu::ui
