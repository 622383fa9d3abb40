#include "core/clinical/recorded_guidance.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

std::optional<RecordedGuidance> recordedGuidance(std::string_view summaryJson) noexcept
{
    try {
        const json::Value v = json::parse(summaryJson);
        const json::Value* g = v.isObject() ? v.find("guidance") : nullptr;
        if (g == nullptr || !g->isObject()) {
            return std::nullopt;
        }
        const json::Value* initial = g->find("initial_percent");
        const json::Value* final = g->find("final_percent");
        const json::Value* corridor = g->find("corridor_half_width_mm");
        if (initial == nullptr || final == nullptr || corridor == nullptr || !initial->isNumber() ||
            !final->isNumber() || !corridor->isNumber()) {
            return std::nullopt;
        }
        return RecordedGuidance{initial->asNumber(), final->asNumber(), corridor->asNumber()};
    } catch (...) {
        return std::nullopt;
    }
}

} // namespace genu::clinical
