#include "ui/shell/audit_page.hpp"

#include "ui/shell/page_header.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace genu::ui {

namespace {

enum Column {
    SeqColumn,
    TimeColumn,
    UserColumn,
    ActionColumn,
    ObjectColumn,
    DetailColumn,
    ColumnCount
};
constexpr std::int64_t kChunk = 2000;

QString localTime(const std::string& utc)
{
    const QDateTime t = QDateTime::fromString(QString::fromStdString(utc), Qt::ISODateWithMs);
    return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))
                       : QString::fromStdString(utc);
}

// The verdict's colours: an intact chain in a calm green, a broken one in the IEC 60601-1-8
// high-priority red.
QString verdictStyle(bool intact)
{
    const QColor colour = intact ? QColor(0x2e, 0x7d, 0x32) : QColor(0xd3, 0x1f, 0x1f);
    return QStringLiteral("QLabel { border: 1px solid %1; border-radius: 6px; padding: 8px; color: "
                          "%1; font-weight: 600; }")
        .arg(colour.name());
}

} // namespace

AuditPage::AuditPage(AccountService& accounts, QWidget* parent)
    : QWidget(parent), accounts_(accounts)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);
    addPageHeader(layout, tr("Audit trail"),
        tr("Who created, changed, viewed, exported or deleted what, and when. The trail is "
           "append-only and each "
           "entry is chained by hash to the previous one, so that any change to it can be "
           "detected."),
        this);

    auto* filters = new QHBoxLayout();
    filter_ = new QLineEdit(this);
    filter_->setObjectName(QStringLiteral("auditFilter"));
    filter_->setToolTip(tr("Search user, object or detail"));
    filter_->setClearButtonEnabled(true);
    action_ = new QComboBox(this);
    action_->setObjectName(QStringLiteral("auditAction"));
    user_ = new QComboBox(this);
    user_->setObjectName(QStringLiteral("auditUser"));
    auto* filterLabel = new QLabel(tr("&Filter:"), this);
    filterLabel->setBuddy(filter_);
    auto* actionLabel = new QLabel(tr("A&ction:"), this);
    actionLabel->setBuddy(action_);
    auto* userLabel = new QLabel(tr("U&ser:"), this);
    userLabel->setBuddy(user_);
    filters->addWidget(filterLabel);
    filters->addWidget(filter_, 2);
    filters->addWidget(actionLabel);
    filters->addWidget(action_, 1);
    filters->addWidget(userLabel);
    filters->addWidget(user_, 1);
    verify_ = new QPushButton(tr("&Verify chain"), this);
    verify_->setObjectName(QStringLiteral("auditVerify"));
    export_ = new QPushButton(tr("&Export CSV..."), this);
    filters->addWidget(verify_);
    filters->addWidget(export_);
    layout->addLayout(filters);

    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("auditVerdict"));
    verdict_->setWordWrap(true);
    verdict_->hide();
    layout->addWidget(verdict_);

    table_ = new QTableWidget(0, ColumnCount, this);
    table_->setObjectName(QStringLiteral("auditTable"));
    table_->setHorizontalHeaderLabels(
        {tr("#"), tr("Time"), tr("User"), tr("Action"), tr("Object"), tr("Detail")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->setShowGrid(false);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(table_, 1);
    count_ = new QuietLabel(QString(), this);
    layout->addWidget(count_);

    connect(filter_, &QLineEdit::textChanged, this, &AuditPage::applyFilter);
    connect(action_, &QComboBox::currentIndexChanged, this, &AuditPage::applyFilter);
    connect(user_, &QComboBox::currentIndexChanged, this, &AuditPage::applyFilter);
    connect(verify_, &QPushButton::clicked, this, &AuditPage::verifyChain);
    connect(export_, &QPushButton::clicked, this, &AuditPage::exportShown);
}

void AuditPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    refresh();
}

void AuditPage::refresh()
{
    entries_.clear();
    try {
        for (std::int64_t from = 1;;) {
            std::vector<AuditRecord> chunk = accounts_.auditTrail(from, kChunk);
            if (chunk.empty()) {
                break;
            }
            from = chunk.back().seq + 1;
            const bool last = static_cast<std::int64_t>(chunk.size()) < kChunk;
            entries_.insert(entries_.end(), std::make_move_iterator(chunk.begin()),
                std::make_move_iterator(chunk.end()));
            if (last) {
                break;
            }
        }
    } catch (const ServiceError& error) {
        showMessage(verdict_, MessageKind::Error, QString::fromStdString(error.what()));
    }
    // The filter choices are what the trail holds; the current choice is kept.
    const QString action = action_->currentData().toString();
    const QString user = user_->currentData().toString();
    QSet<QString> actions;
    QSet<QString> users;
    for (const AuditRecord& e : entries_) {
        actions.insert(QString::fromStdString(e.action));
        users.insert(QString::fromStdString(e.userName));
    }
    const QSignalBlocker blockAction(action_);
    const QSignalBlocker blockUser(user_);
    action_->clear();
    action_->addItem(tr("All actions"), QString());
    QStringList sortedActions(actions.begin(), actions.end());
    sortedActions.sort();
    for (const QString& a : sortedActions) {
        action_->addItem(a, a);
    }
    user_->clear();
    user_->addItem(tr("All users"), QString());
    QStringList sortedUsers(users.begin(), users.end());
    sortedUsers.sort();
    for (const QString& u : sortedUsers) {
        user_->addItem(u, u);
    }
    action_->setCurrentIndex(std::max(0, action_->findData(action)));
    user_->setCurrentIndex(std::max(0, user_->findData(user)));
    applyFilter();
}

