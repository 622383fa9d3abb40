#pragma once

// How the protocol pages show and edit the members of a protocol version's parameters object
// (core/trajectory/protocol_plan.hpp lists them, SI units, angles in rad): a label, the unit the
// clinician reads (mm, deg, mm/s, deg/s, s), the factor from SI to it, and the range the editor
// accepts. The ranges are the editor's sanity bounds, deliberately wider than what the robot can
// do: whether a value fits the robot and the patient is the validation's answer, with its reason.

#include "core/json/json_value.hpp"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace genu::ui {

enum class ParameterGroup { Motion, Speed, Repetitions, Estimator, Other };

struct ParameterField {
    QStringList path; // member names from the parameters object down, e.g. {"amplitude", "x_m"}
    QString label;
    QString unit;         // shown after the value; empty for counts and ratios
    double scale = 1.0;   // shown = SI * scale
    double minimum = 0.0; // shown units
    double maximum = 0.0;
    int decimals = 2;
    bool integer = false;
    ParameterGroup group = ParameterGroup::Other;
};

class ProtocolParameters {
    Q_DECLARE_TR_FUNCTIONS(ProtocolParameters)

public:
    // The field for PATH: a known member's, or a generic one (SI, wide range) for other numbers.
    static ParameterField field(const QStringList& path);
    // Every number of the PARAMETERS object (arrays and the speed thresholds excluded), in the
    // order of the table of known members, the others after them sorted by key.
    static std::vector<ParameterField> numericFields(const json::Value& parameters);
    static std::optional<double> valueAt(const json::Value& parameters, const QStringList& path);
    // Sets the member at PATH, making the objects on the way (a member on the way that is not an
    // object is replaced by one).
    static void setValueAt(json::Value& parameters, const QStringList& path, json::Value value);
    // "12.0 mm", "2.00 deg/s", "10".
    static QString formatted(const ParameterField& field, double si);
    static QString groupTitle(ParameterGroup group);
    static QString exerciseLabel(const std::string& exercise);
};

} // namespace genu::ui
