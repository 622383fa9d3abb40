#include "ui/patients/session_trends.hpp"

#include "core/clinical/motion_metrics.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace genu::ui {

namespace {

std::optional<double> numberAt(const QJsonObject& object, const char* key, double scale)
{
    const QJsonValue v = object.value(QLatin1String(key));
    if (!v.isDouble() || !std::isfinite(v.toDouble())) {
        return std::nullopt;
    }
    return v.toDouble() * scale;
}

// A number, or the largest of an array of numbers.
std::optional<double> largest(const QJsonValue& v)
{
    if (v.isDouble()) {
        return v.toDouble();
    }
    std::optional<double> out;
    for (const QJsonValue& e : v.toArray()) {
        if (e.isDouble() && std::isfinite(e.toDouble())) {
            out = std::max(out.value_or(e.toDouble()), e.toDouble());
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
    const QJsonObject summary =
        QJsonDocument::fromJson(QByteArray::fromStdString(session.summary)).object();
    if (summary.isEmpty()) {
        return p;
    }
    const QJsonValue overall =
        summary.value(QLatin1String("overall")).toObject().value(QLatin1String("mae_mm"));
    p.trackingErrorMm =
        largest(overall.isUndefined() ? summary.value(QLatin1String("tracking_mae_mm")) : overall);
    const QJsonObject range = summary.value(QLatin1String("range_of_motion")).toObject();
    p.rangeXMm = numberAt(range, "x_m", 1000.0);
    p.rangeZMm = numberAt(range, "z_m", 1000.0);
    p.rangeThetaDeg = numberAt(range, "theta_rad", kDegreesPerRadian);
    p.rangePsiDeg = numberAt(range, "psi_rad", kDegreesPerRadian);
    p.lachmanMm =
        numberAt(summary.value(QLatin1String("lachman")).toObject(), "displacement_m", 1000.0);
    p.lachman = summary.value(QLatin1String("exercise")).toString() == QLatin1String("lachman");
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
