#include "database/json_text.hpp"

#include "core/json/json_value.hpp"

#include <cmath>

namespace genu::database {

void writeJsonText(json::JsonWriter& w, const std::string& text)
{
    std::optional<json::Value> v = json::tryParse(text);
    if (v && (v->isObject() || v->isArray())) {
        // Members sorted by key, as exports have always had them.
        json::sortKeys(*v);
        w.value(*v);
    } else {
        w.null();
    }
}

std::optional<double> jsonNumber(const std::string& text, const char* key)
{
    if (text.empty()) {
        return std::nullopt;
    }
    const std::optional<json::Value> v = json::tryParse(text);
    const json::Value* member = v ? v->find(key) : nullptr;
    if (member == nullptr || !member->isNumber() || !std::isfinite(member->asNumber())) {
        return std::nullopt;
    }
    return member->asNumber();
}

} // namespace genu::database
