#include "ui/patients/session_trends.hpp"

#include "core/clinical/motion_metrics.hpp"
#include "core/json/json_value.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace genu::ui {

namespace {

// The finite number at KEY of OBJECT (nullptr or not an object: none), times SCALE.
std::optional<double> numberAt(const json::Value* object, const char* key, double scale)
{
    const json::Value* v = object != nullptr ? object->find(key) : nullptr;
    if (v == nullptr || !v->isNumber() || !std::isfinite(v->asNumber())) {
        return std::nullopt;
    }
    return v->asNumber() * scale;
}

// A number, or the largest of an array of numbers.
std::optional<double> largest(const json::Value* v)
{
    if (v == nullptr) {
        return std::nullopt;
    }
    if (v->isNumber()) {
        return v->asNumber();
    }
    std::optional<double> out;
    if (v->isArray()) {
        for (const json::Value& e : v->asArray()) {
            if (e.isNumber() && std::isfinite(e.asNumber())) {
                out = std::max(out.value_or(e.asNumber()), e.asNumber());
            }
        }
    }
    return out;
}

QDateTime parseTime(const std::string& text)
{
    QDateTime t = QDateTime::fromString(QString::fromStdString(text), Qt::ISODateWithMs);
    if (!t.isValid()) {
        t = QDateTime::fromString(QString::fromStdString(text), Qt::ISODate);
    }
    if (t.isValid() && t.timeSpec() == Qt::LocalTime &&
        !QString::fromStdString(text).endsWith(QLatin1Char('Z'))) {
        t.setTimeSpec(Qt::UTC);
    }
    return t;
}

} // namespace

SessionTrendPoint trendPointOf(const clinical::SessionRecord& session)
{
    constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
    SessionTrendPoint p;
    p.sessionId = session.id;
    p.startedAt = parseTime(session.startedAt);
    p.legMassKg = session.legMassKg;
    // A malformed summary reads as an empty one.
    const std::optional<json::Value> summary = json::tryParse(session.summary);
    if (!summary || !summary->isObject() || summary->asObject().empty()) {
        return p;
    }
    const json::Value* overall = summary->find("overall");
    const json::Value* overallMae = overall != nullptr ? overall->find("mae_mm") : nullptr;
    p.trackingErrorMm =
        largest(overallMae != nullptr ? overallMae : summary->find("tracking_mae_mm"));
    const json::Value* range = summary->find("range_of_motion");
    p.rangeXMm = numberAt(range, "x_m", 1000.0);
    p.rangeZMm = numberAt(range, "z_m", 1000.0);
    p.rangeThetaDeg = numberAt(range, "theta_rad", kDegreesPerRadian);
    p.rangePsiDeg = numberAt(range, "psi_rad", kDegreesPerRadian);
    const json::Value* effort = summary->find("effort");
    if (effort != nullptr && effort->isObject()) {
        p.effortResistingN = numberAt(effort, "peak_resisting_n", 1.0);
        p.effortAssistingN = numberAt(effort, "peak_assisting_n", 1.0);
    }
    const json::Value* isokinetic = summary->find("isokinetic");
    if (isokinetic != nullptr && isokinetic->isObject()) {
        p.isokineticPeakN = numberAt(isokinetic, "peak_n", 1.0);
        p.isokineticSpeedMmS = numberAt(isokinetic, "set_speed_mm_s", 1.0);
    }
    p.lachmanMm = numberAt(summary->find("lachman"), "displacement_m", 1000.0);
    const json::Value* exercise = summary->find("exercise");
    p.lachman = exercise != nullptr && exercise->isString() && exercise->asString() == "lachman";
    return p;
}

bool hasRange(const SessionTrendPoint& point) noexcept
{
    return point.rangeXMm || point.rangeZMm || point.rangeThetaDeg || point.rangePsiDeg;
}

bool needsSamples(const SessionTrendPoint& point) noexcept
{
    return !hasRange(point) || (point.lachman && !point.lachmanMm);
}

void measure(SessionTrendPoint& point, std::span<const telemetry::Sample> samples)
{
    // The definitions the session runner stores in newer summaries
    // (core/clinical/motion_metrics.hpp).
    const clinical::MotionMetrics motion = clinical::motionMetricsOf(samples);
    const std::optional<std::array<double, 4>> range = motion.rangeOfMotion();
    if (!hasRange(point) && range) {
        constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
        point.rangeXMm = (*range)[0] * 1000.0;
        point.rangeZMm = (*range)[1] * 1000.0;
        point.rangeThetaDeg = (*range)[2] * kDegreesPerRadian;
        point.rangePsiDeg = (*range)[3] * kDegreesPerRadian;
    }
    const std::optional<double> displacement = motion.lachmanDisplacement();
    if (point.lachman && !point.lachmanMm && displacement) {
        point.lachmanMm = *displacement * 1000.0;
    }
}

std::vector<SessionTrendPoint> trendOf(const std::vector<clinical::SessionRecord>& sessions)
{
    std::vector<SessionTrendPoint> out;
    for (const clinical::SessionRecord& s : sessions) {
        SessionTrendPoint p = trendPointOf(s);
        if (p.startedAt.isValid()) {
            out.push_back(std::move(p));
        }
    }
    std::sort(out.begin(), out.end(), [](const SessionTrendPoint& a, const SessionTrendPoint& b) {
        return a.startedAt < b.startedAt ||
            (a.startedAt == b.startedAt && a.sessionId < b.sessionId);
    });
    return out;
}

} // namespace genu::ui
