#include "ui/protocols/protocols_page.hpp"

#include "core/json/json_value.hpp"
#include "ui/protocols/protocol_editor.hpp"
#include "ui/protocols/protocol_parameters.hpp"
#include "ui/protocols/protocol_table_model.hpp"
#include "ui/services/protocol_service.hpp"
#include "ui/services/service_error.hpp"
#include "ui/widgets/record_table.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTableView>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <map>

namespace genu::ui {

ProtocolsPage::ProtocolsPage(ProtocolService& protocols, PatientService& patients, QWidget* parent)
    : QWidget(parent), protocols_(protocols)
{
    setObjectName(QStringLiteral("protocolsPage"));
    model_ = new ProtocolTableModel(this);
    table_ = new QTableView;
    table_->setObjectName(QStringLiteral("protocolsTable"));
    table_->setModel(model_);
    configureRecordTable(table_);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        &ProtocolsPage::showCurrent);
    connect(table_, &QTableView::doubleClicked, this, &ProtocolsPage::editShown);
    auto* libraryLabel =
        new QLabel(tr("&Library (templates ship with Genu; clinic protocols are versioned):"));
    libraryLabel->setBuddy(table_);

    title_ = new QLabel;
    QFont titleFont = title_->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.2);
    title_->setFont(titleFont);
    title_->setWordWrap(true);
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("protocolSummary"));
    summary_->setWordWrap(true);
    versions_ = new QComboBox;
    versions_->setObjectName(QStringLiteral("versionCombo"));
    connect(versions_, &QComboBox::currentIndexChanged, this, [this](int i) {
        if (i >= 0 && static_cast<std::size_t>(i) < versionList_.size()) {
            showVersion(versionList_[static_cast<std::size_t>(i)]);
        }
    });
    auto* versionLabel = new QLabel(tr("&Version:"));
    versionLabel->setBuddy(versions_);
    parameters_ = new QTreeWidget;
    parameters_->setObjectName(QStringLiteral("parameterTree"));
    parameters_->setColumnCount(2);
    parameters_->setHeaderLabels({tr("Parameter"), tr("Value")});
    parameters_->setRootIsDecorated(true);
    edit_ = new QPushButton;
    edit_->setObjectName(QStringLiteral("editButton"));
    connect(edit_, &QPushButton::clicked, this, &ProtocolsPage::editShown);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("pageMessage"));
    message_->setWordWrap(true);
    message_->hide();

    auto* detail = new QWidget;
    auto* detailLayout = new QVBoxLayout(detail);
    detailLayout->addWidget(title_);
    detailLayout->addWidget(summary_);
    auto* versionRow = new QHBoxLayout;
    versionRow->addWidget(versionLabel);
    versionRow->addWidget(versions_, 1);
    detailLayout->addLayout(versionRow);
    detailLayout->addWidget(parameters_, 1);
    auto* detailButtons = new QHBoxLayout;
    detailButtons->addStretch(1);
    detailButtons->addWidget(edit_);
    detailLayout->addLayout(detailButtons);

    auto* list = new QWidget;
    auto* listLayout = new QVBoxLayout(list);
    listLayout->setContentsMargins(0, 0, 0, 0);
    listLayout->addWidget(libraryLabel);
    listLayout->addWidget(table_, 1);
    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(list);
    split->addWidget(detail);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);

    library_ = new QWidget;
    auto* libraryLayout = new QVBoxLayout(library_);
    libraryLayout->addWidget(message_);
    libraryLayout->addWidget(split, 1);

    editor_ = new ProtocolEditor(protocols_, patients);
    connect(editor_, &ProtocolEditor::cancelled, this, &ProtocolsPage::showLibrary);
    connect(editor_, &ProtocolEditor::saved, this, [this](qint64 versionId) {
        QString name;
        try {
            const clinical::ProtocolVersion v = protocols_.version(versionId);
            name = QString::fromStdString(v.name);
            showLibrary();
            selectProtocol(name);
            showMessage(tr("Saved \u201C%1\u201D version %2.").arg(name).arg(v.version));
        } catch (const ServiceError& error) {
            showLibrary();
            showMessage(QString::fromStdString(error.what()));
        }
    });

    stack_ = new QStackedWidget;
    stack_->addWidget(library_);
    stack_->addWidget(editor_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(stack_);
    setTabOrder(table_, versions_);
    setTabOrder(versions_, parameters_);
    setTabOrder(parameters_, edit_);
    edit_->setEnabled(false);
    edit_->setText(tr("&Edit"));
}

void ProtocolsPage::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (stack_->currentWidget() == library_) {
        refresh();
    }
}

