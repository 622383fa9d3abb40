#pragma once

// The robot description's validating reader: a JSON value with its key path and typed accessors
// that throw DescriptionError naming the path and what is wrong ("must be positive, found -1").

#include "core/json/json_value.hpp"
#include "core/model/robot_description_format.hpp"
#include "core/model/robot_description_loader.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace genu::model {

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string keyList(std::initializer_list<std::string_view> keys)
{
    std::string out;
    for (const std::string_view k : keys) {
        out += out.empty() ? "" : ", ";
        out += k;
    }
    return out;
}

// A JSON value together with its key path, with typed, validating accessors.
class Node {
public:
    Node(const json::Value& value, std::string path) : value_(&value), path_(std::move(path)) { }

    const json::Value& value() const noexcept { return *value_; }
    const std::string& path() const noexcept { return path_; }

    [[noreturn]] void fail(const std::string& problem) const
    {
        throw DescriptionError(path_, problem);
    }

    void requireType(json::Type type) const
    {
        if (value_->type() != type) {
            fail("expected " + withArticle(type) + ", found " + withArticle(value_->type()));
        }
    }

    // Checks that this object has exactly the required keys, plus any of the optional ones.
    void requireKeys(std::initializer_list<std::string_view> required,
        std::initializer_list<std::string_view> optional = {}) const
    {
        requireType(json::Type::Object);
        for (const json::Value::Member& m : value_->asObject()) {
            const bool known =
                std::find(required.begin(), required.end(), m.first) != required.end() ||
                std::find(optional.begin(), optional.end(), m.first) != optional.end();
            if (!known) {
                std::string expected = keyList(required);
                if (optional.size() > 0) {
                    expected += " (optional: " + keyList(optional) + ")";
                }
                throw DescriptionError(
                    childPath(m.first), "unknown key (expected one of: " + expected + ")");
            }
        }
        for (const std::string_view k : required) {
            if (value_->find(k) == nullptr) {
                throw DescriptionError(childPath(k), "missing key");
            }
        }
    }

    Node member(std::string_view key) const
    {
        requireType(json::Type::Object);
        const json::Value* v = value_->find(key);
        if (v == nullptr) {
            throw DescriptionError(childPath(key), "missing key");
        }
        return Node(*v, childPath(key));
    }

    std::optional<Node> optionalMember(std::string_view key) const
    {
        requireType(json::Type::Object);
        const json::Value* v = value_->find(key);
        if (v == nullptr) {
            return std::nullopt;
        }
        return Node(*v, childPath(key));
    }

    // The elements of an array; count >= 0 requires exactly that many.
    std::vector<Node> elements(int count = -1) const
    {
        requireType(json::Type::Array);
        const json::Value::Array& a = value_->asArray();
        if (count >= 0 && a.size() != static_cast<std::size_t>(count)) {
            fail("expected " + std::to_string(count) + " elements, found " +
                std::to_string(a.size()));
        }
        std::vector<Node> out;
        out.reserve(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            out.emplace_back(a[i], path_ + "/" + std::to_string(i));
        }
        return out;
    }

    double number() const
    {
        requireType(json::Type::Number);
        const double v = value_->asNumber();
        if (!std::isfinite(v)) {
            fail("non-finite number " + format::shortestNumber(v));
        }
        return v;
    }

    double positive() const
    {
        const double v = number();
        if (!(v > 0.0)) {
            fail("must be positive, found " + format::shortestNumber(v));
        }
        return v;
    }

    double nonNegative() const
    {
        const double v = number();
        if (v < 0.0) {
            fail("must not be negative, found " + format::shortestNumber(v));
        }
        return v;
    }

    // A number within (low, high], or (low, high) when the high end is open.
    double inRange(double low, double high, bool highOpen = false) const
    {
        const double v = number();
        if (!(v > low && (highOpen ? v < high : v <= high))) {
            fail("must be in (" + format::shortestNumber(low) + ", " +
                format::shortestNumber(high) + (highOpen ? ")" : "]") + ", found " +
                format::shortestNumber(v));
        }
        return v;
    }

    int integer(int low, int high) const
    {
        const double v = number();
        if (v != std::floor(v)) {
            fail("expected an integer, found " + format::shortestNumber(v));
        }
        if (v < low || v > high) {
            fail("must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], found " +
                format::shortestNumber(v));
        }
        return static_cast<int>(v);
    }

    std::string string() const
    {
        requireType(json::Type::String);
        return value_->asString();
    }

    std::string nonEmptyString() const
    {
        std::string s = string();
        if (s.empty()) {
            fail("must not be empty");
        }
        return s;
    }

    std::string childPath(std::string_view key) const
    {
        return path_ + "/" + json::escapePointerToken(key);
    }

private:
    static std::string withArticle(json::Type type)
    {
        const std::string_view name = json::typeName(type);
        return (name == "array" || name == "object" ? "an " : "a ") + std::string(name);
    }

    const json::Value* value_;
    std::string path_;
};

template <std::size_t N>
std::array<double, N> numbers(const Node& node, double (Node::*read)() const)
{
    const std::vector<Node> e = node.elements(static_cast<int>(N));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
        out[i] = (e[i].*read)();
    }
    return out;
}

Eigen::Vector4d vector4(const Node& node, double (Node::*read)() const)
{
    const std::array<double, 4> a = numbers<4>(node, read);
    return {a[0], a[1], a[2], a[3]};
}

double radians(const Node& node, double (Node::*read)() const)
{
    return (node.*read)() * format::kRadiansPerDegree;
}

} // namespace genu::model
