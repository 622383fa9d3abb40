#include "core/trajectory/protocols.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace genu::trajectory {

namespace {

using std::numbers::pi;

[[noreturn]] void reject(const std::string& protocol, const std::string& problem)
{
    throw std::invalid_argument(protocol + ": " + problem);
}

void requireFinitePositive(const std::string& protocol, const char* name, double value)
{
    if (!(value > 0.0) || !std::isfinite(value)) {
        reject(protocol, std::string(name) + " must be positive");
    }
}

void requireRange(const std::string& protocol, const char* name, double value, double low,
    double high, double unit, const char* unitName)
{
    if (!(value >= low && value <= high)) {
        reject(protocol,
            std::string(name) + " must lie in [" + std::to_string(low / unit) + ", " +
                std::to_string(high / unit) + "] " + unitName + ", not " +
                std::to_string(value / unit));
    }
}

void checkCommon(const std::string& protocol, const ProtocolCommon& c)
{
    requireFinitePositive(protocol, "the linear speed", c.speed.linear);
    requireFinitePositive(protocol, "the angular speed", c.speed.angular);
    if (!c.highSpeedConfirmed &&
        (c.speed.linear > kClinicalLinearSpeed * (1.0 + 1e-12) ||
            c.speed.angular > kClinicalAngularSpeed * (1.0 + 1e-12))) {
        reject(protocol,
            "speeds above 20 mm/s or 2 deg/s need an explicit confirmation (highSpeedConfirmed)");
    }
    if (c.repetitions < 1) {
        reject(protocol, "at least one repetition is needed");
    }
    if (!(c.holdAtEnds >= 0.0) || !std::isfinite(c.holdAtEnds)) {
        reject(protocol, "the hold at the ends must be non-negative");
    }
    if (c.warmUpRepetitions < 0) {
        reject(protocol, "the warm-up repetitions must be non-negative");
    }
    if (!(c.warmUpAmplitude > 0.0 && c.warmUpAmplitude <= 1.0)) {
        reject(protocol, "the warm-up amplitude must be a fraction in (0, 1]");
    }
}

// A there-and-back repetition between rest points: centre -> first -> second -> centre, holding at
// first and second.
void appendSwing(Trajectory& t, const Pose& centre, const Pose& first, const Pose& second,
    const ProtocolCommon& c, int stage, int repetition)
{
    t.appendMove(PathSegment::line(centre, first), c.speed, stage, repetition);
    t.appendHold(c.holdAtEnds, stage, repetition);
    t.appendMove(PathSegment::line(first, second), c.speed, stage, repetition);
    t.appendHold(c.holdAtEnds, stage, repetition);
    t.appendMove(PathSegment::line(second, centre), c.speed, stage, repetition);
}

// Runs the warm-up (stage 0, scaled amplitude) and the exercise (stage 1) of a swing about centre
// along direction offsets toward first and second.
void appendSwings(Trajectory& t, const Pose& centre, const Pose& toFirst, const Pose& toSecond,
    const ProtocolCommon& c)
{
    for (int r = 0; r < c.warmUpRepetitions; ++r) {
        appendSwing(t, centre, centre + c.warmUpAmplitude * toFirst,
            centre + c.warmUpAmplitude * toSecond, c, 0, r);
    }
    for (int r = 0; r < c.repetitions; ++r) {
        appendSwing(t, centre, centre + toFirst, centre + toSecond, c, 1, r);
    }
}

KneeArc kneeArcAt(const KneeArcParameters& a, double phiStart, double phiEnd, double psiStart,
    double psiEnd, double offsetStart, double offsetEnd)
{
    KneeArc k;
    k.kneeX = a.kneeX;
    k.kneeZ = a.kneeZ;
    k.shankLength = a.shankLength;
    k.theta0 = a.theta0;
    k.phiStart = phiStart;
    k.phiEnd = phiEnd;
    k.psiStart = psiStart;
    k.psiEnd = psiEnd;
    k.anteriorStart = offsetStart;
    k.anteriorEnd = offsetEnd;
    return k;
}

void checkArc(const std::string& protocol, const KneeArcParameters& a)
{
    requireFinitePositive(protocol, "the shank length L", a.shankLength);
    if (!std::isfinite(a.kneeX) || !std::isfinite(a.kneeZ) || !std::isfinite(a.theta0)) {
        reject(protocol, "the knee arc needs finite K and theta0");
    }
}

} // namespace

FlexionExtensionParameters flexionExtensionWithRotationsDefaults()
{
    FlexionExtensionParameters p;
    p.thetaFollowing = 12.0 * kDegree;
    p.psiFollowing = 8.0 * kDegree;
    return p;
}

