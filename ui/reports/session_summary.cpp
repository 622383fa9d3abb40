#include "ui/reports/session_summary.hpp"

#include "core/clinical/recorded_leg_mass.hpp"
#include "core/json/json_value.hpp"
#include "core/metrics/tracking_metrics.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>

namespace genu::ui {

namespace {

std::optional<int> recordedRepetitions(const std::string& summaryJson)
{
    if (summaryJson.empty()) {
        return std::nullopt;
    }
    // A malformed summary reads as one without the count.
    const std::optional<json::Value> summary = json::tryParse(summaryJson);
    for (const char* key : {"repetitions", "completed_repetitions"}) {
        const json::Value* v = summary ? summary->find(key) : nullptr;
        if (v != nullptr && v->isNumber()) {
            // A count that is not a whole number in int's range reads as 0.
            const double n = v->asNumber();
            const bool whole = n == std::trunc(n) && n >= std::numeric_limits<int>::min() &&
                n <= std::numeric_limits<int>::max();
            return whole ? static_cast<int>(n) : 0;
        }
    }
    return std::nullopt;
}

} // namespace

QString legMassText(const SessionSummary& s)
{
    // Literal contexts, so that lupdate files these under the context they are looked up in.
    const auto translated = [](const char* text) {
        return QCoreApplication::translate("genu::ui::SessionSummary", text);
    };
    const auto kg = [](double v) { return QString::number(v, 'f', 2); };
    if (!s.legMassKg) {
        return s.legMassWeighed
            ? translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "not measured: %1"))
                  .arg(QString::fromStdString(s.legMassNote))
            : translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "not measured"));
    }
    const QString value = s.legMassBandKg
        ? translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "%1 kg +- %2 kg (95 %)"))
              .arg(kg(*s.legMassKg), kg(*s.legMassBandKg))
        : translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "%1 kg")).arg(kg(*s.legMassKg));
    return s.legMassWeighed
        ? translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "%1, weighed in %2"))
              .arg(value, QString::fromStdString(s.legMassNote))
        : translated(QT_TRANSLATE_NOOP("genu::ui::SessionSummary", "%1 (last estimate)"))
              .arg(value);
}

QString effortText(const SessionSummary& summary)
{
    if (!summary.effort.recorded) {
        return {};
    }
    if (!summary.effort.values) {
        return QCoreApplication::translate("genu::ui::SessionSummary", "not measured");
    }
    const clinical::RecordedEffortValues& e = *summary.effort.values;
    return QCoreApplication::translate("genu::ui::SessionSummary",
        "helping up to %1 N, resisting up to %2 N, work %3 J (band +- %4 N)")
        .arg(QString::number(e.peakAssistingN, 'f', 1), QString::number(e.peakResistingN, 'f', 1),
            QString::number(e.workJ, 'f', 2), QString::number(e.bandN, 'f', 1));
}

QString guidanceText(const SessionSummary& summary)
{
    if (!summary.guidance) {
        return {};
    }
    const clinical::RecordedGuidance& g = *summary.guidance;
    return QCoreApplication::translate(
        "genu::ui::SessionSummary", "%1 % at the start, %2 % at the end (corridor +- %3 mm)")
        .arg(QString::number(g.initialPercent, 'f', 0), QString::number(g.finalPercent, 'f', 0),
            QString::number(g.corridorHalfWidthMm, 'f', 0));
}

QString isokineticText(const SessionSummary& summary)
{
    if (!summary.isokinetic.recorded) {
        return {};
    }
    if (!summary.isokinetic.values) {
        return QCoreApplication::translate("genu::ui::SessionSummary",
            "not measured: the patient never pressed for the set speed");
    }
    const clinical::RecordedIsokineticValues& k = *summary.isokinetic.values;
    return QCoreApplication::translate(
        "genu::ui::SessionSummary", "set %1 mm/s: held at %2 mm/s for %3 s, peak %4 N")
        .arg(QString::number(k.setSpeedMmS, 'f', 0), QString::number(k.meanSpeedMmS, 'f', 1),
            QString::number(k.loadRangeS, 'f', 1), QString::number(k.peakN, 'f', 1));
}

SessionSummary summariseSession(const clinical::SessionRecord& session,
    std::span<const clinical::SessionEvent> events, std::span<const telemetry::Sample> samples,
    const clinical::LegMassScale& scale)
{
    SessionSummary out;
    out.repetitions = recordedRepetitions(session.summary);
    out.effort = clinical::recordedEffort(session.summary);
    out.guidance = clinical::recordedGuidance(session.summary);
    out.isokinetic = clinical::recordedIsokinetic(session.summary);
    for (const clinical::SessionEvent& e : events) {
        if (e.kind == clinical::EventKind::Alarm) {
            ++out.alarms;
            out.highAlarms += clinical::isHighAlarm(e) ? 1 : 0;
        }
    }
    if (samples.empty()) {
        return out;
    }
    out.samples = samples.size();
    out.durationS = samples.back().t - samples.front().t;
    std::array<metrics::SignalStatistics, 4> error;
    std::array<metrics::VariationStatistics, 4> action;
    std::array<metrics::SignalStatistics, 4> stageError;
    auto closeStage = [&] {
        StageSummary& s = out.stages.back();
        for (std::size_t j = 0; j < 4; ++j) {
            s.maeMm[j] = 1000.0 * stageError[j].meanAbsolute();
        }
        stageError = {};
    };
    for (const telemetry::Sample& sample : samples) {
        if (out.stages.empty() || out.stages.back().stage != sample.stage) {
            if (!out.stages.empty()) {
                closeStage();
            }
            out.stages.push_back({sample.stage, sample.t, sample.t, 0, {}});
        }
        StageSummary& stage = out.stages.back();
        stage.to = sample.t;
        ++stage.samples;
        for (std::size_t j = 0; j < 4; ++j) {
            error[j].add(sample.e[j]);
            stageError[j].add(sample.e[j]);
            action[j].add(sample.tau[j]);
            out.peakForceN[j] = std::max(out.peakForceN[j], std::abs(sample.tau[j]));
        }
        out.saturatedSamples += (sample.flags & telemetry::kFlagSaturated) != 0 ? 1 : 0;
    }
    closeStage();
    for (std::size_t j = 0; j < 4; ++j) {
        out.maeMm[j] = 1000.0 * error[j].meanAbsolute();
        out.stdMm[j] = 1000.0 * error[j].standardDeviation();
        out.rvN[j] = action[j].relativeVariation();
    }
    const clinical::RecordedLegMass recorded = clinical::recordedLegMass(session.summary);
    if (recorded.weighed) {
        out.legMassWeighed = true;
        out.legMassKg = recorded.massKg;
        out.legMassBandKg = recorded.bandKg;
        out.legMassNote = recorded.massKg ? recorded.source : recorded.reason;
        return out;
    }
    const telemetry::Sample& last = samples.back();
    if (last.estimatedCount > 0 && last.sigma[0] > 0.0) {
        out.legMassKg = scale.kilograms(last.thetaHat[0]);
        out.legMassBandKg = 1.96 * scale.kilogramsSigma(last.sigma[0]);
    }
    return out;
}

} // namespace genu::ui
