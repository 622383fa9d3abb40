#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace genu::json {

enum class Type { Null, Boolean, Number, String, Array, Object };

// One JSON value (RFC 8259) as parse() reads it. Objects keep their members in document order with
// unique keys; numbers are doubles (a number too large for a double reads as +-infinity, so that
// the caller can name the key of a non-finite value). Values remember where they started in the
// parsed text (line and column, 1-based; 0 for values built in code).
class Value {
public:
    using Array = std::vector<Value>;
    using Member = std::pair<std::string, Value>;
    using Object = std::vector<Member>;

    Value() = default; // null
    explicit Value(bool b) : data_(b) { }
    explicit Value(double n) : data_(n) { }
    explicit Value(int n) : data_(static_cast<double>(n)) { }
    explicit Value(std::string s) : data_(std::move(s)) { }
    // Without this, a string literal would convert to bool.
    explicit Value(const char* s) : data_(std::string(s)) { }
    explicit Value(Array a) : data_(std::move(a)) { }
    explicit Value(Object o) : data_(std::move(o)) { }

    Type type() const noexcept { return static_cast<Type>(data_.index()); }
    bool isNull() const noexcept { return type() == Type::Null; }
    bool isBoolean() const noexcept { return type() == Type::Boolean; }
    bool isNumber() const noexcept { return type() == Type::Number; }
    bool isString() const noexcept { return type() == Type::String; }
    bool isArray() const noexcept { return type() == Type::Array; }
    bool isObject() const noexcept { return type() == Type::Object; }

    // Each throws std::logic_error when the value has another type (check type() first).
    bool asBoolean() const;
    double asNumber() const;
    const std::string& asString() const;
    const Array& asArray() const;
    const Object& asObject() const;
    Array& asArray();
    Object& asObject();

    // The member named key of an object, or nullptr (also when this is not an object).
    const Value* find(std::string_view key) const noexcept;
    Value* find(std::string_view key) noexcept;
    // The number of the member named key, or `otherwise` where there is none or it is no number.
    double numberOr(std::string_view key, double otherwise) const noexcept;

    // Editing an object (std::logic_error when this is not one). set() replaces the value of the
    // member named key where it is, or appends a member; it returns the member's value. erase()
    // removes the member and says whether there was one.
    Value& set(std::string_view key, Value value);
    bool erase(std::string_view key);

    int line() const noexcept { return line_; }
    int column() const noexcept { return column_; }
    void setPosition(int line, int column) noexcept
    {
        line_ = line;
        column_ = column;
    }

    // Equal content; positions are ignored.
    friend bool operator==(const Value& a, const Value& b) { return a.data_ == b.data_; }

private:
    std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data_{nullptr};
    int line_ = 0;
    int column_ = 0;
};

// Sorts the members of every object in value (value itself and every nested one) by key, in byte
// order, which for UTF-8 is code point order. That is the order of Qt's JSON objects, in which Genu
// stored JSON texts before it had this library (json::canonicalText), but for one case: Qt put two
// keys that were both written with escapes in the order of their UTF-16 code units, which puts a
// character above U+FFFF (a surrogate pair) before U+E000..U+FFFF.
void sortKeys(Value& value);

// "null", "boolean", "number", "string", "array", "object": for error messages.
std::string_view typeName(Type type) noexcept;

// A document that is not valid JSON. line/column (1-based, columns count characters) locate the
// problem; path is the JSON pointer (RFC 6901) of the value being read there ("" at the top).
class ParseError : public std::runtime_error {
public:
    ParseError(int line, int column, std::string path, std::string problem);
    int line() const noexcept { return line_; }
    int column() const noexcept { return column_; }
    const std::string& path() const noexcept { return path_; }
    const std::string& problem() const noexcept { return problem_; }

private:
    int line_;
    int column_;
    std::string path_;
    std::string problem_;
};

// Parses one JSON document (UTF-8; a leading byte order mark is skipped). Strict: no comments,
// trailing commas, duplicate keys, NaN/Infinity, unescaped control characters, invalid UTF-8,
// unpaired surrogates, or anything but whitespace after the value. Nesting is limited to 256
// levels. Throws ParseError.
Value parse(std::string_view text);

// parse(), or nullopt when text is not valid JSON: for readers that take a malformed text as an
// absent one.
std::optional<Value> tryParse(std::string_view text);

// One reference token of a JSON pointer: '~' -> "~0", '/' -> "~1" (RFC 6901).
std::string escapePointerToken(std::string_view token);

} // namespace genu::json
