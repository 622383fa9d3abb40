#include "ui/protocols/protocol_editor.hpp"

#include "core/json/json_writer.hpp"
#include "core/trajectory/protocols.hpp"
#include "ui/protocols/protocol_preview.hpp"
#include "ui/services/patient_service.hpp"
#include "ui/services/service_error.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>
#include <map>
#include <numbers>

namespace genu::ui {

namespace {

QLabel* boldLabel(const QString& text = {})
{
    auto* label = new QLabel(text);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    label->setWordWrap(true);
    return label;
}

// The value as the box shows it when it holds SI value si.
double shown(const ParameterField& field, double si)
{
    const double factor = std::pow(10.0, field.integer ? 0 : field.decimals);
    return std::round(si * field.scale * factor) / factor;
}

QString modeText(const std::string& mode)
{
    return mode == "active" ? ProtocolEditor::tr("active") : ProtocolEditor::tr("passive");
}

} // namespace

ProtocolEditor::ProtocolEditor(
    ProtocolService& protocols, PatientService& patients, QWidget* parent)
    : QWidget(parent), protocols_(protocols), patients_(patients)
{
    setObjectName(QStringLiteral("protocolEditor"));
    title_ = new QLabel;
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.3);
    title_->setFont(titleFont);
    origin_ = new QLabel;
    origin_->setWordWrap(true);

    name_ = new QLineEdit;
    name_->setObjectName(QStringLiteral("nameEdit"));
    nameError_ = boldLabel();
    nameError_->setObjectName(QStringLiteral("error_name"));
    nameError_->hide();
    mode_ = new QComboBox;
    mode_->setObjectName(QStringLiteral("modeCombo"));
    mode_->addItem(tr("Passive (the robot moves the leg)"), QStringLiteral("passive"));
    mode_->addItem(tr("Active (the patient moves, the robot follows)"), QStringLiteral("active"));
    estimator_ = new QComboBox;
    estimator_->setObjectName(QStringLiteral("estimatorCombo"));
    estimator_->addItem(tr("Automatic by mode"), QStringLiteral("auto"));
    estimator_->addItem(tr("Window least squares (WLS)"), QStringLiteral("wls"));
    estimator_->addItem(tr("Recursive least squares (RLS)"), QStringLiteral("rls"));
    estimatorReason_ = new QLabel;
    estimatorReason_->setObjectName(QStringLiteral("estimatorReason"));
    estimatorReason_->setWordWrap(true);
    connect(mode_, &QComboBox::currentIndexChanged, this, &ProtocolEditor::changed);
    connect(estimator_, &QComboBox::currentIndexChanged, this, &ProtocolEditor::changed);
    connect(name_, &QLineEdit::textEdited, nameError_, &QWidget::hide);

    auto* general = new QGroupBox(tr("Protocol"));
    auto* generalForm = new QFormLayout(general);
    auto* nameBox = new QWidget;
    auto* nameLayout = new QVBoxLayout(nameBox);
    nameLayout->setContentsMargins(0, 0, 0, 0);
    nameLayout->addWidget(name_);
    nameLayout->addWidget(nameError_);
    auto* nameLabel = new QLabel(tr("&Name:"));
    nameLabel->setBuddy(name_);
    generalForm->addRow(nameLabel, nameBox);
    auto* modeLabel = new QLabel(tr("&Mode:"));
    modeLabel->setBuddy(mode_);
    generalForm->addRow(modeLabel, mode_);
    auto* estimatorLabel = new QLabel(tr("&Estimator:"));
    estimatorLabel->setBuddy(estimator_);
    generalForm->addRow(estimatorLabel, estimator_);
    generalForm->addRow(QString(), estimatorReason_);

    highSpeed_ =
        new QCheckBox(tr("I &confirm the speed above the clinical default for this protocol"));
    highSpeed_->setObjectName(QStringLiteral("highSpeedCheck"));
    speedNote_ = new QLabel;
    speedNote_->setObjectName(QStringLiteral("speedNote"));
    speedNote_->setWordWrap(true);
    connect(highSpeed_, &QCheckBox::toggled, this, &ProtocolEditor::changed);

