#include "ui/protocols/protocol_parameters.hpp"

#include <QLocale>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <utility>

namespace genu::ui {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi; // shown degrees per rad

struct Known {
    const char* path;
    const char* label;
    const char* unit;
    double scale;
    double minimum;
    double maximum;
    int decimals;
    bool integer;
    ParameterGroup group;
};

// QT_TRANSLATE_NOOP marks the labels for Qt Linguist; field() translates them.
const Known kKnown[] = {
    {"centre_pose/x_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Centre pose x"), "mm", 1000.0,
        -300.0, 300.0, 1, false, ParameterGroup::Motion},
    {"centre_pose/z_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Centre pose z"), "mm", 1000.0,
        300.0, 1100.0, 1, false, ParameterGroup::Motion},
    {"centre_pose/theta_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Centre pose \u03B8 (ankle)"),
        "deg", kDeg, -60.0, 60.0, 1, false, ParameterGroup::Motion},
    {"centre_pose/psi_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Centre pose \u03C8 (tibial)"),
        "deg", kDeg, -60.0, 60.0, 1, false, ParameterGroup::Motion},
    {"amplitude/x_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Amplitude x (half the travel)"),
        "mm", 1000.0, 0.0, 400.0, 1, false, ParameterGroup::Motion},
    {"amplitude/z_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Amplitude z (rise of the ends)"),
        "mm", 1000.0, 0.0, 400.0, 1, false, ParameterGroup::Motion},
    {"amplitude/theta_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Amplitude \u03B8 (ankle)"),
        "deg", kDeg, 0.0, 90.0, 1, false, ParameterGroup::Motion},
    {"amplitude/psi_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Amplitude \u03C8 (tibial)"),
        "deg", kDeg, 0.0, 90.0, 1, false, ParameterGroup::Motion},
    {"knee_flexion_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Knee flexion"), "deg", kDeg, 0.0,
        90.0, 1, false, ParameterGroup::Motion},
    {"translation_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Anterior translation"), "mm", 1000.0,
        0.0, 50.0, 1, false, ParameterGroup::Motion},
    {"internal_rotation_psi_rad",
        QT_TRANSLATE_NOOP("ProtocolParameters", "Internal rotation \u03C8"), "deg", kDeg, -60.0,
        60.0, 1, false, ParameterGroup::Motion},
    {"anterior_offset_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Anterior offset"), "mm", 1000.0,
        0.0, 50.0, 1, false, ParameterGroup::Motion},
    {"knee_flexion_start_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Knee flexion from"), "deg",
        kDeg, -10.0, 120.0, 1, false, ParameterGroup::Motion},
    {"knee_flexion_end_rad", QT_TRANSLATE_NOOP("ProtocolParameters", "Knee flexion to"), "deg",
        kDeg, -10.0, 120.0, 1, false, ParameterGroup::Motion},
    {"knee_arc_length_m", QT_TRANSLATE_NOOP("ProtocolParameters", "Knee to foot (shank length)"),
        "mm", 1000.0, 200.0, 900.0, 0, false, ParameterGroup::Motion},
    {"linear_speed_m_s", QT_TRANSLATE_NOOP("ProtocolParameters", "Linear speed"), "mm/s", 1000.0,
        0.5, 200.0, 1, false, ParameterGroup::Speed},
    {"angular_speed_rad_s", QT_TRANSLATE_NOOP("ProtocolParameters", "Angular speed"), "deg/s", kDeg,
        0.1, 60.0, 2, false, ParameterGroup::Speed},
    {"guidance_percent",
        QT_TRANSLATE_NOOP("ProtocolParameters", "Guidance (100 % carries the leg)"), "%", 1.0, 0.0,
        100.0, 0, false, ParameterGroup::Speed},
    {"corridor_half_width_m",
        QT_TRANSLATE_NOOP("ProtocolParameters", "Corridor (furthest across the path)"), "mm",
        1000.0, 3.0, 20.0, 1, false, ParameterGroup::Speed},
    {"isokinetic_speed_m_s",
        QT_TRANSLATE_NOOP("ProtocolParameters", "Isokinetic speed (never faster)"), "mm/s", 1000.0,
        5.0, 50.0, 1, false, ParameterGroup::Speed},
    {"resistance_n", QT_TRANSLATE_NOOP("ProtocolParameters", "Resistance along the path"), "N", 1.0,
        1.0, 50.0, 0, false, ParameterGroup::Speed},
    {"repetitions", QT_TRANSLATE_NOOP("ProtocolParameters", "Repetitions"), "", 1.0, 1.0, 200.0, 0,
        true, ParameterGroup::Repetitions},
    {"warm_up_repetitions", QT_TRANSLATE_NOOP("ProtocolParameters", "Warm-up repetitions"), "", 1.0,
        0.0, 20.0, 0, true, ParameterGroup::Repetitions},
    {"warm_up_amplitude", QT_TRANSLATE_NOOP("ProtocolParameters", "Warm-up amplitude"), "%", 100.0,
        1.0, 100.0, 0, false, ParameterGroup::Repetitions},
    {"hold_at_ends_s", QT_TRANSLATE_NOOP("ProtocolParameters", "Hold at the ends"), "s", 1.0, 0.0,
        120.0, 1, false, ParameterGroup::Repetitions},
    {"hold_s", QT_TRANSLATE_NOOP("ProtocolParameters", "Hold"), "s", 1.0, 0.0, 120.0, 1, false,
        ParameterGroup::Repetitions},
    {"estimator_parameters/wls/S", QT_TRANSLATE_NOOP("ProtocolParameters", "WLS window S"),
        "samples", 1.0, 10.0, 100000.0, 0, true, ParameterGroup::Estimator},
    {"estimator_parameters/wls/et",
        QT_TRANSLATE_NOOP("ProtocolParameters", "WLS error threshold et"), "m", 1.0, 0.0, 1.0, 6,
        false, ParameterGroup::Estimator},
    {"estimator_parameters/wls/ct",
        QT_TRANSLATE_NOOP("ProtocolParameters", "WLS convergence threshold ct"), "", 1.0, 0.0, 1.0,
        6, false, ParameterGroup::Estimator},
    {"estimator_parameters/wls/nt",
        QT_TRANSLATE_NOOP("ProtocolParameters", "WLS condition threshold nt"), "", 1.0, 1.0, 1e9, 1,
        false, ParameterGroup::Estimator},
    {"estimator_parameters/wls/qpt",
        QT_TRANSLATE_NOOP("ProtocolParameters", "WLS velocity threshold qpt"), "m/s", 1.0, 0.0, 1.0,
        6, false, ParameterGroup::Estimator},
    {"estimator_parameters/rls/lambda",
        QT_TRANSLATE_NOOP("ProtocolParameters", "RLS forgetting factor \u03BB"), "", 1.0, 0.5, 1.0,
        6, false, ParameterGroup::Estimator},
    {"estimator_parameters/rls/vt",
        QT_TRANSLATE_NOOP("ProtocolParameters", "RLS variance threshold vt"), "", 1.0, 0.0, 1.0, 6,
        false, ParameterGroup::Estimator},
    {"estimator_parameters/rls/v", QT_TRANSLATE_NOOP("ProtocolParameters", "RLS noise variance v"),
        "N\u00B2", 1.0, 0.0, 1000.0, 6, false, ParameterGroup::Estimator},
    {"estimator_parameters/rls/sigma0",
        QT_TRANSLATE_NOOP("ProtocolParameters", "RLS initial variance \u03C3\u2080"), "", 1.0, 0.0,
        1000.0, 8, false, ParameterGroup::Estimator},
};

