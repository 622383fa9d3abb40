#pragma once

#include "core/clinical/protocol_version.hpp"
#include "core/json/json_value.hpp"
#include "ui/protocols/protocol_parameters.hpp"
#include "ui/services/protocol_service.hpp"

#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QVBoxLayout;

namespace genu::ui {

class PatientService;
class ProtocolPreview;

// Edits one protocol into a new clinic version (clinical.md "Exercise protocols"): the parameters
// with their units, the speed (above the clinical default only with the confirmation ticked), the
// mode, the estimator (automatic with its reason, or chosen) and, in the expert panel, the
// estimator's parameters. Validate checks the version against the robot and the chosen patient's
// expected leg mass and lists the reasons when it is rejected, with a preview of the planned path;
// Save validates first and saves only a version that passes. A template is never changed: its
// edits are saved as a copy under a new name.
class ProtocolEditor : public QWidget {
    Q_OBJECT

public:
    ProtocolEditor(ProtocolService& protocols, PatientService& patients, QWidget* parent = nullptr);

    // Starts editing a copy of SOURCE: a template's copy needs a new name, a clinic protocol's is
    // its next version.
    void startFrom(const clinical::ProtocolVersion& source);
    // The version the fields describe now (not saved).
    clinical::ProtocolVersion protocol() const;

    // The spin box of a parameter (path "amplitude/x_m"), or nullptr.
    QDoubleSpinBox* parameterBox(const QString& path) const;
    QComboBox* patientBox() const noexcept { return patient_; }
    const std::optional<ProtocolCheck>& lastCheck() const noexcept { return check_; }
    QStringList reasons() const;
    QString message() const;
    QString nameError() const;
    ProtocolPreview* preview() const noexcept { return preview_; }

public slots:
    // Reads the patients for the patient chooser again.
    void reloadPatients();
    bool validate();
    bool save();

signals:
    void saved(qint64 versionId);
    void cancelled();

private:
    void rebuildFields();
    void changed();
    void updateSpeedConfirmation();
    void updateEstimatorText();
    void showMessage(const QString& text);
    std::optional<std::int64_t> chosenPatient() const;

    ProtocolService& protocols_;
    PatientService& patients_;
    clinical::ProtocolVersion source_;
    // The source's parameters (an object; empty when the text is not one); the fields' values are
    // written over them.
    json::Value parameters_{json::Value::Object{}};
    std::optional<ProtocolCheck> check_;

    QLabel* title_ = nullptr;
    QLabel* origin_ = nullptr;
    QLineEdit* name_ = nullptr;
    QLabel* nameError_ = nullptr;
    QComboBox* mode_ = nullptr;
    QComboBox* estimator_ = nullptr;
    QLabel* estimatorReason_ = nullptr;
    QCheckBox* highSpeed_ = nullptr;
    QLabel* speedNote_ = nullptr;
    QWidget* fieldsHost_ = nullptr;
    QVBoxLayout* fieldsLayout_ = nullptr;
    QGroupBox* expert_ = nullptr;
    std::vector<std::pair<ParameterField, QDoubleSpinBox*>> boxes_;
    QComboBox* patient_ = nullptr;
    QPushButton* validate_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* details_ = nullptr;
    QListWidget* reasons_ = nullptr;
    QLabel* message_ = nullptr;
    ProtocolPreview* preview_ = nullptr;
};

} // namespace genu::ui