    fieldsHost_ = new QWidget;
    fieldsLayout_ = new QVBoxLayout(fieldsHost_);
    fieldsLayout_->setContentsMargins(0, 0, 0, 0);

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->addWidget(general);
    leftLayout->addWidget(fieldsHost_);
    leftLayout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(left);

    // Validation and preview.
    patient_ = new QComboBox;
    patient_->setObjectName(QStringLiteral("patientCombo"));
    connect(patient_, &QComboBox::currentIndexChanged, this, &ProtocolEditor::changed);
    validate_ = new QPushButton(tr("&Validate"));
    validate_->setObjectName(QStringLiteral("validateButton"));
    connect(validate_, &QPushButton::clicked, this, &ProtocolEditor::validate);
    status_ = boldLabel();
    status_->setObjectName(QStringLiteral("validationStatus"));
    details_ = new QLabel;
    details_->setObjectName(QStringLiteral("validationDetails"));
    details_->setWordWrap(true);
    reasons_ = new QListWidget;
    reasons_->setObjectName(QStringLiteral("reasonsList"));
    reasons_->setWordWrap(true);
    reasons_->setMaximumHeight(reasons_->fontMetrics().height() * 6);
    preview_ = new ProtocolPreview;

    auto* right = new QGroupBox(tr("Validation against the robot and the patient"));
    auto* rightLayout = new QVBoxLayout(right);
    auto* chooser = new QHBoxLayout;
    auto* patientLabel = new QLabel(tr("&Patient:"));
    patientLabel->setBuddy(patient_);
    chooser->addWidget(patientLabel);
    chooser->addWidget(patient_, 1);
    chooser->addWidget(validate_);
    rightLayout->addLayout(chooser);
    rightLayout->addWidget(status_);
    rightLayout->addWidget(details_);
    rightLayout->addWidget(reasons_);
    rightLayout->addWidget(preview_, 1);

    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(scroll);
    split->addWidget(right);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);

    message_ = boldLabel();
    message_->setObjectName(QStringLiteral("editorMessage"));
    message_->hide();
    save_ = new QPushButton(tr("&Save version"));
    save_->setObjectName(QStringLiteral("saveButton"));
    auto* cancel = new QPushButton(tr("Cance&l"));
    cancel->setObjectName(QStringLiteral("cancelButton"));
    connect(save_, &QPushButton::clicked, this, &ProtocolEditor::save);
    connect(cancel, &QPushButton::clicked, this, &ProtocolEditor::cancelled);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(message_, 1);
    buttons->addStretch(1);
    buttons->addWidget(save_);
    buttons->addWidget(cancel);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(origin_);
    layout->addWidget(split, 1);
    layout->addLayout(buttons);
}

