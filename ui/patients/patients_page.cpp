#include "ui/patients/patients_page.hpp"

#include "ui/patients/patient_form.hpp"
#include "ui/patients/patient_history_view.hpp"
#include "ui/patients/patient_labels.hpp"
#include "ui/patients/patient_table_model.hpp"
#include "ui/services/patient_service.hpp"
#include "ui/services/service_error.hpp"
#include "ui/widgets/record_table.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFrame>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace genu::ui {

namespace {

QComboBox* filterBox(const QString& objectName, const QString& all,
    const std::vector<std::pair<std::string, QString>>& choices)
{
    auto* box = new QComboBox;
    box->setObjectName(objectName);
    box->addItem(all, QString());
    for (const auto& [code, label] : choices) {
        box->addItem(label, QString::fromStdString(code));
    }
    return box;
}

} // namespace

PatientsPage::PatientsPage(
    PatientService& patients, SessionHistoryService& history, QWidget* parent)
    : QWidget(parent), patients_(patients)
{
    setObjectName(QStringLiteral("patientsPage"));
    // The list.
    listPage_ = new QWidget;
    search_ = new QLineEdit;
    search_->setObjectName(QStringLiteral("searchEdit"));
    search_->setPlaceholderText(tr("Record number or name"));
    search_->setClearButtonEnabled(true);
    auto* searchLabel = new QLabel(tr("Sea&rch:"));
    searchLabel->setBuddy(search_);
    side_ = filterBox(QStringLiteral("sideFilter"), tr("Both sides"), PatientLabels::sides());
    auto* sideLabel = new QLabel(tr("Si&de:"));
    sideLabel->setBuddy(side_);
    category_ = filterBox(QStringLiteral("categoryFilter"), tr("All diagnoses"),
        PatientLabels::diagnosisCategories());
    auto* categoryLabel = new QLabel(tr("Dia&gnosis:"));
    categoryLabel->setBuddy(category_);
    archived_ = new QCheckBox(tr("Show arc&hived"));
    archived_->setObjectName(QStringLiteral("archivedFilter"));

    searchDelay_ = new QTimer(this);
    searchDelay_->setSingleShot(true);
    searchDelay_->setInterval(250);
    connect(searchDelay_, &QTimer::timeout, this, &PatientsPage::refresh);
    connect(search_, &QLineEdit::textChanged, searchDelay_, qOverload<>(&QTimer::start));
    connect(search_, &QLineEdit::returnPressed, this, &PatientsPage::refresh);
    connect(side_, &QComboBox::currentIndexChanged, this, &PatientsPage::refresh);
    connect(category_, &QComboBox::currentIndexChanged, this, &PatientsPage::refresh);
    connect(archived_, &QCheckBox::toggled, this, &PatientsPage::refresh);

    auto* filters = new QHBoxLayout;
    filters->addWidget(searchLabel);
    filters->addWidget(search_, 2);
    filters->addSpacing(search_->fontMetrics().averageCharWidth() * 2);
    filters->addWidget(sideLabel);
    filters->addWidget(side_);
    filters->addWidget(categoryLabel);
    filters->addWidget(category_);
    filters->addWidget(archived_);

    model_ = new PatientTableModel(this);
    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("patientsTable"));
    table_->setModel(model_);
    configureRecordTable(table_);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        &PatientsPage::updateButtons);
    connect(table_, &QTableView::doubleClicked, this, &PatientsPage::openSelectedHistory);
    connect(table_, &QTableView::activated, this, &PatientsPage::openSelectedHistory);

    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("pageMessage"));
    message_->setWordWrap(true);
    message_->hide();
    count_ = new QLabel;

    confirmBar_ = new QFrame;
    confirmBar_->setObjectName(QStringLiteral("archiveConfirmBar"));
    static_cast<QFrame*>(confirmBar_)->setFrameShape(QFrame::StyledPanel);
    confirmText_ = new QLabel;
    confirmText_->setWordWrap(true);
    auto* confirm = new QPushButton(tr("Archive"));
    confirm->setObjectName(QStringLiteral("confirmArchiveButton"));
    auto* keep = new QPushButton(tr("Keep"));
    keep->setObjectName(QStringLiteral("keepButton"));
    connect(confirm, &QPushButton::clicked, this, &PatientsPage::confirmArchive);
    connect(keep, &QPushButton::clicked, confirmBar_, &QWidget::hide);
    auto* confirmLayout = new QHBoxLayout(confirmBar_);
    confirmLayout->addWidget(confirmText_, 1);
    confirmLayout->addWidget(confirm);
    confirmLayout->addWidget(keep);
    confirmBar_->hide();

    new_ = new QPushButton(tr("&New patient"));
    new_->setObjectName(QStringLiteral("newButton"));
    edit_ = new QPushButton(tr("&Edit"));
    edit_->setObjectName(QStringLiteral("editButton"));
    archive_ = new QPushButton(tr("&Archive"));
    archive_->setObjectName(QStringLiteral("archiveButton"));
    open_ = new QPushButton(tr("&History"));
    open_->setObjectName(QStringLiteral("historyButton"));
    start_ = new QPushButton(tr("&Start session"));
    start_->setObjectName(QStringLiteral("startSessionButton"));
    connect(new_, &QPushButton::clicked, this, &PatientsPage::newPatient);
    connect(edit_, &QPushButton::clicked, this, &PatientsPage::editSelected);
    connect(archive_, &QPushButton::clicked, this, &PatientsPage::archiveSelected);
    connect(open_, &QPushButton::clicked, this, &PatientsPage::openSelectedHistory);
    connect(start_, &QPushButton::clicked, this, [this] {
        if (const std::int64_t id = selectedPatientId()) {
            emit startSessionRequested(static_cast<qint64>(id));
        }
    });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(new_);
    buttons->addWidget(edit_);
    buttons->addWidget(archive_);
    buttons->addStretch(1);
    buttons->addWidget(count_);
    buttons->addStretch(1);
    buttons->addWidget(open_);
    buttons->addWidget(start_);

    auto* listLayout = new QVBoxLayout(listPage_);
    listLayout->addLayout(filters);
    listLayout->addWidget(message_);
    listLayout->addWidget(table_, 1);
    listLayout->addWidget(confirmBar_);
    listLayout->addLayout(buttons);

    // The form and the history.
    form_ = new PatientForm(patients_);
    connect(form_, &PatientForm::saved, this, [this](qint64 id) {
        showList();
        selectPatient(id);
        showMessage(tr("Saved."));
    });
    connect(form_, &PatientForm::cancelled, this, &PatientsPage::showList);
    history_ = new PatientHistoryView(history);
    connect(history_, &PatientHistoryView::backRequested, this, &PatientsPage::showList);
    connect(history_, &PatientHistoryView::editRequested, this, &PatientsPage::editPatient);
    connect(history_, &PatientHistoryView::startSessionRequested, this,
        &PatientsPage::startSessionRequested);
    connect(history_, &PatientHistoryView::reviewSessionRequested, this,
        &PatientsPage::reviewSessionRequested);

    stack_ = new QStackedWidget;
    stack_->addWidget(listPage_);
    stack_->addWidget(form_);
    stack_->addWidget(history_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(stack_);

    setTabOrder(search_, side_);
    setTabOrder(side_, category_);
    setTabOrder(category_, archived_);
    setTabOrder(archived_, table_);
    setTabOrder(table_, new_);
    setTabOrder(new_, edit_);
    setTabOrder(edit_, archive_);
    setTabOrder(archive_, open_);
    setTabOrder(open_, start_);
    updateButtons();
}

void PatientsPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (stack_->currentWidget() == listPage_) {
        refresh();
    }
}

void PatientsPage::refresh()
{
    searchDelay_->stop();
    const std::int64_t selected = selectedPatientId();
    clinical::PatientQuery query;
    query.text = search_->text().trimmed().toStdString();
    query.includeArchived = archived_->isChecked();
    std::vector<clinical::PatientRecord> found;
    try {
        found = patients_.search(query);
        message_->hide();
    } catch (const ServiceError& error) {
        showMessage(QString::fromStdString(error.what()));
    }
    const std::string side = side_->currentData().toString().toStdString();
    const std::string category = category_->currentData().toString().toStdString();
    found.erase(std::remove_if(found.begin(), found.end(),
                    [&](const clinical::PatientRecord& p) {
                        return (!side.empty() && p.affectedSide != side) ||
                            (!category.empty() && p.diagnosisCategory != category);
                    }),
        found.end());
    const int shown = static_cast<int>(found.size());
    model_->setPatients(std::move(found));
    count_->setText(tr("%n patient(s)", nullptr, shown));
    table_->resizeColumnsToContents();
    if (selected != 0) {
        selectPatient(static_cast<qint64>(selected));
    }
    updateButtons();
}

std::int64_t PatientsPage::selectedPatientId() const
{
    const QModelIndex current = table_->selectionModel()->currentIndex();
    const clinical::PatientRecord* p =
        current.isValid() ? model_->patientAt(current.row()) : nullptr;
    return p == nullptr ? 0 : p->id;
}

