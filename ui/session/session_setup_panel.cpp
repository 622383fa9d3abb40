#include "ui/session/session_setup_panel.hpp"

#include "ui/services/patient_service.hpp"
#include "ui/services/service_error.hpp"
#include "ui/session/alarm_banner.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace genu::ui {

namespace {

QString patientLine(const clinical::PatientRecord& patient)
{
    if (patient.familyName.empty() && patient.givenName.empty()) {
        return QString::fromStdString(patient.mrn);
    }
    return SessionSetupPanel::tr("%1 - %2, %3")
        .arg(QString::fromStdString(patient.mrn), QString::fromStdString(patient.familyName),
            QString::fromStdString(patient.givenName));
}

QString protocolLine(const clinical::ProtocolVersion& protocol)
{
    return SessionSetupPanel::tr("%1 (v%2, %3, %4)")
        .arg(QString::fromStdString(protocol.name))
        .arg(protocol.version)
        .arg(QString::fromStdString(protocol.exercise), QString::fromStdString(protocol.mode));
}

} // namespace

SessionSetupPanel::SessionSetupPanel(
    LiveSession& live, PatientService& patients, ProtocolService& protocols, QWidget* parent)
    : QWidget(parent), live_(live), patients_(patients), protocols_(protocols)
{
    QWidget* view = this;

    auto* patientBox = new QGroupBox(tr("Patient"), view);
    patientSearch_ = new QLineEdit(patientBox);
    patientSearch_->setPlaceholderText(tr("Search by record number or name"));
    patientSearch_->setClearButtonEnabled(true);
    patientList_ = new QListWidget(patientBox);
    patientList_->setAccessibleName(tr("Patients"));
    auto* searchLabel = new QLabel(tr("&Search:"), patientBox);
    searchLabel->setBuddy(patientSearch_);
    auto* patientLayout = new QVBoxLayout(patientBox);
    patientLayout->addWidget(searchLabel);
    patientLayout->addWidget(patientSearch_);
    patientLayout->addWidget(patientList_, 1);
    connect(patientSearch_, &QLineEdit::textChanged, this, &SessionSetupPanel::searchPatients);
    connect(patientList_, &QListWidget::currentRowChanged, this, &SessionSetupPanel::patientChosen);

    auto* exerciseBox = new QGroupBox(tr("Exercise"), view);
    protocolBox_ = new QComboBox(exerciseBox);
    sideBox_ = new QComboBox(exerciseBox);
    sideBox_->addItem(tr("left"), QStringLiteral("left"));
    sideBox_->addItem(tr("right"), QStringLiteral("right"));
    estimatorBox_ = new QComboBox(exerciseBox);
    estimatorBox_->addItem(tr("automatic"), QStringLiteral("auto"));
    estimatorBox_->addItem(tr("window least squares (WLS)"), QStringLiteral("wls"));
    estimatorBox_->addItem(tr("recursive least squares (RLS)"), QStringLiteral("rls"));
    estimatorReason_ = new QLabel(exerciseBox);
    estimatorReason_->setWordWrap(true);
    checkLabel_ = new QLabel(exerciseBox);
    checkLabel_->setWordWrap(true);
    rehearsal_ = new QCheckBox(
        tr("&Rehearse on the digital twin first (no patient on the robot)"), exerciseBox);
    rehearsalMass_ = new QDoubleSpinBox(exerciseBox);
    rehearsalMass_->setRange(0.0, 40.0);
    rehearsalMass_->setDecimals(1);
    rehearsalMass_->setSuffix(tr(" kg"));
    rehearsalMass_->setEnabled(false);
    massSource_ = new QLabel(exerciseBox);
    massSource_->setWordWrap(true);
    auto* form = new QFormLayout(exerciseBox);
    form->addRow(tr("&Protocol:"), protocolBox_);
    form->addRow(QString(), checkLabel_);
    form->addRow(tr("Si&de:"), sideBox_);
    form->addRow(tr("&Estimator:"), estimatorBox_);
    form->addRow(QString(), estimatorReason_);
    form->addRow(rehearsal_);
    form->addRow(tr("Leg &mass on the twin:"), rehearsalMass_);
    form->addRow(QString(), massSource_);
    connect(protocolBox_, &QComboBox::currentIndexChanged, this, &SessionSetupPanel::checkProtocol);
    connect(
        sideBox_, &QComboBox::currentIndexChanged, this, &SessionSetupPanel::invalidatePreflight);
    connect(
        estimatorBox_, &QComboBox::currentIndexChanged, this, &SessionSetupPanel::checkProtocol);
    connect(rehearsal_, &QCheckBox::toggled, this, [this](bool on) {
        rehearsalMass_->setEnabled(on);
        invalidatePreflight();
    });
    connect(rehearsalMass_, &QDoubleSpinBox::valueChanged, this,
        &SessionSetupPanel::invalidatePreflight);

    auto* preflightBox = new QGroupBox(tr("Pre-flight check"), view);
    preflightButton_ = new QPushButton(tr("Run pre-&flight check"), preflightBox);
    preflightList_ = new QTreeWidget(preflightBox);
    preflightList_->setColumnCount(3);
    preflightList_->setHeaderLabels({tr("Result"), tr("Check"), tr("Detail")});
    preflightList_->setRootIsDecorated(false);
    preflightList_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    preflightList_->header()->setStretchLastSection(true);
    startButton_ = new QPushButton(tr("S&tart session"), preflightBox);
    startButton_->setEnabled(false);
    startButton_->setDefault(true);
    auto* preflightLayout = new QVBoxLayout(preflightBox);
    preflightLayout->addWidget(preflightButton_);
    preflightLayout->addWidget(preflightList_, 1);
    preflightLayout->addWidget(startButton_);
    connect(preflightButton_, &QPushButton::clicked, this, &SessionSetupPanel::runPreflight);
    connect(startButton_, &QPushButton::clicked, this, &SessionSetupPanel::startRequested);

    auto* layout = new QHBoxLayout(view);
    layout->addWidget(patientBox, 2);
    auto* right = new QVBoxLayout;
    right->addWidget(exerciseBox);
    right->addWidget(preflightBox, 1);
    layout->addLayout(right, 3);

    setTabOrder(patientSearch_, patientList_);
    setTabOrder(patientList_, protocolBox_);
    setTabOrder(protocolBox_, sideBox_);
    setTabOrder(sideBox_, estimatorBox_);
    setTabOrder(estimatorBox_, rehearsal_);
    setTabOrder(rehearsal_, rehearsalMass_);
    setTabOrder(rehearsalMass_, preflightButton_);
    setTabOrder(preflightButton_, preflightList_);
    setTabOrder(preflightList_, startButton_);
}