void ProtocolsPage::refresh()
{
    const std::string selected = shown_ ? shown_->name : std::string();
    try {
        model_->setProtocols(protocols_.list());
        message_->hide();
    } catch (const ServiceError& error) {
        model_->setProtocols({});
        showMessage(QString::fromStdString(error.what()));
    }
    table_->resizeColumnsToContents();
    const int row = model_->rowOfName(selected);
    table_->selectionModel()->setCurrentIndex(model_->index(row < 0 ? 0 : row, 0),
        QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    showCurrent();
}

void ProtocolsPage::selectProtocol(const QString& name)
{
    const int row = model_->rowOfName(name.toStdString());
    if (row >= 0) {
        table_->selectionModel()->setCurrentIndex(
            model_->index(row, 0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    }
}

void ProtocolsPage::showCurrent()
{
    const clinical::ProtocolVersion* p =
        model_->protocolAt(table_->selectionModel()->currentIndex().row());
    versionList_.clear();
    {
        const QSignalBlocker block(versions_);
        versions_->clear();
        if (p != nullptr) {
            try {
                versionList_ = protocols_.versions(p->name);
            } catch (const ServiceError& error) {
                showMessage(QString::fromStdString(error.what()));
            }
            for (const clinical::ProtocolVersion& v : versionList_) {
                versions_->addItem(tr("Version %1, %2")
                                       .arg(v.version)
                                       .arg(QString::fromStdString(v.createdAt.substr(0, 10))));
            }
            versions_->setCurrentIndex(versions_->count() - 1);
        }
    }
    if (p == nullptr) {
        shown_.reset();
        title_->setText(tr("No protocol selected."));
        summary_->clear();
        parameters_->clear();
        edit_->setEnabled(false);
        return;
    }
    showVersion(versionList_.empty() ? *p : versionList_.back());
}

void ProtocolsPage::showVersion(const clinical::ProtocolVersion& version)
{
    shown_ = version;
    title_->setText(QString::fromStdString(version.name));
    summary_->setText(tr("%1 \u00B7 %2 version %3 \u00B7 %4 \u00B7 estimator %5")
                          .arg(ProtocolParameters::exerciseLabel(version.exercise),
                              ProtocolTableModel::originText(version.origin))
                          .arg(version.version)
                          .arg(version.mode == "active" ? tr("active") : tr("passive"),
                              ProtocolTableModel::estimatorText(version.estimator)));
    parameters_->clear();
    // Malformed parameters show as none.
    const json::Value object =
        json::tryParse(version.parameters).value_or(json::Value(json::Value::Object{}));
    std::map<ParameterGroup, QTreeWidgetItem*> groups;
    for (const ParameterField& f : ProtocolParameters::numericFields(object)) {
        QTreeWidgetItem*& group = groups[f.group];
        if (group == nullptr) {
            group = new QTreeWidgetItem(parameters_, {ProtocolParameters::groupTitle(f.group)});
            group->setExpanded(f.group != ParameterGroup::Estimator);
        }
        new QTreeWidgetItem(group,
            {f.label,
                ProtocolParameters::formatted(
                    f, ProtocolParameters::valueAt(object, f.path).value_or(0.0))});
    }
    const json::Value* confirmed = object.find("high_speed_confirmed");
    if (confirmed != nullptr && confirmed->isBoolean() && confirmed->asBoolean()) {
        new QTreeWidgetItem(groups[ParameterGroup::Speed] != nullptr
                ? groups[ParameterGroup::Speed]
                : parameters_->invisibleRootItem(),
            {tr("Speed above the clinical default"), tr("confirmed")});
    }
    parameters_->resizeColumnToContents(0);
    const bool isTemplate = version.origin == clinical::ProtocolOrigin::Template;
    edit_->setText(isTemplate ? tr("&Copy and edit\u2026") : tr("&New version\u2026"));
    edit_->setToolTip(isTemplate
            ? tr("Templates are read-only: edit a copy saved under a new name")
            : tr("Edit and save as the next version; sessions keep the version they ran"));
    edit_->setEnabled(true);
}

void ProtocolsPage::editShown()
{
    if (!shown_) {
        return;
    }
    editor_->startFrom(*shown_);
    stack_->setCurrentWidget(editor_);
}

void ProtocolsPage::showLibrary()
{
    stack_->setCurrentWidget(library_);
    refresh();
    table_->setFocus();
}

QString ProtocolsPage::message() const
{
    return message_->isHidden() ? QString() : message_->text();
}

void ProtocolsPage::showMessage(const QString& text)
{
    message_->setText(text);
    message_->setVisible(!text.isEmpty());
}

} // namespace genu::ui
