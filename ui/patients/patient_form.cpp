#include "ui/patients/patient_form.hpp"

#include "ui/patients/patient_labels.hpp"
#include "ui/services/patient_service.hpp"
#include "ui/services/service_error.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <cmath>

namespace genu::ui {

namespace {

// The date edit's minimum stands for "no date entered": the service then names the field.
const QDate kNoDate(1800, 1, 1);
// What the birth date shows once the user starts typing into "not entered" (the year is typed
// over).
const QDate kTypingStart(2000, 1, 1);

// Lets the birth date be typed as a newcomer types it. QDateEdit ignores digits typed over its
// special value text ("not entered" stays and the date stays unset), and after a completed section
// (the year's fourth digit) it moves on by itself, so that the "-" typed next skipped the month:
// "1984-05-21" became 1984-01-05. The first digit replaces the special value with a date whose year
// is selected, and a separator right after such a move is dropped.
class DateTyping final : public QObject {
public:
    explicit DateTyping(QDateEdit* edit) : QObject(edit), edit_(edit)
    {
        edit->installEventFilter(this);
    }

    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (watched != edit_ || event->type() != QEvent::KeyPress) {
            return false;
        }
        const QString text = static_cast<QKeyEvent*>(event)->text();
        const bool digit = text.size() == 1 && text[0].isDigit();
        const bool separator =
            text == QLatin1String("-") || text == QLatin1String("/") || text == QLatin1String(".");
        if (digit && edit_->date() == edit_->minimumDate()) {
            edit_->setDate(kTypingStart);
            edit_->setSelectedSection(QDateTimeEdit::YearSection);
        }
        if (separator && afterDigit_ && edit_->currentSection() != sectionAtDigit_) {
            afterDigit_ = false;
            return true;
        }
        afterDigit_ = digit;
        sectionAtDigit_ = edit_->currentSection();
        return false;
    }

private:
    QDateEdit* edit_;
    bool afterDigit_ = false;
    QDateTimeEdit::Section sectionAtDigit_ = QDateTimeEdit::NoSection;
};

QDoubleSpinBox* numberBox(
    const QString& objectName, double maximum, int decimals, const QString& suffix)
{
    auto* box = new QDoubleSpinBox;
    box->setObjectName(objectName);
    // Wider than the valid ranges on purpose: the service's message says what is allowed.
    box->setRange(0.0, maximum);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setSpecialValueText(PatientForm::tr("not recorded"));
    box->setAccelerated(true);
    return box;
}

std::optional<double> numberOf(const QDoubleSpinBox* box, double toSi)
{
    if (box->value() == box->minimum()) {
        return std::nullopt;
    }
    return box->value() * toSi;
}

void setNumber(QDoubleSpinBox* box, const std::optional<double>& si, double toSi)
{
    box->setValue(si ? *si / toSi : box->minimum());
}

QComboBox* choiceBox(const QString& objectName,
    const std::vector<std::pair<std::string, QString>>& choices, bool withNone)
{
    auto* box = new QComboBox;
    box->setObjectName(objectName);
    if (withNone) {
        box->addItem(PatientForm::tr("(choose)"), QString());
    }
    for (const auto& [code, label] : choices) {
        box->addItem(label, QString::fromStdString(code));
    }
    return box;
}

void selectCode(QComboBox* box, const std::string& code)
{
    const int i = box->findData(QString::fromStdString(code));
    box->setCurrentIndex(i < 0 ? 0 : i);
}

std::string codeOf(const QComboBox* box) { return box->currentData().toString().toStdString(); }

} // namespace