void SessionSetupPanel::searchPatients()
{
    const std::optional<std::int64_t> selected = selectedPatientId();
    clinical::PatientQuery query;
    query.text = patientSearch_->text().trimmed().toStdString();
    std::vector<clinical::PatientRecord> found;
    try {
        found = patients_.search(query);
    } catch (const ServiceError& error) {
        emit message(QString::fromUtf8(error.what()));
        return;
    }
    {
        const QSignalBlocker blocker(patientList_);
        patientList_->clear();
        for (const clinical::PatientRecord& patient : found) {
            auto* item = new QListWidgetItem(patientLine(patient), patientList_);
            item->setData(Qt::UserRole, QVariant::fromValue<qint64>(patient.id));
            if (selected && *selected == patient.id) {
                patientList_->setCurrentItem(item);
            }
        }
    }
    if (selectedPatientId() != selected) {
        patientChosen();
    }
}

void SessionSetupPanel::patientChosen()
{
    if (const auto id = selectedPatientId()) {
        try {
            const clinical::PatientRecord patient = patients_.patient(*id);
            const int side = sideBox_->findData(QString::fromStdString(patient.affectedSide));
            if (side >= 0) {
                sideBox_->setCurrentIndex(side);
            }
        } catch (const ServiceError& error) {
            emit message(QString::fromUtf8(error.what()));
        }
    }
    checkProtocol();
}

void SessionSetupPanel::refreshProtocols()
{
    const std::optional<std::int64_t> selected = selectedProtocolId();
    std::vector<clinical::ProtocolVersion> protocols;
    try {
        protocols = protocols_.list();
    } catch (const ServiceError& error) {
        emit message(QString::fromUtf8(error.what()));
        return;
    }
    {
        const QSignalBlocker blocker(protocolBox_);
        protocolBox_->clear();
        for (const clinical::ProtocolVersion& protocol : protocols) {
            protocolBox_->addItem(protocolLine(protocol), QVariant::fromValue<qint64>(protocol.id));
            if (selected && *selected == protocol.id) {
                protocolBox_->setCurrentIndex(protocolBox_->count() - 1);
            }
        }
    }
    if (selectedProtocolId() != selected) {
        checkProtocol();
    }
}

std::optional<std::int64_t> SessionSetupPanel::selectedPatientId() const
{
    const QListWidgetItem* item = patientList_->currentItem();
    if (item == nullptr) {
        return std::nullopt;
    }
    return item->data(Qt::UserRole).value<qint64>();
}

