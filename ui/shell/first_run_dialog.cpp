#include "ui/shell/first_run_dialog.hpp"

#include "ui/shell/dialog_header.hpp"
#include "ui/shell/page_header.hpp"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace genu::ui {

FirstRunDialog::FirstRunDialog(AccountService& accounts, QWidget* parent)
    : QDialog(parent), accounts_(accounts)
{
    setObjectName(QStringLiteral("firstRunDialog"));
    setWindowTitle(tr("Welcome to Genu"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);
    layout->setSpacing(12);
    layout->addWidget(dialogHeader(tr("Welcome to Genu"),
        tr("This is the first start on this workstation. Create the administrator account: "
           "the administrator manages the accounts, the settings and the robot description. "
           "There is no default password."),
        this));

    auto* form = new QFormLayout();
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("administratorName"));
    name_->setToolTip(tr("e.g. admin or maria.lopez"));
    nameError_ = new QLabel(this);
    password_ = new QLineEdit(this);
    password_->setObjectName(QStringLiteral("administratorPassword"));
    password_->setEchoMode(QLineEdit::Password);
    rule_ = new QuietLabel(QString(), this);
    passwordError_ = new QLabel(this);
    confirmation_ = new QLineEdit(this);
    confirmation_->setObjectName(QStringLiteral("administratorConfirmation"));
    confirmation_->setEchoMode(QLineEdit::Password);
    confirmationError_ = new QLabel(this);
    for (QLabel* error : {nameError_, passwordError_, confirmationError_}) {
        error->setProperty("role", QStringLiteral("fieldError"));
        error->setWordWrap(true);
        error->hide();
    }
    form->addRow(tr("&Name:"), name_);
    form->addRow(QString(), nameError_);
    form->addRow(tr("&Password:"), password_);
    form->addRow(QString(), rule_);
    form->addRow(QString(), passwordError_);
    form->addRow(tr("&Repeat password:"), confirmation_);
    form->addRow(QString(), confirmationError_);
    layout->addLayout(form);

    message_ = new QLabel(this);
    message_->setProperty("role", QStringLiteral("fieldError"));
    message_->setWordWrap(true);
    message_->hide();
    layout->addWidget(message_);
    layout->addStretch(1);

    auto* buttons = new QDialogButtonBox(this);
    create_ = buttons->addButton(tr("&Create administrator"), QDialogButtonBox::AcceptRole);
    create_->setProperty("role", QStringLiteral("primary"));
    create_->setDefault(true);
    buttons->addButton(QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    connect(create_, &QPushButton::clicked, this, &FirstRunDialog::createAdministrator);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(password_, &QLineEdit::textChanged, this, &FirstRunDialog::updateRule);
    connect(confirmation_, &QLineEdit::textChanged, this, &FirstRunDialog::updateRule);
    updateRule();
    setMinimumWidth(fontMetrics().averageCharWidth() * 70);
}

QString FirstRunDialog::message() const
{
    for (const QLabel* label : {nameError_, passwordError_, confirmationError_, message_}) {
        if (!label->isHidden() && !label->text().isEmpty()) {
            return label->text();
        }
    }
    return {};
}

void FirstRunDialog::updateRule()
{
    const qsizetype length = password_->text().size();
    rule_->setText(length >= kMinimumPasswordLength
            ? tr("Long enough. A sentence of a few words is easy to remember and hard to guess.")
            : tr("At least %1 characters (%2 more).")
                  .arg(kMinimumPasswordLength)
                  .arg(kMinimumPasswordLength - length));
}

void FirstRunDialog::showError(QLabel* where, const QString& text)
{
    where->setText(text);
    where->show();
}

void FirstRunDialog::createAdministrator()
{
    for (QLabel* label : {nameError_, passwordError_, confirmationError_, message_}) {
        label->hide();
    }
    const QString name = name_->text().trimmed();
    if (name.isEmpty()) {
        showError(nameError_, tr("Enter a name for the administrator."));
        name_->setFocus();
        return;
    }
    if (password_->text().size() < kMinimumPasswordLength) {
        showError(passwordError_,
            tr("The password needs at least %1 characters.").arg(kMinimumPasswordLength));
        password_->setFocus();
        return;
    }
    if (password_->text() != confirmation_->text()) {
        showError(
            confirmationError_, tr("The two passwords differ. Type the same password twice."));
        confirmation_->clear();
        confirmation_->setFocus();
        return;
    }
    try {
        accounts_.checkPasswordStrength(password_->text().toStdString());
        administrator_ =
            accounts_.createFirstAdministrator(name.toStdString(), password_->text().toStdString());
    } catch (const ServiceError& error) {
        QLabel* where = error.field() == "user" || error.field() == "name" ? nameError_
            : error.field() == "password"                                  ? passwordError_
                                                                           : message_;
        showError(where, QString::fromStdString(error.what()));
        return;
    }
    accept();
}

} // namespace genu::ui
