#include "ui/shell/users_page.hpp"

#include "ui/shell/first_run_dialog.hpp"
#include "ui/shell/main_window.hpp"
#include "ui/shell/page_header.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace genu::ui {

namespace {

enum Column { NameColumn, RoleColumn, StateColumn, FailedColumn, CreatedColumn, ColumnCount };

QString localTime(const std::string& utc, QLocale::FormatType format)
{
    const QDateTime t = QDateTime::fromString(QString::fromStdString(utc), Qt::ISODateWithMs);
    return t.isValid() ? QLocale().toString(t.toLocalTime(), format) : QString::fromStdString(utc);
}

bool lockedNow(const clinical::UserRecord& user)
{
    const QDateTime until =
        QDateTime::fromString(QString::fromStdString(user.lockedUntil), Qt::ISODateWithMs);
    return until.isValid() && until > QDateTime::currentDateTimeUtc();
}

} // namespace

QString lockText(const std::string& lockedUntilUtc)
{
    const QDateTime until =
        QDateTime::fromString(QString::fromStdString(lockedUntilUtc), Qt::ISODateWithMs);
    if (!until.isValid() || until <= QDateTime::currentDateTimeUtc()) {
        return {};
    }
    return UsersPage::tr("until %1")
        .arg(QLocale().toString(until.toLocalTime().time(), QLocale::ShortFormat));
}

UsersPage::UsersPage(AccountService& accounts, QWidget* parent)
    : QWidget(parent), accounts_(accounts)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);
    addPageHeader(layout, tr("Users"),
        tr("Accounts of this clinic. Therapists run sessions and keep the records; researchers see "
           "pseudonymised "
           "data only; administrators manage accounts and settings. Every change is recorded in "
           "the audit trail."),
        this);

    auto* row = new QHBoxLayout();
    row->setSpacing(20);
    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName(QStringLiteral("usersTable"));
    table_->setHorizontalHeaderLabels(
        {tr("User"), tr("Role"), tr("State"), tr("Failed sign-ins"), tr("Created")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->setShowGrid(false);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
    row->addWidget(table_, 3);

    auto* side = new QVBoxLayout();
    auto* addBox = new QGroupBox(tr("New account"), this);
    auto* addForm = new QFormLayout(addBox);
    newName_ = new QLineEdit(addBox);
    newName_->setObjectName(QStringLiteral("newUserName"));
    newName_->setToolTip(tr("e.g. maria.lopez"));
    newRole_ = new QComboBox(addBox);
    newRole_->setObjectName(QStringLiteral("newUserRole"));
    for (const clinical::Role role :
        {clinical::Role::Therapist, clinical::Role::Researcher, clinical::Role::Administrator}) {
        newRole_->addItem(roleTitle(role), static_cast<int>(role));
    }
    newPassword_ = new QLineEdit(addBox);
    newPassword_->setEchoMode(QLineEdit::Password);
    newPassword_->setToolTip(tr("at least %1 characters").arg(kMinimumPasswordLength));
    newConfirmation_ = new QLineEdit(addBox);
    newConfirmation_->setEchoMode(QLineEdit::Password);
    add_ = new QPushButton(tr("&Add account"), addBox);
    add_->setProperty("role", QStringLiteral("primary"));
    addForm->addRow(tr("&Name:"), newName_);
    addForm->addRow(tr("&Role:"), newRole_);
    addForm->addRow(tr("&Password:"), newPassword_);
    addForm->addRow(QString(),
        new QuietLabel(tr("at least %1 characters").arg(kMinimumPasswordLength), addBox));
    addForm->addRow(tr("Re&peat:"), newConfirmation_);
    addForm->addRow(QString(), add_);
    side->addWidget(addBox);

    auto* selectedBox = new QGroupBox(tr("Selected account"), this);
    auto* selectedLayout = new QVBoxLayout(selectedBox);
    selectedTitle_ = new QLabel(selectedBox);
    selectedTitle_->setWordWrap(true);
    selectedLayout->addWidget(selectedTitle_);
    auto* resetForm = new QFormLayout();
    resetPassword_ = new QLineEdit(selectedBox);
    resetPassword_->setEchoMode(QLineEdit::Password);
    resetConfirmation_ = new QLineEdit(selectedBox);
    resetConfirmation_->setEchoMode(QLineEdit::Password);
    reset_ = new QPushButton(tr("&Set password"), selectedBox);
    resetForm->addRow(tr("New pass&word:"), resetPassword_);
    resetForm->addRow(tr("Repea&t:"), resetConfirmation_);
    resetForm->addRow(QString(), reset_);
    selectedLayout->addLayout(resetForm);
    auto* actions = new QHBoxLayout();
    active_ = new QPushButton(tr("&Deactivate"), selectedBox);
    unlock_ = new QPushButton(tr("&Unlock"), selectedBox);
    actions->addWidget(active_);
    actions->addWidget(unlock_);
    selectedLayout->addLayout(actions);
    side->addWidget(selectedBox);
    side->addStretch(1);
    row->addLayout(side, 2);
    layout->addLayout(row, 1);

    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("usersMessage"));
    message_->setWordWrap(true);
    message_->hide();
    layout->addWidget(message_);

    connect(add_, &QPushButton::clicked, this, &UsersPage::addUser);
    connect(reset_, &QPushButton::clicked, this, &UsersPage::resetSelectedPassword);
    connect(active_, &QPushButton::clicked, this, &UsersPage::toggleSelectedActive);
    connect(unlock_, &QPushButton::clicked, this, &UsersPage::unlockSelected);
    connect(table_, &QTableWidget::itemSelectionChanged, this, &UsersPage::updateSelection);
    setTabOrder(table_, newName_);
    setTabOrder(newName_, newRole_);
    setTabOrder(newRole_, newPassword_);
    setTabOrder(newPassword_, newConfirmation_);
    setTabOrder(newConfirmation_, add_);
    setTabOrder(add_, resetPassword_);
    setTabOrder(resetPassword_, resetConfirmation_);
    setTabOrder(resetConfirmation_, reset_);
    setTabOrder(reset_, active_);
    setTabOrder(active_, unlock_);
    updateSelection();
}

