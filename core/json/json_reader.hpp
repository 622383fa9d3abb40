#pragma once

// The one validating reader of Genu's JSON files (the robot description, the DAQ configuration,
// the protocols): a value with its JSON pointer and typed accessors that throw SchemaError naming
// the pointer, what is wrong in one wording ("missing key", "expected a number, found a string",
// "must be positive, found -1") and where the value is in the file (line and column).

#include "core/json/json_value.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace genu::json {

// A document that parses but holds what its reader refuses. path is the JSON pointer of the value
// ("" for the document), problem what is wrong; line and column locate the value (1-based; 0 for a
// value built in code). what() is "<path>: <problem>" ("<problem>" for the document).
class SchemaError : public std::runtime_error {
public:
    SchemaError(std::string path, std::string problem, int line = 0, int column = 0);
    const std::string& path() const noexcept { return path_; }
    const std::string& problem() const noexcept { return problem_; }
    int line() const noexcept { return line_; }
    int column() const noexcept { return column_; }

private:
    std::string path_;
    std::string problem_;
    int line_;
    int column_;
};

// Shortest text that reads back to v (locale-independent), as the messages write numbers.
std::string shortestNumber(double v);
// "a, b, c".
std::string keyList(std::initializer_list<std::string_view> keys);

// A JSON value together with its key path, with typed, validating accessors.
class Node {
public:
    Node(const Value& value, std::string path) : value_(&value), path_(std::move(path)) { }

    const Value& value() const noexcept { return *value_; }
    const std::string& path() const noexcept { return path_; }

    [[noreturn]] void fail(const std::string& problem) const
    {
        throw SchemaError(path_, problem, value_->line(), value_->column());
    }

    void requireType(Type type) const
    {
        if (value_->type() != type) {
            fail("expected " + withArticle(type) + ", found " + withArticle(value_->type()));
        }
    }

    // Checks that this object has exactly the required keys, plus any of the optional ones.
    void requireKeys(std::initializer_list<std::string_view> required,
        std::initializer_list<std::string_view> optional = {}) const
    {
        requireType(Type::Object);
        for (const Value::Member& m : value_->asObject()) {
            const bool known =
                std::find(required.begin(), required.end(), m.first) != required.end() ||
                std::find(optional.begin(), optional.end(), m.first) != optional.end();
            if (!known) {
                std::string expected = keyList(required);
                if (optional.size() > 0) {
                    expected += " (optional: " + keyList(optional) + ")";
                }
                throw SchemaError(childPath(m.first),
                    "unknown key (expected one of: " + expected + ")", m.second.line(),
                    m.second.column());
            }
        }
        for (const std::string_view k : required) {
            if (value_->find(k) == nullptr) {
                throw SchemaError(childPath(k), "missing key", value_->line(), value_->column());
            }
        }
    }

    Node member(std::string_view key) const
    {
        requireType(Type::Object);
        const Value* v = value_->find(key);
        if (v == nullptr) {
            throw SchemaError(childPath(key), "missing key", value_->line(), value_->column());
        }
        return Node(*v, childPath(key));
    }

    std::optional<Node> optionalMember(std::string_view key) const
    {
        requireType(Type::Object);
        const Value* v = value_->find(key);
        if (v == nullptr) {
            return std::nullopt;
        }
        return Node(*v, childPath(key));
    }

    // The elements of an array; count >= 0 requires exactly that many.
    std::vector<Node> elements(int count = -1) const
    {
        requireType(Type::Array);
        const Value::Array& a = value_->asArray();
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
        requireType(Type::Number);
        const double v = value_->asNumber();
        if (!std::isfinite(v)) {
            fail("non-finite number " + shortestNumber(v));
        }
        return v;
    }

    double positive() const
    {
        const double v = number();
        if (!(v > 0.0)) {
            fail("must be positive, found " + shortestNumber(v));
        }
        return v;
    }

    double nonNegative() const
    {
        const double v = number();
        if (v < 0.0) {
            fail("must not be negative, found " + shortestNumber(v));
        }
        return v;
    }

    // A number within (low, high], or (low, high) when the high end is open.
    double inRange(double low, double high, bool highOpen = false) const
    {
        const double v = number();
        if (!(v > low && (highOpen ? v < high : v <= high))) {
            fail("must be in (" + shortestNumber(low) + ", " + shortestNumber(high) +
                (highOpen ? ")" : "]") + ", found " + shortestNumber(v));
        }
        return v;
    }

    int integer(int low, int high) const
    {
        const double v = number();
        if (v != std::floor(v)) {
            fail("expected an integer, found " + shortestNumber(v));
        }
        if (v < low || v > high) {
            fail("must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], found " +
                shortestNumber(v));
        }
        return static_cast<int>(v);
    }

    bool boolean() const
    {
        requireType(Type::Boolean);
        return value_->asBoolean();
    }

    std::string string() const
    {
        requireType(Type::String);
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
        return path_ + "/" + escapePointerToken(key);
    }

private:
    static std::string withArticle(Type type)
    {
        const std::string_view name = typeName(type);
        return (name == "array" || name == "object" ? "an " : "a ") + std::string(name);
    }

    const Value* value_;
    std::string path_;
};

// The N elements of an array node, each read by `read` (e.g. &Node::positive).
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

} // namespace genu::json