QString PatientsPage::message() const
{
    return message_->isHidden() ? QString() : message_->text();
}

void PatientsPage::selectPatient(qint64 patientId)
{
    const int row = model_->rowOf(patientId);
    if (row < 0) {
        table_->selectionModel()->clearCurrentIndex();
        table_->clearSelection();
    } else {
        table_->selectionModel()->setCurrentIndex(
            model_->index(row, 0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        table_->scrollTo(model_->index(row, 0));
    }
    updateButtons();
}

void PatientsPage::updateButtons()
{
    const std::int64_t id = selectedPatientId();
    const int row = model_->rowOf(id);
    const clinical::PatientRecord* p = model_->patientAt(row);
    const bool mayEdit = patients_.mayEdit();
    new_->setEnabled(mayEdit);
    edit_->setEnabled(mayEdit && p != nullptr);
    archive_->setEnabled(mayEdit && p != nullptr && !p->archived);
    start_->setEnabled(mayEdit && p != nullptr && !p->archived);
    open_->setEnabled(p != nullptr);
}

void PatientsPage::showMessage(const QString& text)
{
    message_->setText(text);
    message_->setVisible(!text.isEmpty());
}

void PatientsPage::showList()
{
    stack_->setCurrentWidget(listPage_);
    refresh();
    table_->setFocus();
}

void PatientsPage::newPatient()
{
    confirmBar_->hide();
    form_->startNew();
    stack_->setCurrentWidget(form_);
}

void PatientsPage::editSelected()
{
    if (const std::int64_t id = selectedPatientId()) {
        editPatient(static_cast<qint64>(id));
    }
}

void PatientsPage::editPatient(qint64 patientId)
{
    confirmBar_->hide();
    try {
        form_->startEdit(patients_.patient(patientId));
        stack_->setCurrentWidget(form_);
    } catch (const ServiceError& error) {
        showList();
        showMessage(QString::fromStdString(error.what()));
    }
}

void PatientsPage::archiveSelected()
{
    const clinical::PatientRecord* p = model_->patientAt(model_->rowOf(selectedPatientId()));
    if (p == nullptr) {
        return;
    }
    archiveId_ = p->id;
    confirmText_->setText(
        tr("Archive patient %1? The record and its sessions are kept; the list hides it unless "
           "archived patients are shown.")
            .arg(QString::fromStdString(p->mrn)));
    confirmBar_->show();
}

void PatientsPage::confirmArchive()
{
    confirmBar_->hide();
    if (archiveId_ == 0) {
        return;
    }
    try {
        patients_.archive(archiveId_);
        showMessage(tr("Archived."));
    } catch (const ServiceError& error) {
        showMessage(QString::fromStdString(error.what()));
    }
    archiveId_ = 0;
    refresh();
}

void PatientsPage::openSelectedHistory()
{
    if (const std::int64_t id = selectedPatientId()) {
        openHistory(static_cast<qint64>(id));
    }
}

void PatientsPage::openHistory(qint64 patientId)
{
    confirmBar_->hide();
    try {
        history_->showPatient(patients_.patient(patientId), patients_.mayEdit());
        stack_->setCurrentWidget(history_);
    } catch (const ServiceError& error) {
        showMessage(QString::fromStdString(error.what()));
    }
}

} // namespace genu::ui