QString UsersPage::message() const { return message_->isHidden() ? QString() : message_->text(); }

void UsersPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    refresh();
}

void UsersPage::report(const ServiceError& error)
{
    showMessage(message_, MessageKind::Error, QString::fromStdString(error.what()));
}

void UsersPage::refresh()
{
    const QString keep = selected() ? QString::fromStdString(selected()->name) : QString();
    try {
        users_ = accounts_.users();
    } catch (const ServiceError& error) {
        users_.clear();
        report(error);
    }
    table_->setRowCount(static_cast<int>(users_.size()));
    for (std::size_t i = 0; i < users_.size(); ++i) {
        const clinical::UserRecord& u = users_[i];
        const int r = static_cast<int>(i);
        QString state = u.active ? tr("Active") : tr("Deactivated");
        if (lockedNow(u)) {
            state = tr("Locked %1").arg(lockText(u.lockedUntil));
        }
        table_->setItem(r, NameColumn, new QTableWidgetItem(QString::fromStdString(u.name)));
        table_->setItem(r, RoleColumn, new QTableWidgetItem(roleTitle(u.role)));
        table_->setItem(r, StateColumn, new QTableWidgetItem(state));
        auto* failed = new QTableWidgetItem(QString::number(u.failedLogins));
        failed->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, FailedColumn, failed);
        table_->setItem(
            r, CreatedColumn, new QTableWidgetItem(localTime(u.createdAt, QLocale::ShortFormat)));
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
    if (!keep.isEmpty()) {
        selectUser(keep);
    }
    updateSelection();
}

bool UsersPage::selectUser(const QString& name)
{
    for (int r = 0; r < table_->rowCount(); ++r) {
        if (table_->item(r, NameColumn)->text() == name) {
            table_->selectRow(r);
            return true;
        }
    }
    return false;
}

