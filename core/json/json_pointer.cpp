#include "core/json/json_pointer.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace genu::json {

namespace {

// Decodes one RFC 6901 reference token; nullopt when it has a '~' not followed by 0 or 1.
std::optional<std::string> unescapeToken(std::string_view token)
{
    std::string out;
    for (std::size_t i = 0; i < token.size(); ++i) {
        if (token[i] != '~') {
            out += token[i];
        } else if (i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
            out += token[i + 1] == '0' ? '~' : '/';
            ++i;
        } else {
            return std::nullopt;
        }
    }
    return out;
}

} // namespace

bool pointerExists(const Value& v, std::string_view pointer)
{
    if (pointer.empty()) {
        return true;
    }
    const std::size_t next = pointer.find('/', 1);
    const std::string_view raw =
        pointer.substr(1, next == std::string_view::npos ? std::string_view::npos : next - 1);
    const std::string_view rest =
        next == std::string_view::npos ? std::string_view() : pointer.substr(next);
    if (raw == "*") {
        if (v.isArray()) {
            const Value::Array& a = v.asArray();
            return !a.empty() && std::all_of(a.begin(), a.end(), [&](const Value& e) {
                return pointerExists(e, rest);
            });
        }
        if (v.isObject()) {
            const Value::Object& o = v.asObject();
            return !o.empty() && std::all_of(o.begin(), o.end(), [&](const Value::Member& m) {
                return pointerExists(m.second, rest);
            });
        }
        return false;
    }
    const std::optional<std::string> token = unescapeToken(raw);
    if (!token) {
        return false;
    }
    if (v.isObject()) {
        const Value* child = v.find(*token);
        return child != nullptr && pointerExists(*child, rest);
    }
    if (v.isArray()) {
        const Value::Array& a = v.asArray();
        const bool digits = !token->empty() &&
            std::all_of(token->begin(), token->end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (token->size() > 1 && token->front() == '0') || token->size() > 9) {
            return false;
        }
        const std::size_t index = std::stoul(*token);
        return index < a.size() && pointerExists(a[index], rest);
    }
    return false;
}

} // namespace genu::json
