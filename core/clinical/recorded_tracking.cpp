#include "core/clinical/recorded_tracking.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

namespace {

std::optional<std::array<double, 4>> fourNumbers(const json::Value* v)
{
    if (v == nullptr || !v->isArray() || v->asArray().size() != 4) {
        return std::nullopt;
    }
    std::array<double, 4> out{};
    for (std::size_t i = 0; i < 4; ++i) {
        const json::Value& x = v->asArray()[i];
        if (!x.isNumber()) {
            return std::nullopt;
        }
        out[i] = x.asNumber();
    }
    return out;
}

} // namespace

std::optional<RecordedTracking> recordedTracking(std::string_view summaryJson) noexcept
{
    try {
        const json::Value v = json::parse(summaryJson);
        const json::Value* overall = v.find("overall");
        if (overall == nullptr) {
            return std::nullopt;
        }
        const std::optional<std::array<double, 4>> mae = fourNumbers(overall->find("mae_mm"));
        if (!mae) {
            return std::nullopt;
        }
        RecordedTracking r;
        r.maeMm = *mae;
        r.peakForceN = fourNumbers(overall->find("peak_force_n"));
        return r;
    } catch (...) {
        return std::nullopt;
    }
}

} // namespace genu::clinical
