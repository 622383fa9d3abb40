#include "ui/shell/settings_page.hpp"

#include "ui/shell/language.hpp"
#include "ui/shell/page_header.hpp"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace genu::ui {

namespace {

QWidget* fileRow(QLineEdit* edit, QPushButton* browse, QWidget* parent)
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit, 1);
    layout->addWidget(browse);
    return row;
}

QLabel* errorLabel(QWidget* parent)
{
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->hide();
    return label;
}

} // namespace

SettingsPage::SettingsPage(QSettings& settings, const QString& database, QWidget* parent)
    : QWidget(parent), settings_(settings)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);
    addPageHeader(layout, tr("Settings"),
        tr("The robot this workstation drives and the defaults of its sessions. Changes to the "
           "robot and the "
           "language take effect at the next start of Genu."),
        this);

    auto* columns = new QHBoxLayout();
    columns->setSpacing(20);
    auto* robot = new QGroupBox(tr("Robot"), this);
    auto* robotForm = new QFormLayout(robot);
    twin_ = new QRadioButton(tr("&Digital twin (training, rehearsal, development)"), robot);
    daq_ = new QRadioButton(tr("&Robot through the DAQ cards"), robot);
    daqConfiguration_ = new QLineEdit(robot);
    daqConfiguration_->setObjectName(QStringLiteral("daqConfiguration"));
    daqConfiguration_->setToolTip(tr("hardware configuration file (JSON)"));
    daqBrowse_ = new QPushButton(tr("&Browse..."), robot);
    daqError_ = errorLabel(robot);
    description_ = new QLineEdit(robot);
    description_->setObjectName(QStringLiteral("robotDescription"));
    description_->setToolTip(tr("built-in: UPV 3UPS+RPU, CF1 geometry"));
    auto* descriptionBrowse = new QPushButton(tr("Bro&wse..."), robot);
    descriptionError_ = errorLabel(robot);
    robotForm->addRow(tr("Backend:"), twin_);
    robotForm->addRow(QString(), daq_);
    robotForm->addRow(tr("DAQ &configuration:"), fileRow(daqConfiguration_, daqBrowse_, robot));
    robotForm->addRow(QString(), daqError_);
    robotForm->addRow(tr("Robot d&escription:"), fileRow(description_, descriptionBrowse, robot));
    robotForm->addRow(QString(),
        new QuietLabel(
            tr("Empty: the built-in description of the UPV 3UPS+RPU robot (CF1 geometry)."),
            robot));
    robotForm->addRow(QString(), descriptionError_);
    rate_ = new QDoubleSpinBox(robot);
    rate_->setRange(Preferences::kMinRateHz, Preferences::kMaxRateHz);
    rate_->setDecimals(0);
    rate_->setSingleStep(50.0);
    rate_->setSuffix(tr(" Hz"));
    robotForm->addRow(tr("Control &rate:"), rate_);
    columns->addWidget(robot, 3);

    auto* workstation = new QGroupBox(tr("Workstation"), this);
    auto* workstationForm = new QFormLayout(workstation);
    language_ = new QComboBox(workstation);
    for (const QString& code : availableLanguages()) {
        language_->addItem(languageTitle(code), code);
    }
    theme_ = new QComboBox(workstation);
    theme_->addItem(tr("Light"), themeName(Theme::Light));
    theme_->addItem(tr("Dark"), themeName(Theme::Dark));
    lock_ = new QSpinBox(workstation);
    lock_->setRange(0, Preferences::kMaxLockMinutes);
    lock_->setSuffix(tr(" min"));
    lock_->setSpecialValueText(tr("never"));
    auto* databaseLabel = new QLabel(QDir::toNativeSeparators(database), workstation);
    databaseLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    databaseLabel->setWordWrap(true);
    workstationForm->addRow(tr("&Language:"), language_);
    workstationForm->addRow(tr("&Theme:"), theme_);
    workstationForm->addRow(tr("Lock after &inactivity:"), lock_);
    workstationForm->addRow(tr("Clinic database:"), databaseLabel);
    columns->addWidget(workstation, 2);
    layout->addLayout(columns);

    auto* buttons = new QHBoxLayout();
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("settingsMessage"));
    message_->setWordWrap(true);
    message_->hide();
    save_ = new QPushButton(tr("&Save settings"), this);
    save_->setProperty("role", QStringLiteral("primary"));
    auto* revert = new QPushButton(tr("Re&vert"), this);
    buttons->addWidget(message_, 1);
    buttons->addStretch();
    buttons->addWidget(revert);
    buttons->addWidget(save_);
    layout->addLayout(buttons);
    layout->addStretch(1);

    connect(twin_, &QRadioButton::toggled, this, &SettingsPage::updateEnabled);
    connect(save_, &QPushButton::clicked, this, &SettingsPage::save);
    connect(revert, &QPushButton::clicked, this, &SettingsPage::reload);
    connect(daqBrowse_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(
            this, tr("DAQ configuration"), daqConfiguration_->text(), tr("JSON files (*.json)"));
        if (!file.isEmpty()) {
            daqConfiguration_->setText(file);
        }
    });
    connect(descriptionBrowse, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(
            this, tr("Robot description"), description_->text(), tr("JSON files (*.json)"));
        if (!file.isEmpty()) {
            description_->setText(file);
        }
    });
    reload();
}

