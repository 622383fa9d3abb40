#include "ui/review/session_list_panel.hpp"

#include "ui/review/review_widgets.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace genu::ui {

SessionListPanel::SessionListPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    patientFilter_ = new QLineEdit;
    patientFilter_->setObjectName(QStringLiteral("reviewPatientFilter"));
    patientFilter_->setPlaceholderText(tr("Record number or pseudonym"));
    patientFilter_->setClearButtonEnabled(true);
    statusFilter_ = new QComboBox;
    statusFilter_->setObjectName(QStringLiteral("reviewStatusFilter"));
    statusFilter_->addItem(tr("All"), QString());
    for (const clinical::SessionStatus s : {clinical::SessionStatus::Completed,
             clinical::SessionStatus::Stopped, clinical::SessionStatus::Aborted,
             clinical::SessionStatus::Interrupted, clinical::SessionStatus::Running}) {
        const QString name = QString::fromStdString(clinical::statusName(s));
        statusFilter_->addItem(name, name);
    }
    auto* form = new QFormLayout;
    auto* patientLabel = new QLabel(tr("&Patient:"));
    patientLabel->setBuddy(patientFilter_);
    auto* statusLabel = new QLabel(tr("S&tatus:"));
    statusLabel->setBuddy(statusFilter_);
    form->addRow(patientLabel, patientFilter_);
    form->addRow(statusLabel, statusFilter_);
    table_ = makeReviewTable(QStringLiteral("reviewSessionTable"),
        {tr("Id"), tr("Patient"), tr("Protocol"), tr("Status"), tr("Started"), tr("Samples"),
            tr("Leg mass")});
    table_->setSortingEnabled(false);
    auto* refresh = new QPushButton(tr("Re&fresh"));
    refresh->setObjectName(QStringLiteral("reviewRefresh"));
    layout->addLayout(form);
    layout->addWidget(table_, 1);
    layout->addWidget(refresh);

    connect(patientFilter_, &QLineEdit::textChanged, this, [this] { fillTable(); });
    connect(statusFilter_, &QComboBox::currentIndexChanged, this, [this] { fillTable(); });
    connect(refresh, &QPushButton::clicked, this, &SessionListPanel::refreshRequested);
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto selected = table_->selectedItems();
        if (!selected.isEmpty()) {
            const qint64 id =
                table_->item(selected.front()->row(), 0)->data(Qt::UserRole).toLongLong();
            if (!current_ || *current_ != id) {
                emit sessionChosen(id);
            }
        }
    });
}

void SessionListPanel::setSessions(std::vector<clinical::SessionRecord> sessions)
{
    sessions_ = std::move(sessions);
    fillTable();
}

void SessionListPanel::setCurrent(std::optional<qint64> sessionId)
{
    current_ = sessionId;
    fillTable();
}

bool SessionListPanel::lists(qint64 sessionId) const
{
    return std::any_of(sessions_.begin(), sessions_.end(),
        [sessionId](const clinical::SessionRecord& s) { return s.id == sessionId; });
}

void SessionListPanel::fillTable()
{
    const QString patient = patientFilter_->text().trimmed();
    const QString status = statusFilter_->currentData().toString();
    const QSignalBlocker block(table_);
    table_->setRowCount(0);
    for (const clinical::SessionRecord& s : sessions_) {
        if ((!patient.isEmpty() &&
                !QString::fromStdString(s.patient).contains(patient, Qt::CaseInsensitive)) ||
            (!status.isEmpty() &&
                QString::fromStdString(clinical::statusName(s.status)) != status)) {
            continue;
        }
        const int row = table_->rowCount();
        table_->insertRow(row);
        setReviewRow(table_, row,
            {QString::number(s.id), QString::fromStdString(s.patient),
                tr("%1 v%2").arg(QString::fromStdString(s.protocol)).arg(s.protocolVersion),
                QString::fromStdString(clinical::statusName(s.status)),
                QString::fromStdString(s.startedAt), QString::number(s.samples),
                s.legMassKg ? tr("%1 kg").arg(reviewNumber(*s.legMassKg, 2)) : tr("not measured")});
        table_->item(row, 0)->setData(Qt::UserRole, static_cast<qint64>(s.id));
        if (current_ && *current_ == s.id) {
            table_->selectRow(row);
        }
    }
    table_->resizeColumnsToContents();
}

} // namespace genu::ui
