#include "core/trajectory/protocol_plan.hpp"

#include "core/json/json_reader.hpp"
#include "core/json/json_value.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>

namespace genu::trajectory {

ProtocolPlanError::ProtocolPlanError(std::string path, const std::string& problem)
    : std::invalid_argument(path + ": " + problem), path_(std::move(path))
{
}

const char* plannedEstimatorName(PlannedEstimator estimator) noexcept
{
    return estimator == PlannedEstimator::RecursiveLeastSquares ? "rls" : "wls";
}

namespace {

std::string number(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

// One JSON object of the parameters (json::Node: its JSON pointer, the shared wording of type
// errors), with the protocols' own range checks, which say their limits in clinical units (mm,
// deg).
class Reader {
public:
    explicit Reader(json::Node node) : node_(std::move(node))
    {
        node_.requireType(json::Type::Object);
    }

    const std::string& path() const noexcept { return node_.path(); }
    std::string pathOf(std::string_view key) const { return node_.childPath(key); }

    [[noreturn]] void fail(std::string_view key, const std::string& problem) const
    {
        throw ProtocolPlanError(pathOf(key), problem);
    }

    std::optional<double> optionalNumber(std::string_view key) const
    {
        const std::optional<json::Node> v = node_.optionalMember(key);
        return v ? std::optional<double>(v->number()) : std::nullopt;
    }

    double requiredNumber(std::string_view key) const { return node_.member(key).number(); }

    double numberOr(std::string_view key, double fallback) const
    {
        return optionalNumber(key).value_or(fallback);
    }

    // A number in [low, high] (inclusive, with a relative tolerance for values written in
    // decimals).
    double inRange(std::string_view key, double value, double low, double high, double unit,
        const char* unitName) const
    {
        const double slack = 1e-9 * std::max(std::abs(low), std::abs(high));
        if (!(value >= low - slack && value <= high + slack)) {
            fail(key,
                "must be in [" + number(low / unit) + ", " + number(high / unit) + "] " + unitName +
                    ", found " + number(value / unit));
        }
        return value;
    }

    double positive(std::string_view key, double value) const
    {
        if (!(value > 0.0)) {
            fail(key, "must be positive, found " + number(value));
        }
        return value;
    }

    double nonNegative(std::string_view key, double value) const
    {
        if (!(value >= 0.0)) {
            fail(key, "must not be negative, found " + number(value));
        }
        return value;
    }

    int count(std::string_view key, int fallback, int minimum, bool required) const
    {
        const std::optional<double> v =
            required ? std::optional<double>(requiredNumber(key)) : optionalNumber(key);
        if (!v) {
            return fallback;
        }
        if (*v != std::floor(*v) || *v < minimum || *v > 10000.0) {
            fail(key,
                "must be a whole number in [" + std::to_string(minimum) + ", 10000], found " +
                    number(*v));
        }
        return static_cast<int>(*v);
    }

    bool booleanOr(std::string_view key, bool fallback) const
    {
        const std::optional<json::Node> v = node_.optionalMember(key);
        return v ? v->boolean() : fallback;
    }

    std::optional<Reader> optionalObject(std::string_view key) const
    {
        const std::optional<json::Node> v = node_.optionalMember(key);
        return v ? std::optional<Reader>(Reader(*v)) : std::nullopt;
    }

    Reader requiredObject(std::string_view key) const { return Reader(node_.member(key)); }

    const json::Value* find(std::string_view key) const noexcept { return node_.value().find(key); }

private:
    json::Node node_;
};

Pose readPose(const Reader& parameters)
{
    const Reader centre = parameters.requiredObject("centre_pose");
    return Pose(centre.requiredNumber("x_m"), centre.requiredNumber("z_m"),
        centre.requiredNumber("theta_rad"), centre.requiredNumber("psi_rad"));
}

ProtocolCommon readCommon(const Reader& p, ExerciseMode mode, int defaultWarmUp)
{
    ProtocolCommon c;
    c.mode = mode;
    c.speed.linear = p.positive("linear_speed_m_s", p.requiredNumber("linear_speed_m_s"));
    c.speed.angular = p.positive("angular_speed_rad_s", p.requiredNumber("angular_speed_rad_s"));
    const double maxLinear = p.inRange("max_linear_speed_without_confirmation_m_s",
        p.numberOr("max_linear_speed_without_confirmation_m_s", kClinicalLinearSpeed), 0.0,
        kClinicalLinearSpeed, 1e-3, "mm/s");
    const double maxAngular = p.inRange("max_angular_speed_without_confirmation_rad_s",
        p.numberOr("max_angular_speed_without_confirmation_rad_s", kClinicalAngularSpeed), 0.0,
        kClinicalAngularSpeed, kDegree, "deg/s");
    c.highSpeedConfirmed = p.booleanOr("high_speed_confirmed", false);
    if (!c.highSpeedConfirmed) {
        if (c.speed.linear > maxLinear * (1.0 + 1e-12)) {
            p.fail("linear_speed_m_s",
                number(c.speed.linear * 1e3) + " mm/s is above " + number(maxLinear * 1e3) +
                    " mm/s and needs high_speed_confirmed");
        }
        if (c.speed.angular > maxAngular * (1.0 + 1e-12)) {
            p.fail("angular_speed_rad_s",
                number(c.speed.angular / kDegree) + " deg/s is above " +
                    number(maxAngular / kDegree) + " deg/s and needs high_speed_confirmed");
        }
    }
    c.repetitions = p.count("repetitions", c.repetitions, 1, true);
    c.warmUpRepetitions = p.count("warm_up_repetitions", defaultWarmUp, 0, false);
    c.warmUpAmplitude = p.numberOr("warm_up_amplitude", c.warmUpAmplitude);
    if (!(c.warmUpAmplitude > 0.0 && c.warmUpAmplitude <= 1.0)) {
        p.fail(
            "warm_up_amplitude", "must be a fraction in (0, 1], not " + number(c.warmUpAmplitude));
    }
    return c;
}

double holdAtEnds(const Reader& p, const char* key, double fallback)
{
    return p.nonNegative(key, p.numberOr(key, fallback));
}

FlexionExtensionParameters readFlexionExtension(const Reader& p, ExerciseMode mode, bool rotations)
{
    FlexionExtensionParameters f =
        rotations ? flexionExtensionWithRotationsDefaults() : FlexionExtensionParameters{};
    f.common = readCommon(p, mode, f.common.warmUpRepetitions);
    f.common.holdAtEnds = holdAtEnds(p, "hold_at_ends_s", f.common.holdAtEnds);
    const Pose start = readPose(p);
    const Reader amplitude = p.requiredObject("amplitude");
    f.semiAxisX = amplitude.positive("x_m", amplitude.requiredNumber("x_m"));
    f.semiAxisZ = amplitude.positive("z_m", amplitude.requiredNumber("z_m"));
    f.thetaFollowing =
        rotations ? amplitude.requiredNumber("theta_rad") : amplitude.numberOr("theta_rad", 0.0);
    f.psiFollowing =
        rotations ? amplitude.requiredNumber("psi_rad") : amplitude.numberOr("psi_rad", 0.0);
    // The start (bottom of the ellipse) is the rest pose; theta and psi follow x, which is at the
    // centre there.
    f.centreX = start(0);
    f.centreZ = start(1) + f.semiAxisZ;
    f.thetaCentre = start(2);
    f.psiCentre = start(3);
    return f;
}

KneeRotationParameters readKneeRotation(const Reader& p, ExerciseMode mode)
{
    KneeRotationParameters k;
    k.common = readCommon(p, mode, k.common.warmUpRepetitions);
    k.common.holdAtEnds = holdAtEnds(p, "hold_at_ends_s", k.common.holdAtEnds);
    const Pose centre = readPose(p);
    k.x = centre(0);
    k.z = centre(1);
    k.theta = centre(2);
    k.psiCentre = centre(3);
    const Reader amplitude = p.requiredObject("amplitude");
    const double psi = amplitude.positive("psi_rad", amplitude.requiredNumber("psi_rad"));
    k.internalRotation = psi;
    k.externalRotation = psi;
    return k;
}

AnkleRotationParameters readAnkleRotation(const Reader& p, ExerciseMode mode)
{
    AnkleRotationParameters a;
    a.common = readCommon(p, mode, a.common.warmUpRepetitions);
    a.common.holdAtEnds = holdAtEnds(p, "hold_at_ends_s", a.common.holdAtEnds);
    const Pose centre = readPose(p);
    a.x = centre(0);
    a.z = centre(1);
    a.thetaCentre = centre(2);
    a.psi = centre(3);
    const Reader amplitude = p.requiredObject("amplitude");
    const double theta = amplitude.positive("theta_rad", amplitude.requiredNumber("theta_rad"));
    a.dorsalFlexion = theta;
    a.plantarFlexion = theta;
    return a;
}

// The knee arc through `start` at flexion phi (robot-model.md: P = K + L (sin phi, 0, -cos phi),
// theta = theta0 + phi).
KneeArcParameters arcThrough(const Reader& p, const Pose& start, double phi, double defaultLength)
{
    if (start(3) != 0.0) {
        throw ProtocolPlanError(p.pathOf("centre_pose") + "/psi_rad",
            "the clinical tests start at psi = 0, not " + number(start(3)) + " rad");
    }
    KneeArcParameters arc;
    arc.shankLength = p.inRange(
        "knee_arc_length_m", p.numberOr("knee_arc_length_m", defaultLength), 0.40, 0.70, 1.0, "m");
    arc.kneeX = start(0) - arc.shankLength * std::sin(phi);
    arc.kneeZ = start(1) + arc.shankLength * std::cos(phi);
    arc.theta0 = start(2) - phi;
    return arc;
}

LachmanParameters readLachman(const Reader& p, ExerciseMode mode)
{
    LachmanParameters l;
    l.common = readCommon(p, mode, 0);
    l.flexion = p.inRange("knee_flexion_rad", p.requiredNumber("knee_flexion_rad"), 20.0 * kDegree,
        30.0 * kDegree, kDegree, "deg");
    double low = 0.003;
    double high = 0.010;
    if (const json::Value* range = p.find("translation_range_m")) {
        const std::string key = "translation_range_m";
        if (!range->isArray() || range->asArray().size() != 2 || !range->asArray()[0].isNumber() ||
            !range->asArray()[1].isNumber()) {
            p.fail(key, "must be [low, high] in m");
        }
        low = range->asArray()[0].asNumber();
        high = range->asArray()[1].asNumber();
        if (!(low >= 0.003 - 1e-12 && high <= 0.010 + 1e-12 && low < high)) {
            p.fail(key,
                "must lie within [3, 10] mm with low < high, not [" + number(low * 1e3) + ", " +
                    number(high * 1e3) + "] mm");
        }
    }
    l.translation =
        p.inRange("translation_m", p.requiredNumber("translation_m"), low, high, 1e-3, "mm");
    l.translationSpeed =
        p.inRange("linear_speed_m_s", l.common.speed.linear, 0.002, 0.005, 1e-3, "mm/s");
    l.holdAtTranslation = holdAtEnds(p, "hold_s", l.holdAtTranslation);
    l.common.holdAtEnds = l.holdAtTranslation;
    l.arc = arcThrough(p, readPose(p), l.flexion, l.arc.shankLength);
    return l;
}

PivotShiftParameters readPivotShift(const Reader& p, ExerciseMode mode)
{
    PivotShiftParameters s;
    s.common = readCommon(p, mode, 0);
    s.common.holdAtEnds = holdAtEnds(p, "hold_s", s.common.holdAtEnds);
    s.internalRotation = -p.inRange("internal_rotation_psi_rad",
        p.requiredNumber("internal_rotation_psi_rad"), -20.0 * kDegree, 0.0, kDegree, "deg");
    s.anteriorOffset = p.inRange(
        "anterior_offset_m", p.requiredNumber("anterior_offset_m"), 0.003, 0.005, 1e-3, "mm");
    s.flexionStart = p.inRange("knee_flexion_start_rad", p.requiredNumber("knee_flexion_start_rad"),
        0.0, 40.0 * kDegree, kDegree, "deg");
    s.flexionEnd = p.inRange("knee_flexion_end_rad", p.requiredNumber("knee_flexion_end_rad"), 0.0,
        40.0 * kDegree, kDegree, "deg");
    if (!(s.flexionEnd > s.flexionStart)) {
        p.fail("knee_flexion_end_rad", "must be larger than knee_flexion_start_rad");
    }
    if (s.common.speed.angular > kClinicalAngularSpeed * (1.0 + 1e-12)) {
        p.fail("angular_speed_rad_s", "the knee flexes at 2 deg/s at most in a pivot shift");
    }
    s.arc = arcThrough(p, readPose(p), s.flexionStart, s.arc.shankLength);
    return s;
}

EstimatorPlan readEstimator(
    const Reader& p, std::string_view requested, bool byOperator, ExerciseMode mode)
{
    EstimatorPlan e;
    e.requested = std::string(requested);
    if (requested == "auto") {
        if (mode == ExerciseMode::Passive) {
            e.kind = PlannedEstimator::WindowLeastSquares;
            e.reason = "passive exercise: window least squares";
        } else {
            e.kind = PlannedEstimator::RecursiveLeastSquares;
            e.reason = "active exercise: recursive least squares weighs the leg while the patient "
                       "relaxes; the rest is the patient's effort";
        }
    } else if (requested == "wls") {
        e.kind = PlannedEstimator::WindowLeastSquares;
        e.reason = std::string(byOperator ? "the operator" : "the protocol") +
            " chose window least squares";
    } else if (requested == "rls") {
        e.kind = PlannedEstimator::RecursiveLeastSquares;
        e.reason = std::string(byOperator ? "the operator" : "the protocol") +
            " chose recursive least squares";
    } else {
        throw ProtocolPlanError(
            "estimator", "must be auto, wls or rls, not '" + std::string(requested) + "'");
    }
    const std::optional<Reader> settings = p.optionalObject("estimator_parameters");
    if (!settings) {
        return e;
    }
    if (const std::optional<Reader> w = settings->optionalObject("wls")) {
        e.wls.windowSize = w->count("S", e.wls.windowSize, 8, false);
        e.wls.errorThreshold = w->nonNegative("et", w->numberOr("et", e.wls.errorThreshold));
        e.wls.convergenceThreshold =
            w->nonNegative("ct", w->numberOr("ct", e.wls.convergenceThreshold));
        e.wls.conditionThreshold = w->numberOr("nt", e.wls.conditionThreshold);
        if (!(e.wls.conditionThreshold >= 1.0)) {
            w->fail("nt", "must be at least 1, not " + number(e.wls.conditionThreshold));
        }
        e.wls.velocityThreshold =
            w->nonNegative("qpt", w->numberOr("qpt", e.wls.velocityThreshold));
    }
    if (const std::optional<Reader> r = settings->optionalObject("rls")) {
        e.rls.forgettingFactor = r->numberOr("lambda", e.rls.forgettingFactor);
        if (!(e.rls.forgettingFactor > 0.0 && e.rls.forgettingFactor <= 1.0)) {
            r->fail("lambda", "must lie in (0, 1], not " + number(e.rls.forgettingFactor));
        }
        e.rls.varianceThreshold = r->nonNegative("vt", r->numberOr("vt", e.rls.varianceThreshold));
        e.rls.noiseVariance = r->positive("v", r->numberOr("v", e.rls.noiseVariance));
        e.rls.initialVariance = r->positive("sigma0", r->numberOr("sigma0", e.rls.initialVariance));
    }
    return e;
}

// Builds the trajectory; a builder's own check (one this reader does not repeat) names the whole
// parameters object.
template <typename Parameters, typename Builder>
Trajectory build(const Parameters& parameters, Builder builder)
{
    try {
        return builder(parameters);
    } catch (const std::invalid_argument& e) {
        throw ProtocolPlanError("parameters", e.what());
    }
}

std::optional<GuidancePlan> readGuidance(const Reader& p, const ProtocolPlan& plan)
{
    const bool guided = p.find("guidance_percent") != nullptr;
    if (!guided) {
        for (const char* name : {"corridor_half_width_m", "isokinetic_speed_m_s", "resistance_n"}) {
            if (p.find(name) != nullptr) {
                p.fail(name, "only with guidance_percent (a guided exercise)");
            }
        }
        return std::nullopt;
    }
    if (const char* why = whyNotGuided(plan)) {
        p.fail("guidance_percent", why);
    }
    GuidancePlan g;
    g.guidance =
        p.inRange("guidance_percent", p.requiredNumber("guidance_percent"), 0.0, 100.0, 1.0, "%") /
        100.0;
    g.corridorHalfWidth = p.inRange("corridor_half_width_m",
        p.numberOr("corridor_half_width_m", g.corridorHalfWidth), 0.003, 0.020, 1e-3, "mm");
    if (p.find("isokinetic_speed_m_s") != nullptr) {
        g.isokineticSpeed = p.inRange("isokinetic_speed_m_s",
            p.requiredNumber("isokinetic_speed_m_s"), 0.005, 0.050, 1e-3, "mm/s");
    }
    if (p.find("resistance_n") != nullptr) {
        g.resistanceN =
            p.inRange("resistance_n", p.requiredNumber("resistance_n"), 1.0, 50.0, 1.0, "N");
    }
    return g;
}

void readParameters(ProtocolPlan& plan, const json::Value& document, std::string_view estimator,
    std::string_view estimatorOverride)
{
    // The version's parameters as one JSON document: its members are named /parameters/...
    const Reader p(json::Node(document, "/parameters"));
    switch (plan.type) {
    case ProtocolType::FlexionExtension:
    case ProtocolType::FlexionExtensionWithRotations: {
        const FlexionExtensionParameters f = readFlexionExtension(
            p, plan.mode, plan.type == ProtocolType::FlexionExtensionWithRotations);
        plan.trajectory = build(f, flexionExtension);
        plan.parameters = f;
        break;
    }
    case ProtocolType::KneeRotation: {
        const KneeRotationParameters k = readKneeRotation(p, plan.mode);
        plan.trajectory = build(k, kneeRotation);
        plan.parameters = k;
        break;
    }
    case ProtocolType::AnkleRotation: {
        const AnkleRotationParameters a = readAnkleRotation(p, plan.mode);
        plan.trajectory = build(a, ankleRotation);
        plan.parameters = a;
        break;
    }
    case ProtocolType::Lachman: {
        const LachmanParameters l = readLachman(p, plan.mode);
        plan.trajectory = build(l, lachman);
        plan.parameters = l;
        break;
    }
    case ProtocolType::PivotShift: {
        const PivotShiftParameters s = readPivotShift(p, plan.mode);
        plan.trajectory = build(s, pivotShift);
        plan.parameters = s;
        break;
    }
    }
    plan.guidance = readGuidance(p, plan);
    const bool byOperator = !estimatorOverride.empty();
    plan.estimator =
        readEstimator(p, byOperator ? estimatorOverride : estimator, byOperator, plan.mode);
}

} // namespace

const char* whyNotGuided(const ProtocolPlan& plan) noexcept
{
    if (plan.mode != ExerciseMode::Active) {
        return "only an active exercise is guided (the patient leads)";
    }
    if (plan.type == ProtocolType::Lachman || plan.type == ProtocolType::PivotShift) {
        return "a clinical test moves the knee itself; it is not guided";
    }
    return nullptr;
}

ProtocolType protocolTypeFromExercise(std::string_view exercise)
{
    if (exercise == "flexion-extension") {
        return ProtocolType::FlexionExtension;
    }
    if (exercise == "flexion-extension-rotations") {
        return ProtocolType::FlexionExtensionWithRotations;
    }
    if (exercise == "tibial-rotation") {
        return ProtocolType::KneeRotation;
    }
    if (exercise == "ankle-rotation") {
        return ProtocolType::AnkleRotation;
    }
    if (exercise == "lachman") {
        return ProtocolType::Lachman;
    }
    if (exercise == "pivot-shift") {
        return ProtocolType::PivotShift;
    }
    throw ProtocolPlanError("exercise",
        "unknown exercise '" + std::string(exercise) +
            "' (flexion-extension, flexion-extension-rotations, tibial-rotation, "
            "ankle-rotation, lachman, pivot-shift)");
}

const char* exerciseName(ProtocolType type) noexcept
{
    switch (type) {
    case ProtocolType::FlexionExtension:
        return "flexion-extension";
    case ProtocolType::FlexionExtensionWithRotations:
        return "flexion-extension-rotations";
    case ProtocolType::KneeRotation:
        return "tibial-rotation";
    case ProtocolType::AnkleRotation:
        return "ankle-rotation";
    case ProtocolType::Lachman:
        return "lachman";
    case ProtocolType::PivotShift:
        return "pivot-shift";
    }
    return "flexion-extension";
}

ProtocolPlan planProtocol(std::string_view exercise, std::string_view mode,
    std::string_view estimator, std::string_view parametersJson, std::string_view estimatorOverride)
{
    ProtocolPlan plan;
    plan.type = protocolTypeFromExercise(exercise);
    if (mode == "passive") {
        plan.mode = ExerciseMode::Passive;
    } else if (mode == "active") {
        plan.mode = ExerciseMode::Active;
    } else {
        throw ProtocolPlanError(
            "mode", "must be passive or active, not '" + std::string(mode) + "'");
    }
    json::Value document;
    try {
        document = json::parse(parametersJson);
    } catch (const json::ParseError& e) {
        throw ProtocolPlanError("parameters",
            "not valid JSON at line " + std::to_string(e.line()) + ", column " +
                std::to_string(e.column()) + ": " + e.problem());
    }
    if (!document.isObject()) {
        throw ProtocolPlanError(
            "parameters", "must be an object, not " + std::string(json::typeName(document.type())));
    }
    try {
        readParameters(plan, document, estimator, estimatorOverride);
    } catch (const json::SchemaError& e) {
        throw ProtocolPlanError(e.path(), e.problem());
    }
    return plan;
}

ProtocolPlan planProtocol(
    const clinical::ProtocolVersion& version, std::string_view estimatorOverride)
{
    return planProtocol(
        version.exercise, version.mode, version.estimator, version.parameters, estimatorOverride);
}

} // namespace genu::trajectory