std::optional<std::int64_t> SessionSetupPanel::selectedProtocolId() const
{
    if (protocolBox_->currentIndex() < 0) {
        return std::nullopt;
    }
    return protocolBox_->currentData().value<qint64>();
}

void SessionSetupPanel::checkProtocol()
{
    invalidatePreflight();
    check_.reset();
    checkLabel_->clear();
    estimatorReason_->clear();
    massSource_->clear();
    const std::optional<std::int64_t> protocolId = selectedProtocolId();
    if (!protocolId) {
        return;
    }
    try {
        const clinical::ProtocolVersion version = protocols_.version(*protocolId);
        check_ = protocols_.check(version, selectedPatientId());
    } catch (const ServiceError& error) {
        checkLabel_->setText(QString::fromUtf8(error.what()));
        return;
    }
    if (check_->ok) {
        checkLabel_->setText(tr("Fits the robot for this patient: %1 repetitions, %2 s.")
                                 .arg(check_->repetitions)
                                 .arg(check_->durationS, 0, 'f', 0));
    } else {
        QStringList reasons;
        for (const std::string& reason : check_->reasons) {
            reasons << QString::fromStdString(reason).toHtmlEscaped();
        }
        checkLabel_->setText(
            tr("<b>Cannot run:</b> %1").arg(reasons.join(QStringLiteral("<br/>"))));
    }
    const QString automatic = tr("%1 - %2").arg(QString::fromStdString(check_->estimator).toUpper(),
        QString::fromStdString(check_->estimatorReason));
    if (estimatorBox_->currentData().toString() == QStringLiteral("auto")) {
        estimatorReason_->setText(tr("Automatic choice: %1").arg(automatic));
    } else {
        estimatorReason_->setText(
            tr("Chosen by the therapist (the automatic choice would be %1)").arg(automatic));
    }
    {
        const QSignalBlocker blocker(rehearsalMass_);
        rehearsalMass_->setValue(check_->legMassKg);
    }
    massSource_->setText(tr("Leg mass %1 kg: %2")
                             .arg(check_->legMassKg, 0, 'f', 1)
                             .arg(QString::fromStdString(check_->legMassSource)));
}

LiveSetup SessionSetupPanel::setup() const
{
    LiveSetup setup;
    setup.patientId = selectedPatientId().value_or(0);
    setup.protocolVersionId = selectedProtocolId().value_or(0);
    setup.side = sideBox_->currentData().toString().toStdString();
    setup.estimator = estimatorBox_->currentData().toString().toStdString();
    setup.rehearsal = rehearsal_->isChecked();
    if (setup.rehearsal) {
        setup.rehearsalLegMassKg = rehearsalMass_->value();
    }
    setup.rateHz = rateHz_;
    setup.clock = clock_;
    return setup;
}

void SessionSetupPanel::invalidatePreflight()
{
    preflightPassed_ = false;
    preflightList_->clear();
    startButton_->setEnabled(false);
    preflightButton_->setEnabled(
        selectedPatientId().has_value() && selectedProtocolId().has_value());
}

void SessionSetupPanel::runPreflight()
{
    invalidatePreflight();
    emit message({});
    std::vector<PreflightCheck> checks;
    try {
        checks = live_.preflight(setup());
    } catch (const ServiceError& error) {
        emit message(QString::fromUtf8(error.what()));
        return;
    }
    bool passed = !checks.empty();
    const int iconSize = fontMetrics().height();
    for (const PreflightCheck& check : checks) {
        auto* item = new QTreeWidgetItem(preflightList_);
        item->setText(0, check.passed ? tr("pass") : tr("FAIL"));
        item->setIcon(
            0, alarmIcon(check.passed ? AlarmPriority::None : AlarmPriority::High, iconSize));
        item->setText(1, QString::fromStdString(check.name));
        item->setText(2, QString::fromStdString(check.detail));
        item->setToolTip(2, QString::fromStdString(check.detail));
        passed = passed && check.passed;
    }
    if (check_ && !check_->ok) {
        passed = false;
    }
    preflightPassed_ = passed;
    startButton_->setEnabled(passed);
    if (passed) {
        startButton_->setFocus();
    }
}

void SessionSetupPanel::refresh()
{
    searchPatients();
    refreshProtocols();
}

void SessionSetupPanel::selectPatient(qint64 patientId)
{
    patientSearch_->clear();
    refresh();
    for (int row = 0; row < patientList_->count(); ++row) {
        if (patientList_->item(row)->data(Qt::UserRole).value<qint64>() == patientId) {
            patientList_->setCurrentRow(row);
            break;
        }
    }
}

} // namespace genu::ui