const clinical::UserRecord* UsersPage::selected() const
{
    const QList<QTableWidgetItem*> items = table_->selectedItems();
    if (items.isEmpty()) {
        return nullptr;
    }
    const auto row = static_cast<std::size_t>(items.front()->row());
    return row < users_.size() ? &users_[row] : nullptr;
}

void UsersPage::updateSelection()
{
    const clinical::UserRecord* user = selected();
    const bool any = user != nullptr;
    for (QWidget* w :
        std::initializer_list<QWidget*>{resetPassword_, resetConfirmation_, reset_, active_}) {
        w->setEnabled(any);
    }
    unlock_->setEnabled(any && lockedNow(*user));
    selectedTitle_->setText(any
            ? tr("<b>%1</b>, %2")
                  .arg(QString::fromStdString(user->name).toHtmlEscaped(), roleTitle(user->role))
            : tr("Select an account in the list."));
    active_->setText(any && !user->active ? tr("&Activate") : tr("&Deactivate"));
}

void UsersPage::addUser()
{
    const QString name = newName_->text().trimmed();
    if (name.isEmpty()) {
        showMessage(message_, MessageKind::Error, tr("Enter a name for the new account."));
        newName_->setFocus();
        return;
    }
    if (newPassword_->text() != newConfirmation_->text()) {
        showMessage(message_, MessageKind::Error,
            tr("The two passwords differ. Type the same password twice."));
        newConfirmation_->clear();
        newConfirmation_->setFocus();
        return;
    }
    const auto role = static_cast<clinical::Role>(newRole_->currentData().toInt());
    try {
        accounts_.checkPasswordStrength(newPassword_->text().toStdString());
        accounts_.createUser(name.toStdString(), role, newPassword_->text().toStdString());
    } catch (const ServiceError& error) {
        report(error);
        return;
    }
    newName_->clear();
    newPassword_->clear();
    newConfirmation_->clear();
    refresh();
    selectUser(name);
    showMessage(message_, MessageKind::Information,
        tr("Account %1 (%2) added.").arg(name, roleTitle(role)));
}

void UsersPage::resetSelectedPassword()
{
    const clinical::UserRecord* user = selected();
    if (user == nullptr) {
        return;
    }
    if (resetPassword_->text() != resetConfirmation_->text()) {
        showMessage(message_, MessageKind::Error,
            tr("The two passwords differ. Type the same password twice."));
        resetConfirmation_->clear();
        return;
    }
    const QString name = QString::fromStdString(user->name);
    try {
        accounts_.checkPasswordStrength(resetPassword_->text().toStdString());
        accounts_.resetPassword(user->name, resetPassword_->text().toStdString());
    } catch (const ServiceError& error) {
        report(error);
        return;
    }
    resetPassword_->clear();
    resetConfirmation_->clear();
    showMessage(message_, MessageKind::Information, tr("New password set for %1.").arg(name));
}

void UsersPage::toggleSelectedActive()
{
    const clinical::UserRecord* user = selected();
    if (user == nullptr) {
        return;
    }
    const QString name = QString::fromStdString(user->name);
    const bool activate = !user->active;
    try {
        accounts_.setActive(user->name, activate);
    } catch (const ServiceError& error) {
        report(error);
        return;
    }
    refresh();
    showMessage(message_, MessageKind::Information,
        activate ? tr("%1 can sign in again.").arg(name) : tr("%1 is deactivated.").arg(name));
}

void UsersPage::unlockSelected()
{
    const clinical::UserRecord* user = selected();
    if (user == nullptr) {
        return;
    }
    const QString name = QString::fromStdString(user->name);
    try {
        accounts_.unlock(user->name);
    } catch (const ServiceError& error) {
        report(error);
        return;
    }
    refresh();
    showMessage(message_, MessageKind::Information, tr("%1 is unlocked.").arg(name));
}

} // namespace genu::ui