void collect(const json::Value& object, QStringList& path, std::vector<ParameterField>& out)
{
    for (const auto& [key, value] : object.asObject()) {
        const QString name = QString::fromStdString(key);
        path.push_back(name);
        if (value.isObject()) {
            collect(value, path, out);
        } else if (value.isNumber() && !name.startsWith(QLatin1String("max_"))) {
            // The max_..._without_confirmation thresholds are the clinic's policy, not the
            // protocol's.
            out.push_back(ProtocolParameters::field(path));
        }
        path.pop_back();
    }
}

} // namespace

ParameterField ProtocolParameters::field(const QStringList& path)
{
    const QString joined = path.join(QLatin1Char('/'));
    for (const Known& k : kKnown) {
        if (joined == QLatin1String(k.path)) {
            ParameterField f{path, tr(k.label), QString::fromUtf8(k.unit), k.scale, k.minimum,
                k.maximum, k.decimals, k.integer, k.group};
            return f;
        }
    }
    ParameterField f;
    f.path = path;
    f.label = joined;
    f.minimum = -1e9;
    f.maximum = 1e9;
    f.decimals = 6;
    f.group = path.front() == QLatin1String("estimator_parameters") ||
            path.front() == QLatin1String("gains")
        ? ParameterGroup::Estimator
        : ParameterGroup::Other;
    return f;
}

