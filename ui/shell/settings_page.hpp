#pragma once

// The administrator's settings of this workstation: the robot backend (the digital twin, or the
// robot through the DAQ cards with its configuration file), the robot description file, the
// session defaults, the language, the theme and the inactivity lock. Stored in Genu's settings
// (QSettings); the theme and the lock apply at once, the backend, the description and the
// language at the next start.

#include "ui/shell/preferences.hpp"

#include <QWidget>

class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSettings;
class QSpinBox;

namespace genu::ui {

class SettingsPage : public QWidget {
    Q_OBJECT
public:
    // DATABASE: where the clinic data lives, shown for reference (it is chosen with --db or by
    // the clinic's IT in the system-wide settings).
    SettingsPage(QSettings& settings, const QString& database, QWidget* parent = nullptr);

    QRadioButton* twinButton() const noexcept { return twin_; }
    QRadioButton* daqButton() const noexcept { return daq_; }
    QLineEdit* daqConfigurationEdit() const noexcept { return daqConfiguration_; }
    QLineEdit* robotDescriptionEdit() const noexcept { return description_; }
    QDoubleSpinBox* rateBox() const noexcept { return rate_; }
    QComboBox* languageBox() const noexcept { return language_; }
    QComboBox* themeBox() const noexcept { return theme_; }
    QSpinBox* lockBox() const noexcept { return lock_; }
    QPushButton* saveButton() const noexcept { return save_; }
    QString message() const;

    // The values of the form (not yet saved).
    Preferences formValues() const;

public slots:
    // Validates and stores the form; returns whether it was saved.
    bool save();
    void reload();

signals:
    void preferencesChanged(const genu::ui::Preferences& preferences);

private:
    void updateEnabled();

    QSettings& settings_;
    QRadioButton* twin_ = nullptr;
    QRadioButton* daq_ = nullptr;
    QLineEdit* daqConfiguration_ = nullptr;
    QPushButton* daqBrowse_ = nullptr;
    QLineEdit* description_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QComboBox* language_ = nullptr;
    QComboBox* theme_ = nullptr;
    QSpinBox* lock_ = nullptr;
    QPushButton* save_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* daqError_ = nullptr;
    QLabel* descriptionError_ = nullptr;
};

} // namespace genu::ui