QString SettingsPage::message() const
{
    return message_->isHidden() ? QString() : message_->text();
}

void SettingsPage::reload()
{
    const Preferences p = Preferences::load(settings_);
    (p.backend == RobotBackend::Daq ? daq_ : twin_)->setChecked(true);
    daqConfiguration_->setText(p.daqConfiguration);
    description_->setText(p.robotDescription);
    rate_->setValue(p.controlRateHz);
    language_->setCurrentIndex(std::max(0, language_->findData(p.language)));
    theme_->setCurrentIndex(std::max(0, theme_->findData(themeName(p.theme))));
    lock_->setValue(p.lockMinutes);
    daqError_->hide();
    descriptionError_->hide();
    message_->hide();
    updateEnabled();
}

void SettingsPage::updateEnabled()
{
    daqConfiguration_->setEnabled(daq_->isChecked());
    daqBrowse_->setEnabled(daq_->isChecked());
}

Preferences SettingsPage::formValues() const
{
    Preferences p;
    p.backend = daq_->isChecked() ? RobotBackend::Daq : RobotBackend::Twin;
    p.daqConfiguration = daqConfiguration_->text().trimmed();
    p.robotDescription = description_->text().trimmed();
    p.controlRateHz = rate_->value();
    p.language = language_->currentData().toString();
    p.theme = themeFromName(theme_->currentData().toString()).value_or(Theme::Light);
    p.lockMinutes = lock_->value();
    return p;
}

bool SettingsPage::save()
{
    const Preferences p = formValues();
    daqError_->hide();
    descriptionError_->hide();
    bool valid = true;
    if (p.backend == RobotBackend::Daq && !QFileInfo(p.daqConfiguration).isFile()) {
        showMessage(daqError_, MessageKind::Error,
            p.daqConfiguration.isEmpty()
                ? tr("The DAQ backend needs its configuration file.")
                : tr("There is no file %1.").arg(QDir::toNativeSeparators(p.daqConfiguration)));
        valid = false;
    }
    if (!p.robotDescription.isEmpty() && !QFileInfo(p.robotDescription).isFile()) {
        showMessage(descriptionError_, MessageKind::Error,
            tr("There is no file %1.").arg(QDir::toNativeSeparators(p.robotDescription)));
        valid = false;
    }
    if (!valid) {
        showMessage(message_, MessageKind::Error, tr("Not saved: correct the marked fields."));
        return false;
    }
    const Preferences before = Preferences::load(settings_);
    p.save(settings_);
    const bool restart = before.backend != p.backend ||
        before.daqConfiguration != p.daqConfiguration ||
        before.robotDescription != p.robotDescription || before.language != p.language;
    showMessage(message_, MessageKind::Information,
        restart
            ? tr("Saved. The robot and language settings take effect at the next start of Genu.")
            : tr("Saved."));
    emit preferencesChanged(p);
    return true;
}

} // namespace genu::ui
