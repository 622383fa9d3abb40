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

void writeSessionEvent(json::JsonWriter& w, const clinical::SessionEvent& e)
{
    w.beginObject()
        .key("t")
        .value(e.t)
        .key("kind")
        .value(clinical::eventKindName(e.kind))
        .key("priority")
        .value(clinical::alarmPriorityName(e.priority))
        .key("code")
        .value(clinical::sessionEventCodeName(e.code))
        .key("value")
        .value(static_cast<long long>(e.value))
        .key("text")
        .value(e.text)
        .key("user")
        .value(e.user)
        .endObject();
}

} // namespace genu::database
