#include "core/clinical/recorded_effort.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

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
        values.peakAssistingN = e->numberOr("peak_assisting_n", 0.0);
        values.peakResistingN = e->numberOr("peak_resisting_n", 0.0);
        values.workJ = e->numberOr("work_j", 0.0);
        values.bandN = e->numberOr("band_n", 0.0);
        if (const json::Value* reps = e->find("repetitions"); reps != nullptr && reps->isArray()) {
            for (const json::Value& rep : reps->asArray()) {
                if (!rep.isObject()) {
                    continue;
                }
                values.repetitions.push_back({static_cast<int>(rep.numberOr("index", 0.0)),
                    rep.numberOr("peak_assisting_n", 0.0), rep.numberOr("peak_resisting_n", 0.0),
                    rep.numberOr("work_j", 0.0)});
            }
        }
        r.values = std::move(values);
    } catch (...) {
        return RecordedEffort{};
    }
    return r;
}

} // namespace genu::clinical