Trajectory flexionExtension(const FlexionExtensionParameters& p)
{
    const std::string name = "flexion-extension";
    checkCommon(name, p.common);
    requireFinitePositive(name, "the x semi-axis", p.semiAxisX);
    requireFinitePositive(name, "the z semi-axis", p.semiAxisZ);
    if (!std::isfinite(p.centreX + p.centreZ + p.thetaCentre + p.thetaFollowing + p.psiCentre +
            p.psiFollowing)) {
        reject(name, "the centre and the following angles must be finite");
    }
    EllipseArc base;
    base.centreX = p.centreX;
    base.centreZ = p.centreZ;
    base.semiAxisX = p.semiAxisX;
    base.semiAxisZ = p.semiAxisZ;
    base.thetaCentre = p.thetaCentre;
    base.thetaAmplitude = p.thetaFollowing;
    base.psiCentre = p.psiCentre;
    base.psiAmplitude = p.psiFollowing;
    auto arc = [&](double from, double to) {
        EllipseArc e = base;
        e.angleStart = from;
        e.angleEnd = to;
        return PathSegment::ellipse(e);
    };
    // Angle 3 pi / 2 is the bottom of the ellipse; pi its rear end, 2 pi its front end.
    const double bottom = 1.5 * pi;
    Trajectory t;
    auto repetition = [&](double span, int stage, int r) {
        t.appendMove(arc(bottom, bottom - span), p.common.speed, stage, r);
        t.appendHold(p.common.holdAtEnds, stage, r);
        t.appendMove(arc(bottom - span, bottom + span), p.common.speed, stage, r);
        t.appendHold(p.common.holdAtEnds, stage, r);
        t.appendMove(arc(bottom + span, bottom), p.common.speed, stage, r);
    };
    for (int r = 0; r < p.common.warmUpRepetitions; ++r) {
        repetition(0.5 * pi * p.common.warmUpAmplitude, 0, r);
    }
    for (int r = 0; r < p.common.repetitions; ++r) {
        repetition(0.5 * pi, 1, r);
    }
    return t;
}

Trajectory kneeRotation(const KneeRotationParameters& p)
{
    const std::string name = "knee-rotation";
    checkCommon(name, p.common);
    requireFinitePositive(name, "the internal rotation", p.internalRotation);
    requireFinitePositive(name, "the external rotation", p.externalRotation);
    const Pose centre(p.x, p.z, p.theta, p.psiCentre);
    if (!centre.allFinite()) {
        reject(name, "the pose must be finite");
    }
    Trajectory t;
    appendSwings(t, centre, Pose(0.0, 0.0, 0.0, -p.internalRotation),
        Pose(0.0, 0.0, 0.0, p.externalRotation), p.common);
    return t;
}

Trajectory ankleRotation(const AnkleRotationParameters& p)
{
    const std::string name = "ankle-rotation";
    checkCommon(name, p.common);
    requireFinitePositive(name, "the dorsal flexion", p.dorsalFlexion);
    requireFinitePositive(name, "the plantar flexion", p.plantarFlexion);
    const Pose centre(p.x, p.z, p.thetaCentre, p.psi);
    if (!centre.allFinite()) {
        reject(name, "the pose must be finite");
    }
    Trajectory t;
    appendSwings(t, centre, Pose(0.0, 0.0, p.dorsalFlexion, 0.0),
        Pose(0.0, 0.0, -p.plantarFlexion, 0.0), p.common);
    return t;
}

Trajectory lachman(const LachmanParameters& p)
{
    const std::string name = "lachman";
    checkCommon(name, p.common);
    checkArc(name, p.arc);
    requireRange(
        name, "the knee flexion", p.flexion, 20.0 * kDegree, 30.0 * kDegree, kDegree, "deg");
    requireRange(name, "the anterior translation", p.translation, 0.003, 0.010, 1e-3, "mm");
    requireRange(name, "the translation speed", p.translationSpeed, 0.002, 0.005, 1e-3, "mm/s");
    if (!(p.holdAtTranslation >= 0.0) || !std::isfinite(p.holdAtTranslation)) {
        reject(name, "the hold at the translation must be non-negative");
    }
    const SpeedLimits translationSpeed{p.translationSpeed, p.common.speed.angular};
    Trajectory t;
    for (int r = 0; r < p.common.repetitions; ++r) {
        t.appendMove(PathSegment::kneeArc(
                         kneeArcAt(p.arc, p.flexion, p.flexion, 0.0, 0.0, 0.0, p.translation)),
            translationSpeed, 1, r);
        t.appendHold(p.holdAtTranslation, 1, r);
        t.appendMove(PathSegment::kneeArc(
                         kneeArcAt(p.arc, p.flexion, p.flexion, 0.0, 0.0, p.translation, 0.0)),
            translationSpeed, 1, r);
        t.appendHold(p.common.holdAtEnds, 1, r);
    }
    return t;
}

