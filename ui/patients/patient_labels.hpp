#pragma once

// The words the patient pages show for the record's stored codes (side, sex, diagnosis category),
// translatable, in one place so that the list, the form and the history agree.

#include <QCoreApplication>
#include <QString>

#include <string>
#include <utility>
#include <vector>

namespace genu::ui {

class PatientLabels {
    Q_DECLARE_TR_FUNCTIONS(PatientLabels)

public:
    // (code, label) in the order the combo boxes list them.
    static std::vector<std::pair<std::string, QString>> sexes();
    static std::vector<std::pair<std::string, QString>> sides();
    static std::vector<std::pair<std::string, QString>> diagnosisCategories();

    static QString sex(const std::string& code);
    static QString side(const std::string& code);
    static QString diagnosisCategory(const std::string& code);
};

} // namespace genu::ui