PatientForm::PatientForm(PatientService& patients, QWidget* parent)
    : QWidget(parent), patients_(patients)
{
    title_ = new QLabel;
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.3);
    title_->setFont(titleFont);
    formError_ = new QLabel;
    formError_->setObjectName(QStringLiteral("formError"));
    formError_->setWordWrap(true);
    formError_->hide();

    mrn_ = new QLineEdit;
    mrn_->setObjectName(QStringLiteral("mrnEdit"));
    given_ = new QLineEdit;
    given_->setObjectName(QStringLiteral("givenEdit"));
    family_ = new QLineEdit;
    family_->setObjectName(QStringLiteral("familyEdit"));
    birth_ = new QDateEdit;
    birth_->setObjectName(QStringLiteral("birthEdit"));
    birth_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    birth_->setCalendarPopup(true);
    birth_->setDateRange(kNoDate, QDate(2199, 12, 31));
    birth_->setSpecialValueText(tr("not entered"));
    new DateTyping(birth_);
    sex_ = choiceBox(QStringLiteral("sexCombo"), PatientLabels::sexes(), true);
    side_ = choiceBox(QStringLiteral("sideCombo"), PatientLabels::sides(), true);
    diagnosis_ = new QLineEdit;
    diagnosis_->setObjectName(QStringLiteral("diagnosisEdit"));
    category_ =
        choiceBox(QStringLiteral("categoryCombo"), PatientLabels::diagnosisCategories(), false);
    bodyMass_ = numberBox(QStringLiteral("bodyMassSpin"), 999.0, 1, tr(" kg"));
    height_ = numberBox(QStringLiteral("heightSpin"), 999.0, 1, tr(" cm"));
    tibia_ = numberBox(QStringLiteral("tibiaSpin"), 999.0, 1, tr(" cm"));
    foot_ = numberBox(QStringLiteral("footSpin"), 999.0, 1, tr(" cm"));
    notes_ = new QPlainTextEdit;
    notes_->setObjectName(QStringLiteral("notesEdit"));
    notes_->setTabChangesFocus(true);
    consent_ = new QCheckBox(tr("The patient gave &informed consent to treatment and recording"));
    consent_->setObjectName(QStringLiteral("consentCheck"));

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    auto addRow = [&](const QString& label, const std::string& field, QWidget* input) {
        auto* l = new QLabel(label);
        l->setBuddy(input);
        form->addRow(l, withError(field, input));
    };
    addRow(tr("&Record number:"), "mrn", mrn_);
    addRow(tr("&Given name:"), "given", given_);
    addRow(tr("&Family name:"), "family", family_);
    addRow(tr("&Birth date:"), "birth", birth_);
    addRow(tr("Se&x:"), "sex", sex_);
    addRow(tr("Affected &side:"), "side", side_);
    addRow(tr("&Diagnosis:"), "diagnosis", diagnosis_);
    addRow(tr("Diagnosis &category:"), "diagnosis_category", category_);
    addRow(tr("Body &mass:"), "body_mass_kg", bodyMass_);
    addRow(tr("&Height:"), "height_m", height_);
    addRow(tr("&Tibia length:"), "tibia_length_m", tibia_);
    addRow(tr("F&oot length:"), "foot_length_m", foot_);
    addRow(tr("&Notes:"), "notes", notes_);
    form->addRow(QString(), consent_);

    auto* buttons = new QDialogButtonBox;
    save_ = buttons->addButton(tr("&Save"), QDialogButtonBox::AcceptRole);
    save_->setObjectName(QStringLiteral("saveButton"));
    save_->setDefault(true);
    cancel_ = buttons->addButton(tr("Cance&l"), QDialogButtonBox::RejectRole);
    cancel_->setObjectName(QStringLiteral("cancelButton"));
    connect(save_, &QPushButton::clicked, this, &PatientForm::save);
    connect(cancel_, &QPushButton::clicked, this, &PatientForm::cancelled);

    auto* fields = new QWidget;
    auto* fieldsLayout = new QVBoxLayout(fields);
    fieldsLayout->addLayout(form);
    fieldsLayout->addStretch(1);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(fields);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(formError_);
    layout->addWidget(scroll, 1);
    layout->addWidget(buttons);
    startNew();
}

QWidget* PatientForm::withError(const std::string& field, QWidget* input)
{
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(input);
    auto* error = new QLabel;
    error->setObjectName(QString::fromStdString("error_" + field));
    error->setWordWrap(true);
    QFont bold = error->font();
    bold.setBold(true);
    error->setFont(bold);
    error->hide();
    layout->addWidget(error);
    errors_[field] = error;
    inputs_[field] = input;
    return box;
}