Trajectory pivotShift(const PivotShiftParameters& p)
{
    const std::string name = "pivot-shift";
    checkCommon(name, p.common);
    checkArc(name, p.arc);
    if (p.common.speed.angular > kClinicalAngularSpeed * (1.0 + 1e-12)) {
        reject(name, "the knee flexes at 2 deg/s at most");
    }
    requireRange(
        name, "the internal rotation", p.internalRotation, 0.0, 20.0 * kDegree, kDegree, "deg");
    requireRange(name, "the anterior offset", p.anteriorOffset, 0.003, 0.005, 1e-3, "mm");
    if (!(p.flexionEnd > p.flexionStart) || !std::isfinite(p.flexionStart) ||
        !std::isfinite(p.flexionEnd)) {
        reject(name, "the flexion must increase from its start to its end");
    }
    const double psi = -p.internalRotation;
    const double d = p.anteriorOffset;
    Trajectory t;
    t.appendMove(
        PathSegment::kneeArc(kneeArcAt(p.arc, p.flexionStart, p.flexionStart, 0.0, psi, 0.0, d)),
        p.common.speed, 0, 0);
    for (int r = 0; r < p.common.repetitions; ++r) {
        t.appendMove(
            PathSegment::kneeArc(kneeArcAt(p.arc, p.flexionStart, p.flexionEnd, psi, psi, d, d)),
            p.common.speed, 1, r);
        t.appendHold(p.common.holdAtEnds, 1, r);
        t.appendMove(
            PathSegment::kneeArc(kneeArcAt(p.arc, p.flexionEnd, p.flexionStart, psi, psi, d, d)),
            p.common.speed, 1, r);
        t.appendHold(p.common.holdAtEnds, 1, r);
    }
    t.appendMove(
        PathSegment::kneeArc(kneeArcAt(p.arc, p.flexionStart, p.flexionStart, psi, 0.0, d, 0.0)),
        p.common.speed, 2, 0);
    return t;
}

std::vector<ProtocolTemplate> protocolTemplates()
{
    std::vector<ProtocolTemplate> templates;
    templates.push_back(
        {ProtocolType::FlexionExtension, "flexion-extension", flexionExtension({})});
    templates.push_back(
        {ProtocolType::FlexionExtensionWithRotations, "flexion-extension-with-rotations",
            flexionExtension(flexionExtensionWithRotationsDefaults())});
    templates.push_back({ProtocolType::KneeRotation, "knee-rotation", kneeRotation({})});
    templates.push_back({ProtocolType::AnkleRotation, "ankle-rotation", ankleRotation({})});
    templates.push_back({ProtocolType::Lachman, "lachman", lachman({})});
    templates.push_back({ProtocolType::PivotShift, "pivot-shift", pivotShift({})});
    return templates;
}

PayloadChange payloadAt(const std::vector<PayloadChange>& payloads, double t) noexcept
{
    PayloadChange current;
    for (const PayloadChange& change : payloads) {
        if (change.time <= t) {
            current = change;
        }
    }
    return current;
}

Scenario paperExperiment(const PaperExperimentParameters& p)
{
    const std::string name = "paper-payload-experiment";
    requireFinitePositive(name, "the knee period", p.kneePeriod);
    requireFinitePositive(name, "the exercise duration", p.exerciseDuration);
    requireFinitePositive(name, "the hold duration", p.holdDuration);
    if (!(p.firstPayload >= 0.0) || !(p.secondPayload >= 0.0)) {
        reject(name, "payload masses must be non-negative");
    }
    Sinusoid motion;
    motion.centre = p.centre;
    motion.amplitude = p.amplitude;
    const double knee = 2.0 * pi / p.kneePeriod;
    // Two hip flexions (z, psi) per knee flexion-extension (x, theta).
    motion.angularFrequency = Pose(knee, 2.0 * knee, knee, 2.0 * knee);
    motion.envelopeRamp = p.envelopeRamp;
    const PathSegment exercise = PathSegment::sinusoid(motion, p.exerciseDuration);

    Scenario scenario;
    scenario.name = name;
    scenario.trajectory.appendTimed(exercise, p.exerciseDuration, 1, 0);
    const std::array<double, 4> masses{p.firstPayload, 0.0, p.secondPayload, 0.0};
    for (int stage = 2; stage <= 5; ++stage) {
        const double changeTime = scenario.trajectory.duration();
        scenario.payloads.push_back(
            {changeTime, masses[static_cast<std::size_t>(stage - 2)], p.payloadCentreOfMass});
        scenario.trajectory.appendHold(p.holdDuration, stage, 0);
        scenario.trajectory.appendTimed(exercise, p.exerciseDuration, stage, 0);
    }
    return scenario;
}

} // namespace genu::trajectory
