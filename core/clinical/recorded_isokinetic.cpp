#include "core/clinical/recorded_isokinetic.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

RecordedIsokinetic recordedIsokinetic(std::string_view summaryJson) noexcept
{
    RecordedIsokinetic r;
    try {
        const json::Value v = json::parse(summaryJson);
        const json::Value* k = v.isObject() ? v.find("isokinetic") : nullptr;
        if (k == nullptr) {
            return r;
        }
        r.recorded = true;
        if (!k->isObject()) {
            return r;
        }
        RecordedIsokineticValues values;
        values.setSpeedMmS = k->numberOr("set_speed_mm_s", 0.0);
        values.loadRangeTicks = k->numberOr("load_range_ticks", 0.0);
        values.loadRangeS = k->numberOr("load_range_s", 0.0);
        values.meanSpeedMmS = k->numberOr("mean_speed_mm_s", 0.0);
        values.peakN = k->numberOr("peak_n", 0.0);
        if (const json::Value* reps = k->find("repetitions"); reps != nullptr && reps->isArray()) {
            for (const json::Value& rep : reps->asArray()) {
                if (!rep.isObject()) {
                    continue;
                }
                values.repetitions.push_back({static_cast<int>(rep.numberOr("index", 0.0)),
                    rep.numberOr("load_range_ticks", 0.0), rep.numberOr("mean_speed_mm_s", 0.0),
                    rep.numberOr("peak_n", 0.0), rep.numberOr("peak_path_time_s", 0.0),
                    rep.numberOr("work_j", 0.0)});
            }
        }
        r.values = std::move(values);
    } catch (...) {
        return RecordedIsokinetic{};
    }
    return r;
}

} // namespace genu::clinical