void ProtocolEditor::startFrom(const clinical::ProtocolVersion& source)
{
    source_ = source;
    std::optional<json::Value> parameters = json::tryParse(source.parameters);
    parameters_ = parameters && parameters->isObject() ? std::move(*parameters)
                                                       : json::Value(json::Value::Object{});
    check_.reset();
    const QString name = QString::fromStdString(source.name);
    if (source.origin == clinical::ProtocolOrigin::Template) {
        title_->setText(tr("New protocol from the template \u201C%1\u201D").arg(name));
        origin_->setText(tr("%1. Templates ship with Genu and are not changed: your protocol is "
                            "saved as a copy under "
                            "its own name, as version 1.")
                             .arg(ProtocolParameters::exerciseLabel(source.exercise)));
        name_->setText(tr("%1 (clinic)").arg(name));
    } else {
        title_->setText(tr("New version of \u201C%1\u201D").arg(name));
        origin_->setText(tr("%1. Saving adds version %2; sessions keep the version they ran.")
                             .arg(ProtocolParameters::exerciseLabel(source.exercise))
                             .arg(source.version + 1));
        name_->setText(name);
    }
    nameError_->hide();
    {
        const QSignalBlocker blockMode(mode_);
        const QSignalBlocker blockEstimator(estimator_);
        const QSignalBlocker blockSpeed(highSpeed_);
        mode_->setCurrentIndex(std::max(0, mode_->findData(QString::fromStdString(source.mode))));
        estimator_->setCurrentIndex(
            std::max(0, estimator_->findData(QString::fromStdString(source.estimator))));
        const json::Value* confirmed = parameters_.find("high_speed_confirmed");
        highSpeed_->setChecked(
            confirmed != nullptr && confirmed->isBoolean() && confirmed->asBoolean());
    }
    rebuildFields();
    reloadPatients();
    status_->setText(tr("Not validated yet."));
    details_->clear();
    reasons_->clear();
    preview_->clear();
    showMessage({});
    save_->setEnabled(protocols_.mayEdit());
    if (!protocols_.mayEdit()) {
        showMessage(tr("Your role may view and validate protocols but not save them."));
    }
    updateSpeedConfirmation();
    updateEstimatorText();
    name_->setFocus();
}

