#include "ui/patients/patient_labels.hpp"

namespace genu::ui {

namespace {

QString labelOf(
    const std::vector<std::pair<std::string, QString>>& choices, const std::string& code)
{
    for (const auto& [c, label] : choices) {
        if (c == code) {
            return label;
        }
    }
    return QString::fromStdString(code);
}

} // namespace

std::vector<std::pair<std::string, QString>> PatientLabels::sexes()
{
    return {{"f", tr("Female")}, {"m", tr("Male")}, {"x", tr("Other or not stated")}};
}

std::vector<std::pair<std::string, QString>> PatientLabels::sides()
{
    return {{"left", tr("Left")}, {"right", tr("Right")}};
}

std::vector<std::pair<std::string, QString>> PatientLabels::diagnosisCategories()
{
    return {{"acl-deficient", tr("ACL-deficient")},
        {"post-reconstruction", tr("Post-reconstruction")}, {"other", tr("Other")}};
}

QString PatientLabels::sex(const std::string& code) { return labelOf(sexes(), code); }

QString PatientLabels::side(const std::string& code) { return labelOf(sides(), code); }

QString PatientLabels::diagnosisCategory(const std::string& code)
{
    return labelOf(diagnosisCategories(), code);
}

} // namespace genu::ui