std::vector<ParameterField> ProtocolParameters::numericFields(const json::Value& parameters)
{
    std::vector<ParameterField> out;
    if (!parameters.isObject()) {
        return out;
    }
    // The members sorted by key first (the order Qt's JSON objects kept, so the unknown members
    // still come in it); then the clinician reads them in the table's order (x, z, theta, psi; the
    // centre before the amplitude), members the table does not know last.
    json::Value sorted = parameters;
    json::sortKeys(sorted);
    QStringList path;
    collect(sorted, path, out);
    auto rank = [](const ParameterField& f) {
        const QString joined = f.path.join(QLatin1Char('/'));
        const auto known = std::find_if(std::begin(kKnown), std::end(kKnown),
            [&](const Known& k) { return joined == QLatin1String(k.path); });
        return static_cast<std::size_t>(known - std::begin(kKnown));
    };
    std::stable_sort(out.begin(), out.end(),
        [&](const ParameterField& a, const ParameterField& b) { return rank(a) < rank(b); });
    return out;
}

std::optional<double> ProtocolParameters::valueAt(
    const json::Value& parameters, const QStringList& path)
{
    const json::Value* v = &parameters;
    for (const QString& key : path) {
        v = v->find(key.toStdString());
        if (v == nullptr) {
            return std::nullopt;
        }
    }
    if (!v->isNumber()) {
        return std::nullopt;
    }
    return v->asNumber();
}

void ProtocolParameters::setValueAt(
    json::Value& parameters, const QStringList& path, json::Value value)
{
    if (path.isEmpty()) {
        return;
    }
    if (!parameters.isObject()) {
        parameters = json::Value(json::Value::Object{});
    }
    const std::string key = path.front().toStdString();
    if (path.size() == 1) {
        parameters.set(key, std::move(value));
        return;
    }
    json::Value* child = parameters.find(key);
    if (child == nullptr || !child->isObject()) {
        child = &parameters.set(key, json::Value(json::Value::Object{}));
    }
    setValueAt(*child, path.mid(1), std::move(value));
}

QString ProtocolParameters::formatted(const ParameterField& field, double si)
{
    const QString number =
        QLocale().toString(si * field.scale, 'f', field.integer ? 0 : field.decimals);
    return field.unit.isEmpty() ? number : number + QLatin1Char(' ') + field.unit;
}

QString ProtocolParameters::groupTitle(ParameterGroup group)
{
    switch (group) {
    case ParameterGroup::Motion:
        return tr("Motion");
    case ParameterGroup::Speed:
        return tr("Speed");
    case ParameterGroup::Repetitions:
        return tr("Repetitions and holds");
    case ParameterGroup::Estimator:
        return tr("Estimator (expert)");
    case ParameterGroup::Other:
        return tr("Other");
    }
    return {};
}

QString ProtocolParameters::exerciseLabel(const std::string& exercise)
{
    if (exercise == "flexion-extension") {
        return tr("Flexion-extension with hip flexion");
    }
    if (exercise == "flexion-extension-rotations") {
        return tr("Flexion-extension with ankle and knee rotations");
    }
    if (exercise == "tibial-rotation") {
        return tr("Internal-external knee rotation");
    }
    if (exercise == "ankle-rotation") {
        return tr("Ankle rotation");
    }
    if (exercise == "lachman") {
        return tr("Lachman test");
    }
    if (exercise == "pivot-shift") {
        return tr("Pivot-shift test (partial)");
    }
    return QString::fromStdString(exercise);
}

} // namespace genu::ui