void AuditPage::applyFilter()
{
    const QString text = filter_->text().trimmed();
    const QString action = action_->currentData().toString();
    const QString user = user_->currentData().toString();
    shown_.clear();
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
        if (!action.isEmpty() && QString::fromStdString(it->action) != action) {
            continue;
        }
        if (!user.isEmpty() && QString::fromStdString(it->userName) != user) {
            continue;
        }
        if (!text.isEmpty()) {
            const QString haystack = QString::fromStdString(it->userName + ' ' + it->objectType +
                ' ' + it->objectId + ' ' + it->detail + ' ' + it->action);
            if (!haystack.contains(text, Qt::CaseInsensitive)) {
                continue;
            }
        }
        shown_.push_back(*it);
    }
    table_->setRowCount(static_cast<int>(shown_.size()));
    for (std::size_t i = 0; i < shown_.size(); ++i) {
        const AuditRecord& e = shown_[i];
        const int r = static_cast<int>(i);
        auto* seq = new QTableWidgetItem(QString::number(e.seq));
        seq->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table_->setItem(r, SeqColumn, seq);
        table_->setItem(r, TimeColumn, new QTableWidgetItem(localTime(e.at)));
        table_->setItem(r, UserColumn, new QTableWidgetItem(QString::fromStdString(e.userName)));
        table_->setItem(r, ActionColumn, new QTableWidgetItem(QString::fromStdString(e.action)));
        const std::string object =
            e.objectId.empty() ? e.objectType : e.objectType + ' ' + e.objectId;
        table_->setItem(r, ObjectColumn, new QTableWidgetItem(QString::fromStdString(object)));
        auto* detail = new QTableWidgetItem(QString::fromStdString(e.detail));
        detail->setToolTip(tr("hash %1").arg(QString::fromStdString(e.hash)));
        table_->setItem(r, DetailColumn, detail);
    }
    table_->resizeColumnsToContents();
    table_->horizontalHeader()->setSectionResizeMode(DetailColumn, QHeaderView::Stretch);
    count_->setText(tr("%1 of %2 entries shown").arg(shown_.size()).arg(entries_.size()));
}

void AuditPage::verifyChain()
{
    try {
        const AuditCheck check = accounts_.verifyAuditTrail();
        if (check.intact) {
            verdict_->setText(tr("The audit trail is intact: %1 entries, every hash matches its "
                                 "entry and the one before.")
                                  .arg(check.entries));
        } else {
            const QString where =
                check.firstBadSeq ? tr("at entry #%1").arg(*check.firstBadSeq) : tr("somewhere");
            verdict_->setText(
                tr("The audit trail has been altered %1: %2. Keep this database for inspection and "
                   "contact the person responsible for data protection.")
                    .arg(where, QString::fromStdString(check.problem)));
        }
        verdict_->setStyleSheet(verdictStyle(check.intact));
        verdict_->show();
    } catch (const ServiceError& error) {
        verdict_->setStyleSheet(verdictStyle(false));
        verdict_->setText(QString::fromStdString(error.what()));
        verdict_->show();
    }
    refresh();
}

void AuditPage::exportShown()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the audit trail"),
        QDir::home().filePath(QStringLiteral("genu-audit.csv")), tr("CSV files (*.csv)"));
    if (!path.isEmpty()) {
        exportTo(path);
    }
}

bool AuditPage::exportTo(const QString& path)
{
    try {
        const std::size_t rows = accounts_.exportAuditTrail(shown_, path.toStdString());
        verdict_->setStyleSheet(QString());
        showMessage(verdict_, MessageKind::Information,
            tr("%1 entries exported to %2.").arg(rows).arg(QDir::toNativeSeparators(path)));
    } catch (const ServiceError& error) {
        showMessage(verdict_, MessageKind::Error, QString::fromStdString(error.what()));
        return false;
    }
    refresh();
    return true;
}

} // namespace genu::ui
