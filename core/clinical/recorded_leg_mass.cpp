#include "core/clinical/recorded_leg_mass.hpp"

#include "core/json/json_value.hpp"

namespace genu::clinical {

namespace {

std::optional<double> number(const json::Value& v, std::string_view key)
{
    const json::Value* n = v.find(key);
    return n != nullptr && n->isNumber() ? std::optional<double>(n->asNumber()) : std::nullopt;
}

std::string text(const json::Value& v, std::string_view key)
{
    const json::Value* s = v.find(key);
    return s != nullptr && s->isString() ? s->asString() : std::string();
}

} // namespace

RecordedLegMass recordedLegMass(std::string_view summaryJson) noexcept
{
    RecordedLegMass r;
    try {
        const json::Value v = json::parse(summaryJson);
        if (!v.isObject() || v.find("leg_mass_source") == nullptr) {
            return r;
        }
        r.weighed = true;
        r.massKg = number(v, "leg_mass_kg");
        r.bandKg = number(v, "leg_mass_band_kg");
        r.source = text(v, "leg_mass_source");
        r.reason = text(v, "leg_mass_reason");
    } catch (...) {
        return RecordedLegMass{};
    }
    return r;
}

} // namespace genu::clinical
