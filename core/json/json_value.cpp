#include "core/json/json_value.hpp"

#include <algorithm>
#include <cstdint>

namespace genu::json {

bool Value::asBoolean() const
{
    if (!isBoolean()) {
        throw std::logic_error("json::Value: not a boolean");
    }
    return std::get<bool>(data_);
}

double Value::asNumber() const
{
    if (!isNumber()) {
        throw std::logic_error("json::Value: not a number");
    }
    return std::get<double>(data_);
}

const std::string& Value::asString() const
{
    if (!isString()) {
        throw std::logic_error("json::Value: not a string");
    }
    return std::get<std::string>(data_);
}

const Value::Array& Value::asArray() const
{
    if (!isArray()) {
        throw std::logic_error("json::Value: not an array");
    }
    return std::get<Array>(data_);
}

const Value::Object& Value::asObject() const
{
    if (!isObject()) {
        throw std::logic_error("json::Value: not an object");
    }
    return std::get<Object>(data_);
}

Value::Array& Value::asArray()
{
    if (!isArray()) {
        throw std::logic_error("json::Value: not an array");
    }
    return std::get<Array>(data_);
}

Value::Object& Value::asObject()
{
    if (!isObject()) {
        throw std::logic_error("json::Value: not an object");
    }
    return std::get<Object>(data_);
}

double Value::numberOr(std::string_view key, double otherwise) const noexcept
{
    const Value* v = find(key);
    return v != nullptr && v->isNumber() ? std::get<double>(v->data_) : otherwise;
}

const Value* Value::find(std::string_view key) const noexcept
{
    if (!isObject()) {
        return nullptr;
    }
    for (const Member& m : std::get<Object>(data_)) {
        if (m.first == key) {
            return &m.second;
        }
    }
    return nullptr;
}

Value* Value::find(std::string_view key) noexcept
{
    return const_cast<Value*>(std::as_const(*this).find(key));
}

Value& Value::set(std::string_view key, Value value)
{
    Object& members = asObject();
    for (Member& m : members) {
        if (m.first == key) {
            m.second = std::move(value);
            return m.second;
        }
    }
    members.emplace_back(std::string(key), std::move(value));
    return members.back().second;
}

bool Value::erase(std::string_view key)
{
    Object& members = asObject();
    const auto it = std::find_if(
        members.begin(), members.end(), [key](const Member& m) { return m.first == key; });
    if (it == members.end()) {
        return false;
    }
    members.erase(it);
    return true;
}

void sortKeys(Value& value)
{
    if (value.isArray()) {
        for (Value& element : value.asArray()) {
            sortKeys(element);
        }
    } else if (value.isObject()) {
        Value::Object& members = value.asObject();
        for (Value::Member& m : members) {
            sortKeys(m.second);
        }
        // std::string compares bytes as unsigned char: UTF-8 in code point order.
        std::stable_sort(members.begin(), members.end(),
            [](const Value::Member& a, const Value::Member& b) { return a.first < b.first; });
    }
}

std::optional<Value> tryParse(std::string_view text)
{
    try {
        return parse(text);
    } catch (const ParseError&) {
        return std::nullopt;
    }
}

std::string_view typeName(Type type) noexcept
{
    switch (type) {
    case Type::Null:
        return "null";
    case Type::Boolean:
        return "boolean";
    case Type::Number:
        return "number";
    case Type::String:
        return "string";
    case Type::Array:
        return "array";
    case Type::Object:
        return "object";
    }
    return "value";
}

ParseError::ParseError(int line, int column, std::string path, std::string problem)
    : std::runtime_error("line " + std::to_string(line) + ", column " + std::to_string(column) +
          ": " + problem + (path.empty() ? std::string() : " (at " + path + ")")),
      line_(line), column_(column), path_(std::move(path)), problem_(std::move(problem))
{
}

std::string escapePointerToken(std::string_view token)
{
    std::string out;
    out.reserve(token.size());
    for (const char c : token) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out += c;
        }
    }
    return out;
}

} // namespace genu::json
