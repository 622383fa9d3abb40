#pragma once

#include "core/clinical/protocol_version.hpp"

#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QStackedWidget;
class QTableView;
class QTreeWidget;

namespace genu::ui {

class PatientService;
class ProtocolEditor;
class ProtocolService;
class ProtocolTableModel;

// The "protocols" page (clinical.md "Exercise protocols"): the library of shipped templates and
// clinic protocols with origin and version, one version's parameters with their units, its earlier
// versions, and the editor (new version of a clinic protocol, or a copy of a template) with
// validation against the robot and a patient and a preview of the path.
class ProtocolsPage : public QWidget {
    Q_OBJECT

public:
    ProtocolsPage(ProtocolService& protocols, PatientService& patients, QWidget* parent = nullptr);

    ProtocolTableModel* model() const noexcept { return model_; }
    QTableView* table() const noexcept { return table_; }
    ProtocolEditor* editor() const noexcept { return editor_; }
    QTreeWidget* parameterTree() const noexcept { return parameters_; }
    // The version the detail shows, if any.
    const std::optional<clinical::ProtocolVersion>& shown() const noexcept { return shown_; }
    QString message() const;

public slots:
    void refresh();
    void selectProtocol(const QString& name);
    void editShown();
    void showLibrary();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void showCurrent();
    void showVersion(const clinical::ProtocolVersion& version);
    void showMessage(const QString& text);

    ProtocolService& protocols_;
    ProtocolTableModel* model_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    QWidget* library_ = nullptr;
    QTableView* table_ = nullptr;
    QLabel* title_ = nullptr;
    QLabel* summary_ = nullptr;
    QComboBox* versions_ = nullptr;
    QTreeWidget* parameters_ = nullptr;
    QPushButton* edit_ = nullptr;
    QLabel* message_ = nullptr;
    ProtocolEditor* editor_ = nullptr;
    std::vector<clinical::ProtocolVersion> versionList_;
    std::optional<clinical::ProtocolVersion> shown_;
};

} // namespace genu::ui