void ProtocolEditor::rebuildFields()
{
    boxes_.clear();
    // The speed confirmation lives on across protocols: out of the old speed group before it goes.
    highSpeed_->setParent(this);
    speedNote_->setParent(this);
    while (QLayoutItem* item = fieldsLayout_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    std::map<ParameterGroup, QFormLayout*> forms;
    std::map<ParameterGroup, QGroupBox*> groups;
    for (const ParameterGroup g : {ParameterGroup::Motion, ParameterGroup::Speed,
             ParameterGroup::Repetitions, ParameterGroup::Other, ParameterGroup::Estimator}) {
        auto* group = new QGroupBox(ProtocolParameters::groupTitle(g));
        if (g == ParameterGroup::Estimator) {
            // The expert panel: closed unless opened, so that a gain is never changed by accident.
            expert_ = group;
            group->setObjectName(QStringLiteral("expertPanel"));
            group->setTitle(tr("E&xpert: estimator parameters"));
            group->setCheckable(true);
            group->setChecked(false);
            auto* inner = new QWidget;
            auto* outer = new QVBoxLayout(group);
            outer->addWidget(inner);
            forms[g] = new QFormLayout(inner);
            inner->hide();
            connect(group, &QGroupBox::toggled, inner, &QWidget::setVisible);
        } else {
            forms[g] = new QFormLayout(group);
        }
        groups[g] = group;
        fieldsLayout_->addWidget(group);
    }
    for (const ParameterField& f : ProtocolParameters::numericFields(parameters_)) {
        auto* box = new QDoubleSpinBox;
        box->setObjectName(QStringLiteral("param_") + f.path.join(QLatin1Char('/')));
        box->setDecimals(f.integer ? 0 : f.decimals);
        box->setRange(f.minimum, f.maximum);
        box->setSuffix(f.unit.isEmpty() ? QString() : QLatin1Char(' ') + f.unit);
        box->setAccelerated(true);
        box->setKeyboardTracking(false);
        box->setValue(shown(f, ProtocolParameters::valueAt(parameters_, f.path).value_or(0.0)));
        box->setToolTip(
            tr("%1 to %2 %3")
                .arg(QLocale().toString(f.minimum), QLocale().toString(f.maximum), f.unit));
        connect(box, &QDoubleSpinBox::valueChanged, this, &ProtocolEditor::changed);
        auto* label = new QLabel(f.label + QLatin1Char(':'));
        label->setBuddy(box);
        forms[f.group]->addRow(label, box);
        boxes_.emplace_back(f, box);
    }
    forms[ParameterGroup::Speed]->addRow(highSpeed_);
    forms[ParameterGroup::Speed]->addRow(speedNote_);
    for (auto& [g, group] : groups) {
        if (forms[g]->rowCount() == 0) {
            group->hide();
        }
    }
}

QDoubleSpinBox* ProtocolEditor::parameterBox(const QString& path) const
{
    for (const auto& [f, box] : boxes_) {
        if (f.path.join(QLatin1Char('/')) == path) {
            return box;
        }
    }
    return nullptr;
}

clinical::ProtocolVersion ProtocolEditor::protocol() const
{
    clinical::ProtocolVersion p = source_;
    p.id = 0;
    p.version = 0;
    p.createdAt.clear();
    p.origin = clinical::ProtocolOrigin::Clinic;
    p.name = name_->text().trimmed().toStdString();
    p.mode = mode_->currentData().toString().toStdString();
    p.estimator = estimator_->currentData().toString().toStdString();
    json::Value parameters = parameters_;
    for (const auto& [f, box] : boxes_) {
        const double original = ProtocolParameters::valueAt(parameters_, f.path).value_or(0.0);
        // An untouched box keeps the exact stored number: no new digits from the unit conversion.
        if (std::abs(box->value() - shown(f, original)) < 0.5 * std::pow(10.0, -box->decimals())) {
            continue;
        }
        const double si = box->value() / f.scale;
        ProtocolParameters::setValueAt(parameters, f.path,
            json::Value(f.integer ? static_cast<double>(std::llround(si)) : si));
    }
    if (highSpeed_->isChecked() && highSpeed_->isEnabled()) {
        parameters.set("high_speed_confirmed", json::Value(true));
    } else {
        parameters.erase("high_speed_confirmed");
    }
    p.parameters = json::canonicalText(parameters);
    return p;
}

void ProtocolEditor::reloadPatients()
{
    const QVariant current = patient_->currentData();
    const QSignalBlocker block(patient_);
    patient_->clear();
    patient_->addItem(tr("No patient: the robot with the empty platform"), QVariant());
    try {
        for (const clinical::PatientRecord& p : patients_.search({})) {
            const QString name = p.familyName.empty()
                ? QString()
                : QStringLiteral(" \u2013 %1, %2")
                      .arg(QString::fromStdString(p.familyName),
                          QString::fromStdString(p.givenName));
            patient_->addItem(
                QString::fromStdString(p.mrn) + name, QVariant::fromValue<qint64>(p.id));
        }
    } catch (const ServiceError& error) {
        showMessage(QString::fromStdString(error.what()));
    }
    patient_->setCurrentIndex(std::max(0, patient_->findData(current)));
}

std::optional<std::int64_t> ProtocolEditor::chosenPatient() const
{
    const QVariant v = patient_->currentData();
    if (!v.isValid()) {
        return std::nullopt;
    }
    return v.value<qint64>();
}

void ProtocolEditor::changed()
{
    if (check_) {
        check_.reset();
        status_->setText(tr("Changed since the last validation: validate again."));
    }
    updateSpeedConfirmation();
    updateEstimatorText();
}

void ProtocolEditor::updateSpeedConfirmation()
{
    const auto limit = [this](const char* key, double fallback) {
        return ProtocolParameters::valueAt(parameters_, {QLatin1String(key)}).value_or(fallback);
    };
    const double linearLimit =
        limit("max_linear_speed_without_confirmation_m_s", trajectory::kClinicalLinearSpeed);
    const double angularLimit =
        limit("max_angular_speed_without_confirmation_rad_s", trajectory::kClinicalAngularSpeed);
    bool fast = false;
    for (const auto& [f, box] : boxes_) {
        const QString key = f.path.join(QLatin1Char('/'));
        if (key == QLatin1String("linear_speed_m_s")) {
            fast = fast || box->value() > shown(f, linearLimit);
        } else if (key == QLatin1String("angular_speed_rad_s")) {
            fast = fast || box->value() > shown(f, angularLimit);
        }
    }
    const QLocale locale;
    highSpeed_->setEnabled(fast);
    if (fast && !highSpeed_->isChecked()) {
        speedNote_->setText(
            tr("\u26A0 Faster than %1 mm/s or %2 deg/s: tick the confirmation to allow it.")
                .arg(locale.toString(linearLimit * 1000.0, 'f', 1),
                    locale.toString(angularLimit * 180.0 / std::numbers::pi, 'f', 1)));
    } else if (fast) {
        speedNote_->setText(tr("Confirmed: faster than the clinical default."));
    } else {
        speedNote_->setText(
            tr("Within the clinical default (%1 mm/s, %2 deg/s).")
                .arg(locale.toString(linearLimit * 1000.0, 'f', 1),
                    locale.toString(angularLimit * 180.0 / std::numbers::pi, 'f', 1)));
    }
}

void ProtocolEditor::updateEstimatorText()
{
    const bool automatic = estimator_->currentData().toString() == QLatin1String("auto");
    if (check_ && !check_->estimator.empty()) {
        estimatorReason_->setText(tr("Runs %1: %2")
                                      .arg(QString::fromStdString(check_->estimator).toUpper(),
                                          QString::fromStdString(check_->estimatorReason)));
    } else if (automatic) {
        estimatorReason_->setText(
            tr("Automatic for a %1 exercise: WLS (window least squares) for passive, RLS "
               "(recursive least squares) for active. Validate to see the choice and its reason.")
                .arg(modeText(mode_->currentData().toString().toStdString())));
    } else {
        estimatorReason_->setText(tr("Chosen by the clinic."));
    }
}

bool ProtocolEditor::validate()
{
    showMessage({});
    reasons_->clear();
    try {
        check_ = protocols_.check(protocol(), chosenPatient());
    } catch (const ServiceError& error) {
        check_.reset();
        status_->setText(tr("Could not validate."));
        showMessage(QString::fromStdString(error.what()));
        return false;
    }
    const QLocale locale;
    status_->setText(check_->ok
            ? tr("\u2714 Valid: the whole path fits the robot for this leg mass.")
            : tr("\u2716 Rejected: this protocol cannot run as it is."));
    details_->setText(tr("Leg mass checked: %1. Duration %2 min, %3 repetitions.")
                          .arg(QString::fromStdString(check_->legMassSource),
                              locale.toString(check_->durationS / 60.0, 'f', 1))
                          .arg(check_->repetitions));
    for (const std::string& reason : check_->reasons) {
        reasons_->addItem(QString::fromStdString(reason));
    }
    reasons_->setVisible(!check_->reasons.empty());
    preview_->setPath(check_->path);
    updateEstimatorText();
    return check_->ok;
}

bool ProtocolEditor::save()
{
    if (!validate()) {
        if (check_) {
            showMessage(tr("Not saved: the protocol does not pass validation (reasons above)."));
        }
        return false;
    }
    try {
        const clinical::ProtocolVersion version = protocols_.save(protocol());
        showMessage(tr("Saved as version %1.").arg(version.version));
        emit saved(static_cast<qint64>(version.id));
        return true;
    } catch (const ServiceError& error) {
        QString text = QString::fromStdString(error.what());
        if (error.field() == "name") {
            nameError_->setText(QStringLiteral("\u26A0 ") +
                text.mid(text.startsWith(QLatin1String("name: ")) ? 6 : 0));
            nameError_->show();
            name_->setFocus();
            showMessage(tr("Not saved."));
        } else {
            showMessage(tr("Not saved: %1").arg(text));
        }
        return false;
    }
}

QStringList ProtocolEditor::reasons() const
{
    QStringList out;
    for (int i = 0; i < reasons_->count(); ++i) {
        out << reasons_->item(i)->text();
    }
    return out;
}

QString ProtocolEditor::message() const
{
    return message_->isHidden() ? QString() : message_->text();
}

QString ProtocolEditor::nameError() const
{
    return nameError_->isHidden() ? QString() : nameError_->text();
}

void ProtocolEditor::showMessage(const QString& text)
{
    message_->setText(text);
    message_->setVisible(!text.isEmpty());
}

} // namespace genu::ui
