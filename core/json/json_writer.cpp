#include "core/json/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace genu::json {

std::string quote(std::string_view text)
{
    std::string out;
    out.reserve(text.size() + 2);
    out += '"';
    for (const char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    out += '"';
    return out;
}

void JsonWriter::separator()
{
    if (needComma_) {
        out_ += ',';
    }
    needComma_ = true;
}

JsonWriter& JsonWriter::beginObject()
{
    separator();
    out_ += '{';
    needComma_ = false;
    ++depth_;
    return *this;
}

JsonWriter& JsonWriter::endObject()
{
    out_ += '}';
    needComma_ = true;
    --depth_;
    return *this;
}

JsonWriter& JsonWriter::beginArray()
{
    separator();
    out_ += '[';
    needComma_ = false;
    ++depth_;
    return *this;
}

JsonWriter& JsonWriter::endArray()
{
    out_ += ']';
    needComma_ = true;
    --depth_;
    return *this;
}

JsonWriter& JsonWriter::key(std::string_view name)
{
    separator();
    out_ += quote(name);
    out_ += ':';
    needComma_ = false;
    return *this;
}

JsonWriter& JsonWriter::value(double v)
{
    if (!std::isfinite(v)) {
        return null();
    }
    separator();
    // std::to_chars ignores the process locale (Qt sets it; "%g" would write 0,4 under de_DE) and
    // gives the shortest text that reads back to the same double.
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, end);
    return *this;
}

JsonWriter& JsonWriter::value(long long v)
{
    separator();
    out_ += std::to_string(v);
    return *this;
}

JsonWriter& JsonWriter::value(bool v)
{
    separator();
    out_ += v ? "true" : "false";
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view v)
{
    separator();
    out_ += quote(v);
    return *this;
}

JsonWriter& JsonWriter::null()
{
    separator();
    out_ += "null";
    return *this;
}

JsonWriter& JsonWriter::value(const Eigen::Ref<const Eigen::MatrixXd>& m)
{
    beginArray();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        beginArray();
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            value(m(r, c));
        }
        endArray();
    }
    return endArray();
}

JsonWriter& JsonWriter::value(const Value& v)
{
    switch (v.type()) {
    case Type::Null:
        return null();
    case Type::Boolean:
        return value(v.asBoolean());
    case Type::Number:
        return value(v.asNumber());
    case Type::String:
        return value(std::string_view(v.asString()));
    case Type::Array:
        beginArray();
        for (const Value& element : v.asArray()) {
            value(element);
        }
        return endArray();
    case Type::Object:
        beginObject();
        for (const Value::Member& m : v.asObject()) {
            key(m.first);
            value(m.second);
        }
        return endObject();
    }
    return null();
}

namespace {

// Qt's compact form escapes exactly what quote() does: the quotes, the backslash, \b \f \n \r \t
// and the other control characters as \u00xx.
void putCanonicalString(std::string& out, std::string_view text) { out += quote(text); }

void putCanonicalNumber(std::string& out, double v)
{
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    constexpr double kTwoTo63 = 9223372036854775808.0;
    if (v >= -kTwoTo63 && v < kTwoTo63 && v == std::trunc(v)) {
        // Exact: every whole double in this range is a long long (and -0 is 0).
        out += std::to_string(static_cast<long long>(v));
        return;
    }
    // The shortest digits that read back, as d[.ddd]e<sign><at least two digits>.
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    const std::string_view scientific(buf, static_cast<std::size_t>(end - buf));
    const std::size_t e = scientific.find('e');
    const bool negative = scientific.front() == '-';
    std::string digits;
    for (const char c : scientific.substr(negative ? 1 : 0, e - (negative ? 1 : 0))) {
        if (c != '.') {
            digits += c;
        }
    }
    int exponent = 0;
    std::from_chars(scientific.data() + e + (scientific[e + 1] == '+' ? 2 : 1),
        scientific.data() + scientific.size(), exponent);
    // The same digits without an exponent: 0.000ddd, ddd000 or dd.d.
    const int point = exponent + 1; // digits before the decimal point
    const int count = static_cast<int>(digits.size());
    std::string fixed = negative ? "-" : "";
    if (point <= 0) {
        fixed += "0." + std::string(static_cast<std::size_t>(-point), '0') + digits;
    } else if (point >= count) {
        fixed += digits + std::string(static_cast<std::size_t>(point - count), '0');
    } else {
        const auto split = static_cast<std::size_t>(point);
        fixed += digits.substr(0, split) + "." + digits.substr(split);
    }
    if (scientific.size() < fixed.size()) {
        out += scientific;
    } else {
        out += fixed;
    }
}

void putCanonical(std::string& out, const Value& v)
{
    switch (v.type()) {
    case Type::Null:
        out += "null";
        break;
    case Type::Boolean:
        out += v.asBoolean() ? "true" : "false";
        break;
    case Type::Number:
        putCanonicalNumber(out, v.asNumber());
        break;
    case Type::String:
        putCanonicalString(out, v.asString());
        break;
    case Type::Array: {
        out += '[';
        const char* separator = "";
        for (const Value& element : v.asArray()) {
            out += separator;
            putCanonical(out, element);
            separator = ",";
        }
        out += ']';
        break;
    }
    case Type::Object: {
        out += '{';
        const char* separator = "";
        for (const Value::Member& m : v.asObject()) {
            out += separator;
            putCanonicalString(out, m.first);
            out += ':';
            putCanonical(out, m.second);
            separator = ",";
        }
        out += '}';
        break;
    }
    }
}

} // namespace

std::string canonicalText(const Value& value)
{
    Value sorted = value;
    sortKeys(sorted);
    std::string out;
    putCanonical(out, sorted);
    return out;
}

JsonWriter& JsonWriter::vector(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    beginArray();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        value(v[i]);
    }
    return endArray();
}

} // namespace genu::json