void PatientForm::startNew() { startEdit(clinical::PatientRecord{}); }

void PatientForm::startEdit(const clinical::PatientRecord& record)
{
    record_ = record;
    title_->setText(
        editing() ? tr("Patient %1").arg(QString::fromStdString(record.mrn)) : tr("New patient"));
    mrn_->setText(QString::fromStdString(record.mrn));
    given_->setText(QString::fromStdString(record.givenName));
    family_->setText(QString::fromStdString(record.familyName));
    const QDate birth = QDate::fromString(QString::fromStdString(record.birthDate), Qt::ISODate);
    birth_->setDate(birth.isValid() ? birth : kNoDate);
    selectCode(sex_, record.sex);
    selectCode(side_, record.affectedSide);
    diagnosis_->setText(QString::fromStdString(record.diagnosis));
    selectCode(category_, record.diagnosisCategory);
    setNumber(bodyMass_, record.bodyMassKg, 1.0);
    setNumber(height_, record.heightM, 0.01);
    setNumber(tibia_, record.tibiaLengthM, 0.01);
    setNumber(foot_, record.footLengthM, 0.01);
    notes_->setPlainText(QString::fromStdString(record.notes));
    consent_->setChecked(record.consent);
    const bool mayEdit = patients_.mayEdit();
    save_->setEnabled(mayEdit);
    clearErrors();
    if (!mayEdit) {
        showError({}, tr("Your role may view patients but not change them."));
    }
    mrn_->setFocus();
}

clinical::PatientRecord PatientForm::record() const
{
    clinical::PatientRecord r = record_;
    r.mrn = mrn_->text().trimmed().toStdString();
    r.givenName = given_->text().trimmed().toStdString();
    r.familyName = family_->text().trimmed().toStdString();
    r.birthDate = birth_->date() == kNoDate ? std::string()
                                            : birth_->date().toString(Qt::ISODate).toStdString();
    r.sex = codeOf(sex_);
    r.affectedSide = codeOf(side_);
    r.diagnosis = diagnosis_->text().trimmed().toStdString();
    r.diagnosisCategory = codeOf(category_);
    r.bodyMassKg = numberOf(bodyMass_, 1.0);
    r.heightM = numberOf(height_, 0.01);
    r.tibiaLengthM = numberOf(tibia_, 0.01);
    r.footLengthM = numberOf(foot_, 0.01);
    r.notes = notes_->toPlainText().toStdString();
    r.consent = consent_->isChecked();
    return r;
}

QString PatientForm::fieldError(const std::string& field) const
{
    const auto i = errors_.find(field);
    return i == errors_.end() || i->second->isHidden() ? QString() : i->second->text();
}

QString PatientForm::formError() const
{
    return formError_->isHidden() ? QString() : formError_->text();
}

void PatientForm::clearErrors()
{
    for (auto& [field, label] : errors_) {
        label->clear();
        label->hide();
    }
    formError_->clear();
    formError_->hide();
}

void PatientForm::showError(const std::string& field, const QString& message)
{
    const auto i = errors_.find(field);
    if (i == errors_.end()) {
        formError_->setText(message);
        formError_->show();
        return;
    }
    // The service says "field: problem"; next to the field the problem is enough.
    QString text = message;
    const QString prefix = QString::fromStdString(field) + QStringLiteral(": ");
    if (text.startsWith(prefix)) {
        text = text.mid(prefix.size());
    }
    if (!text.isEmpty()) {
        text[0] = text[0].toUpper();
    }
    i->second->setText(QStringLiteral("\u26A0 ") + text);
    i->second->show();
    inputs_[field]->setFocus();
}

bool PatientForm::save()
{
    clearErrors();
    const clinical::PatientRecord r = record();
    try {
        std::int64_t id = r.id;
        if (editing()) {
            patients_.update(r);
        } else {
            id = patients_.add(r);
        }
        record_ = patients_.patient(id);
        emit saved(static_cast<qint64>(id));
        return true;
    } catch (const ServiceError& error) {
        showError(error.field(), QString::fromStdString(error.what()));
        return false;
    }
}

} // namespace genu::ui
