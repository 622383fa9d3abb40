#include "core/clinical/recorded_effort.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

namespace {

double numberOr(const json::Value& v, std::string_view key, double otherwise)
{
    const json::Value* n = v.find(key);
    return n != nullptr && n->isNumber() ? n->asNumber() : otherwise;
}

} // namespace

RecordedEffort recordedEffort(std::string_view summaryJson) noexcept
{
    RecordedEffort r;
    try {
        const json::Value v = json::parse(summaryJson);
        const json::Value* e = v.isObject() ? v.find("effort") : nullptr;
        if (e == nullptr) {
            return r;
        }
        r.recorded = true;
        if (!e->isObject()) {
            return r;
        }
        RecordedEffortValues values;
        values.peakAssistingN = numberOr(*e, "peak_assisting_n", 0.0);
        values.peakResistingN = numberOr(*e, "peak_resisting_n", 0.0);
        values.workJ = numberOr(*e, "work_j", 0.0);
        values.bandN = numberOr(*e, "band_n", 0.0);
        if (const json::Value* reps = e->find("repetitions"); reps != nullptr && reps->isArray()) {
            for (const json::Value& rep : reps->asArray()) {
                if (!rep.isObject()) {
                    continue;
                }
                values.repetitions.push_back({static_cast<int>(numberOr(rep, "index", 0.0)),
                    numberOr(rep, "peak_assisting_n", 0.0), numberOr(rep, "peak_resisting_n", 0.0),
                    numberOr(rep, "work_j", 0.0)});
            }
        }
        r.values = std::move(values);
    } catch (...) {
        return RecordedEffort{};
    }
    return r;
}

} // namespace genu::clinical
